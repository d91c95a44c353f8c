#include "Illumination.h"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

namespace scanshade
{

namespace
{
// A positional light at 1e18 or more from the eye, in the largest coordinate: LightTerm's float
// square of the distance overflows from about 1.8e19 on (the light then lit nothing), and long
// before that the light's direction and distance are the same for every point of a scene that
// float can place (a float's spacing at 1e18 is 1.4e11). Such a light is prepared as the model's
// limit there, computed in double: a directional light from where it is, its intensity scaled
// by its attenuation and spot factors at that distance (zero when it is outside its cone).
// Returns false, leaving prepared alone, for a nearer light; nearer lights keep every bit.
bool FarBeyondFloat(const Light& light, const glm::dvec3& eye, const glm::dvec3& spotAxis,
  IlluminationModel::PreparedLight& prepared)
{
  constexpr double kFar = 1e18;
  glm::dvec3 offset = light.position - eye;
  double scale = 1.0;
  if (!std::isfinite(offset.x) || !std::isfinite(offset.y) || !std::isfinite(offset.z))
  {
    offset = 0.5 * light.position - 0.5 * eye; // overflowed: opposite signs near 1e308
    scale = 2.0;
  }
  const double largest = std::max({ std::abs(offset.x), std::abs(offset.y), std::abs(offset.z) });
  if (!(largest >= kFar / scale) || !std::isfinite(largest))
  {
    return false; // near, or a position that is not finite at all (refused upstream)
  }
  const glm::dvec3 unit = offset / largest; // largest component 1: its length cannot overflow
  const double length = glm::length(unit);
  const glm::dvec3 towards = unit / length;
  const double distance = scale * largest * length;
  double factor = 1.0;
  if (!light.attenuation.IsNone())
  {
    const Attenuation& a = light.attenuation;
    const double denominator = a.constant + distance * (a.linear + distance * a.quadratic);
    factor = 1.0 / std::max(denominator, kMinAttenuationDenominator);
  }
  if (light.coneAngleDegrees < 90.0)
  {
    const double spotCos = -glm::dot(towards, spotAxis);
    factor = spotCos >= std::cos(glm::radians(light.coneAngleDegrees))
      ? factor * std::pow(std::min(spotCos, 1.0), light.spotExponent)
      : 0.0;
  }
  prepared.positional = false;
  prepared.attenuated = false;
  prepared.spot = false;
  prepared.towardsLight = glm::vec3(towards);
  prepared.intensity = static_cast<float>(light.intensity * factor);
  return true;
}
} // namespace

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
    if (light.positional && FarBeyondFloat(light, eye, axis, prepared))
    {
      if (prepared.intensity > 0.0f)
      {
        this->Lights.push_back(prepared);
      }
      continue;
    }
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
