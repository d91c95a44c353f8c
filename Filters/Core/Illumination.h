// The lecture's illumination model (DESIGN.md §1), VTK-free.
//
//   I = Ia*ka + sum_i Ii * [kd * max(n.s_i, 0) + ks * max(v.r_i, 0)^t] * att_i
//
// evaluated in eye-relative coordinates (the eye at the origin) so that scenes far from the world
// origin keep float precision where the lighting is computed.
#pragma once

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

// The per-pixel functions are forced inline: a call inside a span loop stops vectorisation.
// SCANSHADE_INLINE_LAMBDA goes after a lambda's parameter list.
#if defined(__GNUC__) || defined(__clang__)
#define SCANSHADE_ALWAYS_INLINE inline __attribute__((always_inline))
#define SCANSHADE_INLINE_LAMBDA __attribute__((always_inline))
#else
#define SCANSHADE_ALWAYS_INLINE inline
#define SCANSHADE_INLINE_LAMBDA
#endif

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
  float Evaluate(const glm::vec3& p, const glm::vec3& n, const glm::vec3& v) const;

  /// Calls body(positional, attenuated, spot, specular) with std::integral_constant<bool>
  /// arguments that equal the light's kind and whether the scene has highlights: the way from
  /// run-time flags to a LightTerm whose unused terms vanish at compile time.
  template <class Body>
  SCANSHADE_ALWAYS_INLINE decltype(auto) DispatchLight(
    const PreparedLight& light, Body&& body) const
  {
    using Yes = std::true_type;
    using No = std::false_type;
    const bool specular = this->UsesSpecular();
    if (!light.positional)
      return specular ? body(No{}, No{}, No{}, Yes{}) : body(No{}, No{}, No{}, No{});
    if (light.attenuated && light.spot)
      return specular ? body(Yes{}, Yes{}, Yes{}, Yes{}) : body(Yes{}, Yes{}, Yes{}, No{});
    if (light.attenuated)
      return specular ? body(Yes{}, Yes{}, No{}, Yes{}) : body(Yes{}, Yes{}, No{}, No{});
    if (light.spot)
      return specular ? body(Yes{}, No{}, Yes{}, Yes{}) : body(Yes{}, No{}, Yes{}, No{});
    return specular ? body(Yes{}, No{}, No{}, Yes{}) : body(Yes{}, No{}, No{}, No{});
  }

  /// The surface's kd, ks and t, as LightTerm takes them.
  struct SurfaceTerms
  {
    float diffuse;
    float specular;
    float shininess;
  };

  /// One light's Ii * att * [kd n.s + ks (v.r)^t] at eye-relative point p, unit normal n, unit
  /// view vector v. The flags must equal the light's kind (DispatchLight); the body has no
  /// data-dependent branch, so a loop of it over arrays of points vectorises and every lane
  /// computes what the scalar call computes, bit for bit. Scalar: return early where the light
  /// does not reach (the same value, 0, sooner); a vectorised loop must not branch.
  template <bool Positional, bool Attenuated, bool Spot, bool Specular, bool Scalar = false>
  static float LightTerm(const PreparedLight& light, const SurfaceTerms& surface,
    const glm::vec3& p, const glm::vec3& n, const glm::vec3& v);

  SurfaceTerms GetSurfaceTerms() const
  {
    return { this->Diffuse, this->Specular, this->Shininess };
  }

  float GetAmbient() const { return this->Ambient; }
  bool UsesSpecular() const { return this->Specular > 0.0f && !this->Lights.empty(); }
  bool UsesAttenuation() const;
  const std::vector<PreparedLight>& GetLights() const { return this->Lights; }
  /// The model terms this scene uses, e.g. {"ambient","diffuse","specular","attenuation"}.
  std::vector<std::string> Terms() const;

private:
  float Ambient = 0.0f;
  float Diffuse = 0.0f;
  float Specular = 0.0f;
  float Shininess = 1.0f;
  std::vector<PreparedLight> Lights;
};

namespace detail
{
/// log2 x for x in (0, ~1]: exponent plus log2 of the mantissa m in [sqrt(1/2), sqrt(2)) from
/// (2 / ln 2) atanh(z), z = (m - 1) / (m + 1), |z| <= 0.1716, to z^9 (the next term is below
/// 3e-9 relative). m - 1 is exact, so log2 stays accurate relative to itself near x = 1, where
/// a large shininess magnifies it. Subnormal x count as the smallest normal float, 2^-126:
/// a v.r that small is rounding noise (v.r itself carries errors near 1e-8).
SCANSHADE_ALWAYS_INLINE float Log2Unit(float x)
{
  const float normal = x > 1.17549435e-38f ? x : 1.17549435e-38f;
  const std::uint32_t bits = glm::floatBitsToUint(normal);
  const int biased = static_cast<int>(bits >> 23); // the sign bit is clear
  const float mantissa = glm::uintBitsToFloat((bits & 0x007fffffu) | 0x3f800000u); // [1, 2)
  const bool high = mantissa > 1.41421356f;
  const float m = high ? mantissa * 0.5f : mantissa;
  const int exponent = biased - (high ? 126 : 127);
  const float z = (m - 1.0f) / (m + 1.0f);
  const float z2 = z * z;
  const float series = z *
    (2.88539008f +
      z2 * (0.961796694f + z2 * (0.577078016f + z2 * (0.412198583f + z2 * 0.320598898f))));
  return static_cast<float>(exponent) + series;
}

/// 2^y for y <= ~0: 2^i * 2^f with i = y rounded to nearest, |f| <= 1/2, 2^f = e^(f ln 2) by
/// its Taylor series to f^7 (next term below 6e-9). Results below 2^-125 flush to 0; y = 0
/// gives 1 exactly. NaN gives 0.
SCANSHADE_ALWAYS_INLINE float Exp2NonPositive(float y)
{
  const float clamped = y > -126.0f ? y : -126.0f;
  const int i = static_cast<int>(clamped - 0.5f);  // truncation of a negative: round to nearest
  const float f = clamped - static_cast<float>(i); // exact
  const float p = 1.0f +
    f *
      (0.693147181f +
        f *
          (0.240226507f +
            f *
              (0.0555041087f +
                f *
                  (0.00961812911f +
                    f * (0.00133335581f + f * (1.54035304e-4f + f * 1.52527338e-5f))))));
  // Scale by 2^i in the exponent field (unsigned: wraps as intended, never undefined).
  const float scaled =
    glm::uintBitsToFloat(glm::floatBitsToUint(p) + (static_cast<std::uint32_t>(i) << 23));
  return y > -125.0f ? scaled : 0.0f;
}
} // namespace detail

/// x^t for x in [0, 1] and t >= 0, as exp2(t log2 x) in float with a relative error of a few
/// 1e-7 where the result is not negligible: 0^0 = 1 by definition, x^0 = 1, 1^t = 1 exactly,
/// huge t underflows to 0 (never NaN). Built from +, *, / and exponent-field operations only,
/// unlike std::pow, so a loop of it vectorises, and each lane's result is the scalar result.
SCANSHADE_ALWAYS_INLINE float PowUnit(float x, float t)
{
  // For x > 0 and t = 0 the product is 0 (log2 x is finite) and 2^0 = 1 exactly.
  const float power = detail::Exp2NonPositive(t * detail::Log2Unit(x));
  const float powerOfZero = t == 0.0f ? 1.0f : 0.0f; // a value, not a mask: keeps it vectorisable
  return x > 0.0f ? power : powerOfZero;
}

template <bool Positional, bool Attenuated, bool Spot, bool Specular, bool Scalar>
SCANSHADE_ALWAYS_INLINE float IlluminationModel::LightTerm(const PreparedLight& light,
  const SurfaceTerms& surface, const glm::vec3& p, const glm::vec3& n, const glm::vec3& v)
{
  glm::vec3 s = light.towardsLight;
  float attenuation = 1.0f;
  bool lit = true;
  if (Positional)
  {
    const glm::vec3 toLight = light.position - p;
    const float d = std::sqrt(glm::dot(toLight, toLight));
    // A light exactly on the surface has no direction: take the normal (full diffuse), the
    // limit of the model as the light approaches along the normal.
    // One division and three products: cheaper than three divisions, per pixel and light.
    const float inverseD = 1.0f / d;
    const bool away = d > 0.0f;
    s = glm::vec3(away ? toLight.x * inverseD : n.x, away ? toLight.y * inverseD : n.y,
      away ? toLight.z * inverseD : n.z);
    if (Attenuated)
    {
      const float denominator = light.a0 + d * (light.a1 + d * light.a2);
      const float floor = static_cast<float>(kMinAttenuationDenominator);
      attenuation = 1.0f / (denominator > floor ? denominator : floor);
    }
    if (Spot)
    {
      const float spotCos = -glm::dot(s, light.spotAxis);
      lit = spotCos >= light.spotCosCutoff;
      attenuation *= PowUnit(spotCos < 1.0f ? spotCos : 1.0f, light.spotExponent);
    }
  }
  const float ns = glm::dot(n, s);
  lit = lit && ns > 0.0f; // no diffuse and no highlight through the back of the surface
  if constexpr (Scalar)
  {
    if (!lit)
    {
      return 0.0f;
    }
  }
  float term = surface.diffuse * ns;
  if (Specular)
  {
    const glm::vec3 r = (2.0f * ns) * n - s;
    const float vr = glm::dot(v, r);
    const float clamped = vr > 0.0f ? (vr < 1.0f ? vr : 1.0f) : 0.0f;
    term += surface.specular * PowUnit(clamped, surface.shininess);
  }
  // Computed whatever lit says, then selected: a load under a condition would keep a branch.
  const float value = light.intensity * (attenuation * term);
  return lit ? value : 0.0f;
}

inline float IlluminationModel::Evaluate(
  const glm::vec3& p, const glm::vec3& n, const glm::vec3& v) const
{
  float intensity = this->Ambient;
  for (const PreparedLight& light : this->Lights)
  {
    intensity += this->DispatchLight(light,
      [&](auto positional, auto attenuated, auto spot, auto specular)
      {
        return LightTerm<positional(), attenuated(), spot(), specular(), true>(
          light, this->GetSurfaceTerms(), p, n, v);
      });
  }
  return intensity;
}

} // namespace scanshade
