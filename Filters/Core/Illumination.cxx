#include "Illumination.h"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

namespace scanshade
{

IlluminationModel::IlluminationModel(
  const Material& material, const std::vector<Light>& lights, const glm::dvec3& eye)
  : Ambient(static_cast<float>(material.ambient))
  , Diffuse(static_cast<float>(material.diffuse))
  , Specular(static_cast<float>(material.specular))
  , Shininess(static_cast<float>(material.shininess))
{
  for (const Light& light : lights)
  {
    if (!(light.intensity > 0.0))
    {
      continue; // a switched-off light adds nothing; negative intensities are refused upstream
    }
    PreparedLight prepared{};
    prepared.positional = light.positional;
    prepared.intensity = static_cast<float>(light.intensity);
    glm::dvec3 axis = light.direction;
    double axisLength = glm::length(axis);
    if (!std::isfinite(axisLength) || axisLength < 1e-150)
    {
      // Only the direction counts: scaled to a largest component of 1 first, since the length
      // of (1e308, 1e308, 1e308) overflows (the light then lit nothing) and that of 1e-200s
      // underflows. Other lengths are used as they are, so their images keep every bit.
      const double largest = std::max({ std::abs(axis.x), std::abs(axis.y), std::abs(axis.z) });
      axis = largest > 0.0 && std::isfinite(largest) ? axis / largest : glm::dvec3(0.0);
      axisLength = glm::length(axis);
    }
    axis = axisLength > 0.0 ? axis / axisLength : glm::dvec3(0.0, 0.0, -1.0);
    if (light.positional)
    {
      prepared.position = glm::vec3(light.position - eye);
      prepared.attenuated = !light.attenuation.IsNone();
      prepared.a0 = static_cast<float>(light.attenuation.constant);
      prepared.a1 = static_cast<float>(light.attenuation.linear);
      prepared.a2 = static_cast<float>(light.attenuation.quadratic);
      // VTK: a positional light with a cone angle below 90 degrees is a spot light.
      prepared.spot = light.coneAngleDegrees < 90.0;
      prepared.spotAxis = glm::vec3(axis);
      prepared.spotCosCutoff = static_cast<float>(std::cos(glm::radians(light.coneAngleDegrees)));
      prepared.spotExponent = static_cast<float>(light.spotExponent);
    }
    else
    {
      prepared.towardsLight = glm::vec3(-axis);
    }
    this->Lights.push_back(prepared);
  }
}

bool IlluminationModel::UsesAttenuation() const
{
  return std::any_of(this->Lights.begin(), this->Lights.end(),
    [](const PreparedLight& light) { return light.attenuated || light.spot; });
}

std::vector<std::string> IlluminationModel::Terms() const
{
  std::vector<std::string> terms;
  if (this->Ambient != 0.0f)
  {
    terms.emplace_back("ambient");
  }
  if (this->Diffuse != 0.0f && !this->Lights.empty())
  {
    terms.emplace_back("diffuse");
  }
  if (this->UsesSpecular())
  {
    terms.emplace_back("specular");
  }
  if (this->UsesAttenuation())
  {
    terms.emplace_back("attenuation");
  }
  return terms;
}

} // namespace scanshade
