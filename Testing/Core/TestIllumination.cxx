// The illumination model against values computed by hand, term by term.
#include "CoreScenes.h"
#include "CoreTest.h"
#include "Illumination.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <vector>

using namespace scanshade;

namespace
{
constexpr double kTolerance = 1e-6;
const glm::dvec3 kEye(0.0); // evaluation is eye-relative; the tests put the eye at the origin

using coretest::Directional;
using coretest::MakeMaterial;
using coretest::Point;

const glm::vec3 kUp(0.0f, 0.0f, 1.0f);
const glm::vec3 kOrigin(0.0f);
} // namespace

int main()
{
  // Ambient alone: Ia*ka whatever the geometry.
  {
    IlluminationModel model(MakeMaterial(0.25, 0.7, 0.3, 10.0), {}, kEye);
    CHECK_NEAR(model.Evaluate(kOrigin, kUp, kUp), 0.25, kTolerance);
  }
  // Lambert: kd * cos(angle between n and s) for a directional light.
  {
    const double angle = 60.0 * M_PI / 180.0;
    const glm::dvec3 towardsLight(std::sin(angle), 0.0, std::cos(angle));
    IlluminationModel model(
      MakeMaterial(0.0, 0.8, 0.0, 1.0), { Directional(-towardsLight, 2.0) }, kEye);
    CHECK_NEAR(model.Evaluate(kOrigin, kUp, kUp), 2.0 * 0.8 * 0.5, kTolerance);
  }
  // Phong specular: ks * (v.r)^t with r the mirror of s; v on r gives ks, v at angle a gives cos^t.
  {
    const double angle = 30.0 * M_PI / 180.0;
    const glm::dvec3 s(std::sin(angle), 0.0, std::cos(angle));
    const glm::dvec3 r(-std::sin(angle), 0.0, std::cos(angle));
    IlluminationModel model(MakeMaterial(0.0, 0.0, 0.5, 20.0), { Directional(-s) }, kEye);
    CHECK_NEAR(model.Evaluate(kOrigin, kUp, glm::vec3(r)), 0.5, kTolerance);
    const double off = 10.0 * M_PI / 180.0;
    const glm::dvec3 v(-std::sin(angle + off), 0.0, std::cos(angle + off));
    CHECK_NEAR(
      model.Evaluate(kOrigin, kUp, glm::vec3(v)), 0.5 * std::pow(std::cos(off), 20.0), 1e-5);
    // Perpendicular to r: (v.r) = 0 contributes nothing for t > 0.
    const glm::dvec3 perpendicular = glm::normalize(glm::cross(r, glm::dvec3(0, 1, 0)));
    CHECK_NEAR(model.Evaluate(kOrigin, kUp, glm::vec3(perpendicular)), 0.0, kTolerance);
  }
  // Shininess 0: 0^0 = 1 by definition, so the highlight term is ks wherever n.s > 0.
  {
    const glm::dvec3 s(0.0, 0.0, 1.0);
    IlluminationModel model(MakeMaterial(0.0, 0.0, 0.4, 0.0), { Directional(-s) }, kEye);
    const glm::vec3 sideways(1.0f, 0.0f, 0.0f); // v.r = 0
    CHECK_NEAR(model.Evaluate(kOrigin, kUp, sideways), 0.4, kTolerance);
  }
  // Huge shininess: the highlight underflows to 0 off the mirror direction, stays ks on it.
  {
    const glm::dvec3 s(0.0, 0.0, 1.0);
    IlluminationModel model(MakeMaterial(0.0, 0.0, 1.0, 1e6), { Directional(-s) }, kEye);
    const float onMirror = model.Evaluate(kOrigin, kUp, kUp);
    const float offMirror =
      model.Evaluate(kOrigin, kUp, glm::normalize(glm::vec3(0.01f, 0.0f, 1.0f)));
    CHECK_NEAR(onMirror, 1.0, kTolerance);
    CHECK(std::isfinite(offMirror));
    CHECK_NEAR(offMirror, 0.0, kTolerance);
  }
  // Attenuation laws for a light straight above at d = 3: lecture 1/(K+d), inverse square,
  // VTK's general 1/(a0 + a1 d + a2 d^2), and none.
  {
    const glm::dvec3 above(0.0, 0.0, 3.0);
    const Material m = MakeMaterial(0.0, 1.0, 0.0, 1.0);
    CHECK_NEAR(IlluminationModel(m, { Point(above, Attenuation::Lecture(1.0)) }, kEye)
                 .Evaluate(kOrigin, kUp, kUp),
      1.0 / (1.0 + 3.0), kTolerance);
    CHECK_NEAR(IlluminationModel(m, { Point(above, Attenuation::InverseSquare()) }, kEye)
                 .Evaluate(kOrigin, kUp, kUp),
      1.0 / 9.0, kTolerance);
    CHECK_NEAR(IlluminationModel(m, { Point(above, Attenuation{ 1.0, 2.0, 3.0 }) }, kEye)
                 .Evaluate(kOrigin, kUp, kUp),
      1.0 / (1.0 + 6.0 + 27.0), kTolerance);
    CHECK_NEAR(
      IlluminationModel(m, { Point(above, Attenuation::None()) }, kEye).Evaluate(kOrigin, kUp, kUp),
      1.0, kTolerance);
  }
  // The lecture's full model for a positional light at 45 degrees, viewer on the mirror ray:
  // I = Ia ka + Ii [kd cos45 + ks 1^t] / (K + d).
  {
    const glm::dvec3 light(2.0, 0.0, 2.0);
    const double d = std::sqrt(8.0);
    const double k = 0.5;
    IlluminationModel model(
      MakeMaterial(0.1, 0.6, 0.3, 30.0), { Point(light, Attenuation::Lecture(k), 1.5) }, kEye);
    const glm::vec3 v = glm::normalize(glm::vec3(-1.0f, 0.0f, 1.0f));
    const double expected = 0.1 + 1.5 * (0.6 * std::sqrt(0.5) + 0.3) / (k + d);
    CHECK_NEAR(model.Evaluate(kOrigin, kUp, v), expected, 1e-5);
  }
  // Several lights add up.
  {
    const Material m = MakeMaterial(0.05, 0.5, 0.0, 1.0);
    const Light a = Directional(glm::dvec3(0.0, 0.0, -1.0), 0.6);
    const Light b = Directional(glm::normalize(glm::dvec3(-1.0, 0.0, -1.0)), 0.8);
    const double both = IlluminationModel(m, { a, b }, kEye).Evaluate(kOrigin, kUp, kUp);
    CHECK_NEAR(both, 0.05 + 0.5 * 0.6 + 0.5 * 0.8 * std::sqrt(0.5), kTolerance);
  }
  // A directional light given by a huge or a tiny vector lights as its unit vector does (the
  // length of (1e308, 0, 1e308) overflowed, and the light lit nothing).
  {
    const Material m = MakeMaterial(0.05, 0.5, 0.0, 1.0);
    const glm::dvec3 unit = glm::normalize(glm::dvec3(-1.0, 0.0, -1.0));
    const float reference =
      IlluminationModel(m, { Directional(unit, 0.8) }, kEye).Evaluate(kOrigin, kUp, kUp);
    for (double scale : { 1e308, 1e-300 })
    {
      const float value =
        IlluminationModel(m, { Directional(unit * scale, 0.8) }, kEye).Evaluate(kOrigin, kUp, kUp);
      CHECK_NEAR(value, reference, 1e-6);
    }
  }
  // A positional light so far away that float cannot hold its distance squared (from 1.8e19)
  // lit nothing; from 1e18 on (its largest coordinate) it lights as the model's limit: a
  // directional light from where it is, with its attenuation and spot factor at that distance.
  // Without attenuation that is the directional light, bit for bit; with the lecture's 1/(K + d),
  // the ambient term alone; a far spot light lights inside its cone and not outside. At 1e17 it
  // still takes the positional path, within float roundings of the same light.
  {
    const Material m = MakeMaterial(0.05, 0.5, 0.4, 20.0);
    const glm::dvec3 towards = glm::normalize(glm::dvec3(1.0, -2.0, 3.0));
    const glm::vec3 n = glm::normalize(glm::vec3(0.2f, -0.3f, 1.0f));
    const glm::vec3 v = glm::normalize(glm::vec3(0.1f, -0.5f, 1.0f));
    const glm::vec3 p(0.3f, -0.2f, 0.1f);
    const float directional =
      IlluminationModel(m, { Directional(-towards, 0.8) }, kEye).Evaluate(p, n, v);
    CHECK(directional > 0.3f);
    auto far = [&](double distance, const glm::dvec3& eye, const Attenuation& law)
    {
      Light light = Point(eye + distance * towards, law, 0.8);
      return IlluminationModel(m, { light }, eye).Evaluate(p, n, v);
    };
    for (double distance : { 2e18, 1e20, 1e39, 1e300 }) // largest coordinates from 1.6e18 on
    {
      CHECK(far(distance, kEye, Attenuation::None()) == directional);
      CHECK(far(distance, kEye, Attenuation::Lecture(1.0)) == 0.05f);
      CHECK(far(distance, kEye, Attenuation::InverseSquare()) == 0.05f);
    }
    CHECK_NEAR(far(1e17, kEye, Attenuation::None()), directional, 1e-5);
    // The light's offset from the eye overflows double itself: 1e308 each side of the origin.
    const glm::dvec3 farEye = -1e308 * towards;
    Light opposite = Point(1e308 * towards, Attenuation::None(), 0.8);
    CHECK(IlluminationModel(m, { opposite }, farEye).Evaluate(p, n, v) == directional);
    // A spot light 1e20 away, pointed at the scene or past it.
    for (bool aimed : { true, false })
    {
      Light spot = Point(1e20 * towards, Attenuation::None(), 0.8);
      spot.coneAngleDegrees = 10.0;
      spot.spotExponent = 2.0;
      spot.direction = aimed ? -towards : towards;
      const float value = IlluminationModel(m, { spot }, kEye).Evaluate(p, n, v);
      CHECK(aimed ? value == directional : value == 0.05f);
    }
  }
  // A light behind the surface adds neither diffuse nor a highlight, even for a viewer on r.
  {
    const glm::dvec3 s(0.3, 0.0, -1.0); // below the surface
    IlluminationModel model(
      MakeMaterial(0.0, 1.0, 1.0, 1.0), { Directional(-glm::normalize(s)) }, kEye);
    const glm::vec3 r = glm::vec3(glm::normalize(glm::dvec3(-0.3, 0.0, -1.0)));
    CHECK_NEAR(model.Evaluate(kOrigin, kUp, -r), 0.0, kTolerance);
    CHECK_NEAR(model.Evaluate(kOrigin, kUp, kUp), 0.0, kTolerance);
  }
  // A light on the surface (d = 0) with K = 0 or the inverse-square law: finite, and the
  // attenuation is capped at 1 / kMinAttenuationDenominator.
  {
    const Material m = MakeMaterial(0.0, 1.0, 1.0, 5.0);
    for (const Attenuation& law : { Attenuation::Lecture(0.0), Attenuation::InverseSquare() })
    {
      const float value =
        IlluminationModel(m, { Point(glm::dvec3(0.0), law) }, kEye).Evaluate(kOrigin, kUp, kUp);
      CHECK(std::isfinite(value));
      CHECK_NEAR(value, 2.0 / kMinAttenuationDenominator, 1.0); // kd*1 + ks*1, times the cap
    }
  }
  // Terms: what the scene uses, and no specular work when ks = 0.
  {
    IlluminationModel diffuseOnly(
      MakeMaterial(0.1, 1.0, 0.0, 30.0), { Directional({ 0, 0, -1 }) }, kEye);
    CHECK(!diffuseOnly.UsesSpecular());
    CHECK(diffuseOnly.Terms() == (std::vector<std::string>{ "ambient", "diffuse" }));
    IlluminationModel full(
      MakeMaterial(0.1, 1.0, 0.5, 30.0), { Point({ 1, 1, 1 }, Attenuation::Lecture(1.0)) }, kEye);
    CHECK(full.Terms() ==
      (std::vector<std::string>{ "ambient", "diffuse", "specular", "attenuation" }));
  }
  // PowUnit, the vectorisable x^t of the highlight and the spot cone: exact where the model
  // needs it exact, and within a few float roundings of std::pow (in double) elsewhere.
  {
    CHECK(PowUnit(0.0f, 0.0f) == 1.0f); // 0^0 = 1 by definition
    CHECK(PowUnit(0.0f, 30.0f) == 0.0f);
    CHECK(PowUnit(0.0f, 1e-3f) == 0.0f);
    CHECK(PowUnit(0.37f, 0.0f) == 1.0f);
    CHECK(PowUnit(1.0f, 1e6f) == 1.0f);
    CHECK(PowUnit(1.0f, 3e38f) == 1.0f);
    CHECK(PowUnit(0.5f, 1.0f) == 0.5f);
    CHECK(PowUnit(0.5f, 10.0f) == 1.0f / 1024.0f);
    CHECK(PowUnit(0.999f, 1e7f) == 0.0f); // underflows to 0, never NaN
    CHECK(PowUnit(1e-40f, 0.5f) > 0.0f);  // subnormal bases are handled
    CHECK(std::isnan(PowUnit(0.5f, 1.0f)) == false);
    double worst = 0.0;
    for (float t : { 0.25f, 1.0f, 5.0f, 30.0f, 128.0f, 1000.0f, 1e5f })
    {
      for (int i = 1; i <= 20000; ++i)
      {
        const float x = i == 20000 ? 1.0f : std::pow(float(i) / 20000.0f, 0.25f);
        const double expected = std::pow(double(x), double(t));
        const float actual = PowUnit(x, t);
        CHECK(std::isfinite(actual) && actual >= 0.0f && actual <= 1.0f);
        if (expected > 1e-30)
        {
          // The exponent t log2 x carries log2's relative error, magnified by |t log2 x|:
          // for results above 1e-30 that is at most ~100, hence the bound.
          const double relative = std::abs(actual - expected) / expected;
          const double bound = 4e-7 * (1.0 + std::abs(double(t) * std::log2(double(x))));
          CHECK(relative <= bound);
          worst = std::max(worst, relative / bound);
        }
        else
        {
          CHECK(actual <= 1e-29f);
        }
      }
    }
    std::cout << "PowUnit: worst error " << worst << " of its bound\n";
    // A loop of it (vectorised in this build) gives what each scalar call gives, bit for bit.
    std::vector<float> x(1031), vectorised(x.size());
    for (std::size_t i = 0; i < x.size(); ++i)
    {
      x[i] = float(i) / float(x.size() - 1);
    }
    const float t = 37.5f;
    for (std::size_t i = 0; i < x.size(); ++i)
    {
      vectorised[i] = PowUnit(x[i], t);
    }
    for (std::size_t i = 0; i < x.size(); ++i)
    {
      volatile float xi = x[i]; // one call at a time
      CHECK(PowUnit(xi, t) == vectorised[i]);
    }
  }
  return coretest::Finish();
}
