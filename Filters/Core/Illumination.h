// The lecture's illumination model (DESIGN.md §1), VTK-free.
//
//   I = Ia*ka + sum_i Ii * [kd * max(n.s_i, 0) + ks * max(v.r_i, 0)^t] * att_i
//
// evaluated in eye-relative coordinates (the eye at the origin) so that scenes far from the world
// origin keep float precision where the lighting is computed.
#pragma once

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace scanshade
{

/// Distance attenuation of a positional light, 1 / (a0 + a1 d + a2 d^2): VTK's AttenuationValues.
struct Attenuation
{
  double constant = 1.0;
  double linear = 0.0;
  double quadratic = 0.0;

  static Attenuation None() { return { 1.0, 0.0, 0.0 }; }
  /// The lecture's empirical 1/(K + d).
  static Attenuation Lecture(double k) { return { k, 1.0, 0.0 }; }
  /// The physical 1/d^2.
  static Attenuation InverseSquare() { return { 0.0, 0.0, 1.0 }; }
  bool IsNone() const { return constant == 1.0 && linear == 0.0 && quadratic == 0.0; }
};

/// The attenuation denominator a0 + a1 d + a2 d^2 is floored here, so a light on the surface
/// (d = 0) with K = 0 or the inverse-square law gives a finite factor of at most 1e6 instead of
/// an infinity. Intensities are clamped to [0,1] on output by default, so such a pixel is white.
constexpr double kMinAttenuationDenominator = 1e-6;

struct Light
{
  bool positional = false;
  glm::dvec3 position{ 0.0 };             // world coordinates (positional lights)
  glm::dvec3 direction{ 0.0, 0.0, -1.0 }; // the way the light travels (directional; spot axis)
  double intensity = 1.0;                 // Ii, already reduced to luminance
  Attenuation attenuation;                // positional lights only
  double coneAngleDegrees = 180.0;        // below 90 degrees: a VTK spot light
  double spotExponent = 1.0;
};

struct Material
{
  double ambient = 0.0;   // the product Ia * ka
  double diffuse = 1.0;   // kd
  double specular = 0.0;  // ks
  double shininess = 1.0; // t
};

/// The model prepared for one frame: lights moved to eye-relative float coordinates and the
/// terms the scene does not need (specular when ks = 0, attenuation of directional lights)
/// identified once, not per pixel.
class IlluminationModel
{
public:
  IlluminationModel() = default;
  IlluminationModel(
    const Material& material, const std::vector<Light>& lights, const glm::dvec3& eye);

  struct PreparedLight
  {
    bool positional;
    bool attenuated;
    bool spot;
    glm::vec3 position;     // eye-relative (positional)
    glm::vec3 towardsLight; // unit (directional)
    glm::vec3 spotAxis;     // unit, the way the light travels
    float spotCosCutoff;
    float spotExponent;
    float intensity;
    float a0, a1, a2;
  };

  /// Intensity at eye-relative point p with unit normal n and unit vector v towards the viewer.
  float Evaluate(const glm::vec3& p, const glm::vec3& n, const glm::vec3& v) const
  {
    float intensity = this->Ambient;
    for (const PreparedLight& light : this->Lights)
    {
      intensity += this->LightTerm(
        light, light.positional, light.attenuated, light.spot, this->Specular > 0.0f, p, n, v);
    }
    return intensity;
  }

  /// The same model for a scene of one light whose kind is known at compile time: the terms a
  /// scene does not use vanish at compile time. The arithmetic is LightTerm's, operation for
  /// operation, so the result is bit-identical to Evaluate's.
  template <bool Positional, bool Attenuated, bool Specular>
  float EvaluateOneLight(const glm::vec3& p, const glm::vec3& n, const glm::vec3& v) const
  {
    const PreparedLight& light = this->Lights.front();
    return this->Ambient +
      this->LightTerm(light, Positional, Attenuated, light.spot, Specular, p, n, v);
  }

  bool UsesSpecular() const { return this->Specular > 0.0f && !this->Lights.empty(); }
  bool UsesAttenuation() const;
  const std::vector<PreparedLight>& GetLights() const { return this->Lights; }
  /// The model terms this scene uses, e.g. {"ambient","diffuse","specular","attenuation"}.
  std::vector<std::string> Terms() const;

private:
  // One light's Ii * att * [kd n.s + ks (v.r)^t]; the flags equal the light's own (or are known
  // constants equal to them), so branches taken never change the arithmetic.
  inline float LightTerm(const PreparedLight& light, bool positional, bool attenuated, bool spot,
    bool specular, const glm::vec3& p, const glm::vec3& n, const glm::vec3& v) const;

  float Ambient = 0.0f;
  float Diffuse = 0.0f;
  float Specular = 0.0f;
  float Shininess = 1.0f;
  std::vector<PreparedLight> Lights;
};

/// (v.r)^t for v.r in [0,1]: 0^0 = 1 by definition, pow underflows to 0 for huge t (never NaN),
/// and no pow is spent where v.r = 0.
inline float SpecularFactor(float vr, float shininess)
{
  if (shininess == 0.0f)
  {
    return 1.0f;
  }
  return vr > 0.0f ? std::pow(vr, shininess) : 0.0f;
}

float IlluminationModel::LightTerm(const PreparedLight& light, bool positional, bool attenuated,
  bool spot, bool specular, const glm::vec3& p, const glm::vec3& n, const glm::vec3& v) const
{
  glm::vec3 s = light.towardsLight;
  float attenuation = 1.0f;
  if (positional)
  {
    const glm::vec3 toLight = light.position - p;
    const float d = std::sqrt(glm::dot(toLight, toLight));
    // A light exactly on the surface has no direction: take the normal (full diffuse), the
    // limit of the model as the light approaches along the normal.
    // One division and three products: cheaper than three divisions, per pixel and light.
    s = d > 0.0f ? toLight * (1.0f / d) : n;
    if (attenuated)
    {
      const float denominator = light.a0 + d * (light.a1 + d * light.a2);
      attenuation = 1.0f / std::max(denominator, static_cast<float>(kMinAttenuationDenominator));
    }
    if (spot)
    {
      const float spotCos = -glm::dot(s, light.spotAxis);
      if (spotCos < light.spotCosCutoff)
      {
        return 0.0f;
      }
      attenuation *= std::pow(spotCos, light.spotExponent);
    }
  }
  const float ns = glm::dot(n, s);
  if (!(ns > 0.0f))
  {
    return 0.0f; // no diffuse and no highlight through the back of the surface
  }
  float term = this->Diffuse * ns;
  if (specular)
  {
    const glm::vec3 r = (2.0f * ns) * n - s;
    const float vr = std::min(std::max(glm::dot(v, r), 0.0f), 1.0f);
    term += this->Specular * SpecularFactor(vr, this->Shininess);
  }
  return light.intensity * (attenuation * term);
}

} // namespace scanshade
