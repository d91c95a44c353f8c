// Unit tests of the VTK-free bump mapping core (Filters/Core/BumpMap.h): sampling, derivatives,
// the tangent frame, Blinn's offset, and the per-pixel function's convergence.

#include "../Core/CoreTest.h"

#include "BumpMap.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <vector>

using namespace scanshade;

namespace
{
const double kPi = 3.14159265358979323846;

HeightMap Ramp(int w, int h, float a, float b, WrapMode wrap)
{
  // s(i, j) = a * i + b * j
  HeightMap map;
  map.Width = w;
  map.Height = h;
  map.Wrap = wrap;
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      map.Samples.push_back(a * i + b * j);
    }
  }
  return map;
}

bool SameBits(const glm::vec3& a, const glm::vec3& b)
{
  return std::memcmp(&a, &b, sizeof(a)) == 0;
}

bool Finite(const glm::vec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

void TestSampling()
{
  HeightMap map = Ramp(4, 3, 1.0f, 10.0f, WrapMode::Clamp);
  // Texel centres give the samples; halfway between, the mean.
  CHECK_NEAR(SampleHeight(map, { 0.125f, 0.5f }), 10.0, 1e-5);
  CHECK_NEAR(SampleHeight(map, { 0.375f, 1.0f / 6.0f }), 1.0, 1e-5);
  CHECK_NEAR(SampleHeight(map, { 0.25f, 0.5f }), 10.5, 1e-5);
  // Clamp: beyond the edge centres, the edge texels.
  CHECK_NEAR(SampleHeight(map, { -3.0f, 0.5f }), 10.0, 1e-5);
  CHECK_NEAR(SampleHeight(map, { 0.99f, 7.0f }), 23.0, 1e-5);
  // Repeat: the map tiles; between the last and the first texel, their mean.
  map.Wrap = WrapMode::Repeat;
  CHECK_NEAR(SampleHeight(map, { 1.375f, 1.0f / 6.0f }), 1.0, 1e-5);
  CHECK_NEAR(SampleHeight(map, { -0.625f, 1.0f / 6.0f }), 1.0, 1e-5);
  CHECK_NEAR(SampleHeight(map, { 0.0f, 1.0f / 6.0f }), 1.5, 1e-5);
  CHECK_NEAR(SampleHeight(map, { 1.0f, 1.0f / 6.0f }), 1.5, 1e-5);
  CHECK_NEAR(SampleHeight(map, { -1e-9f, 1.0f / 6.0f }), 1.5, 1e-5);
  // Invalid maps and coordinates: 0, never NaN.
  const float nan = std::numeric_limits<float>::quiet_NaN();
  CHECK(SampleHeight(map, { nan, 0.5f }) == 0.0f);
  CHECK(SampleHeight(HeightMap{}, { 0.5f, 0.5f }) == 0.0f);
  CHECK(HeightGradient(map, { 0.5f, std::numeric_limits<float>::infinity() }) == glm::vec2(0.0f));
}

void TestDerivatives()
{
  // A linear ramp: with Clamp the slope is exact everywhere, the border included (one-sided
  // differences there). Texel spacing 1/4 in u, 1/3 in v: dF/du = 4 a, dF/dv = 3 b.
  HeightMap map = Ramp(4, 3, 1.0f, 10.0f, WrapMode::Clamp);
  for (float u : { -0.5f, 0.0f, 0.1f, 0.125f, 0.5f, 0.8f, 0.875f, 1.0f, 2.0f })
  {
    for (float v : { 0.0f, 0.2f, 0.5f, 0.9f, 1.0f })
    {
      const glm::vec2 g = HeightGradient(map, { u, v });
      CHECK_NEAR(g.x, 4.0, 1e-4);
      CHECK_NEAR(g.y, 30.0, 1e-4);
    }
  }
  // Repeat: exact between interior texel centres (the wrap makes the ramp a sawtooth).
  map.Wrap = WrapMode::Repeat;
  const glm::vec2 g = HeightGradient(map, { 0.45f, 0.5f });
  CHECK_NEAR(g.x, 4.0, 1e-4);
  CHECK_NEAR(g.y, 30.0, 1e-4);
  // One texel wide (or two, with Repeat): no derivative along that axis.
  CHECK(HeightGradient(Ramp(1, 3, 1.0f, 1.0f, WrapMode::Clamp), { 0.3f, 0.5f }).x == 0.0f);
  CHECK(HeightGradient(Ramp(2, 3, 1.0f, 1.0f, WrapMode::Repeat), { 0.3f, 0.5f }).x == 0.0f);
  CHECK_NEAR(HeightGradient(Ramp(2, 3, 1.0f, 1.0f, WrapMode::Clamp), { 0.3f, 0.5f }).x, 2.0, 1e-5);
  // A constant map: exactly zero.
  HeightMap flat = Ramp(5, 5, 0.0f, 0.0f, WrapMode::Repeat);
  for (float& s : flat.Samples)
  {
    s = 0.7f;
  }
  CHECK(HeightGradient(flat, { 0.31f, 0.77f }) == glm::vec2(0.0f));
  CHECK_NEAR(SampleHeight(flat, { 0.31f, 0.77f }), 0.7f, 0.0);
}

void TestFrame()
{
  // A plane z = 1 parameterised by u = (x - 1) / 2 and v = (y + 3) / 4 (any triangle of it):
  // P_u = (2, 0, 0), P_v = (0, 4, 0).
  const glm::dvec3 p0(1, -3, 1), p1(3, -3, 1), p2(1.5, 1, 1);
  auto uv = [](const glm::dvec3& p) { return glm::dvec2((p.x - 1) / 2, (p.y + 3) / 4); };
  BumpFrame f = MakeBumpFrame(p0, p1, p2, uv(p0), uv(p1), uv(p2));
  CHECK(f.Valid);
  CHECK_NEAR(glm::length(f.Pu - glm::vec3(2, 0, 0)), 0.0, 1e-6);
  CHECK_NEAR(glm::length(f.Pv - glm::vec3(0, 4, 0)), 0.0, 1e-6);
  CHECK_NEAR(glm::length(f.PuOverN - glm::vec3(0.25, 0, 0)), 0.0, 1e-7);
  CHECK_NEAR(glm::length(f.Axis - glm::vec3(0, 0, 1)), 0.0, 1e-7);

  // Blinn on that plane for F(x, y) = 0.3 x + 0.1 y: F_u = 0.6, F_v = 0.4, and the displaced
  // surface's normal is (-0.3, -0.1, 1) normalised.
  const glm::vec3 n(0, 0, 1);
  const glm::vec3 expected = glm::normalize(glm::vec3(-0.3f, -0.1f, 1.0f));
  glm::vec3 got = PerturbNormal(n, BlinnOffset(f, n, { 0.6f, 0.4f }), 1.0f);
  CHECK_NEAR(glm::length(got - expected), 0.0, 1e-6);
  // The scale multiplies the height: scale 2 with half the derivatives is the same surface.
  got = PerturbNormal(n, BlinnOffset(f, n, { 0.3f, 0.2f }), 2.0f);
  CHECK_NEAR(glm::length(got - expected), 0.0, 1e-6);

  // A mirrored parameterisation (u runs along -x, so P_u x P_v = -z) of the same height field:
  // the same displaced surface along n, the same normal.
  auto uvm = [](const glm::dvec3& p) { return glm::dvec2((1 - p.x) / 2, (p.y + 3) / 4); };
  BumpFrame m = MakeBumpFrame(p0, p1, p2, uvm(p0), uvm(p1), uvm(p2));
  CHECK(m.Valid);
  CHECK_NEAR(m.Axis.z, -1.0, 1e-7);
  got = PerturbNormal(n, BlinnOffset(m, n, { -0.6f, 0.4f }), 1.0f);
  CHECK_NEAR(glm::length(got - expected), 0.0, 1e-6);
  // Normals on the other side: the surface is displaced along -z, z = -F, and its normal on
  // that side is (-0.3, -0.1, -1) normalised.
  got = PerturbNormal(-n, BlinnOffset(f, -n, { 0.6f, 0.4f }), 1.0f);
  CHECK_NEAR(glm::length(got - glm::vec3(expected.x, expected.y, -expected.z)), 0.0, 1e-6);
  // The offset is perpendicular to the normal it was computed for, even a tilted one.
  const glm::vec3 tilted = glm::normalize(glm::vec3(0.2f, -0.1f, 1.0f));
  CHECK_NEAR(glm::dot(BlinnOffset(f, tilted, { 0.6f, 0.4f }), tilted), 0.0, 1e-7);

  // The triangle's own parameterisation: a linear height h gives its exact surface gradient.
  // Triangle in the plane x + y + z = 1 with h = p.x: gradient = projection of (1,0,0).
  const glm::dvec3 q0(1, 0, 0), q1(0, 1, 0), q2(0, 0, 1);
  BumpFrame own = MakeBumpFrame(q0, q1, q2);
  CHECK(own.Valid);
  const glm::vec3 nq = glm::normalize(glm::vec3(1, 1, 1));
  const glm::vec3 offset = BlinnOffset(own, nq, { float(q1.x - q0.x), float(q2.x - q0.x) });
  const glm::vec3 grad = glm::vec3(1, 0, 0) - glm::dot(glm::vec3(1, 0, 0), nq) * nq;
  CHECK_NEAR(glm::length(offset + grad), 0.0, 1e-6);
}

void TestDegenerate()
{
  const glm::vec3 n = glm::normalize(glm::vec3(0.1f, 0.2f, 1.0f));
  HeightMap map = Ramp(8, 8, 1.0f, 2.0f, WrapMode::Repeat);
  const glm::dvec3 p0(0, 0, 0), p1(1, 0, 0), p2(0, 1, 0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const BumpFrame frames[] = {
    // all three (u, v) equal, collinear (u, v), nearly collinear (u, v)
    MakeBumpFrame(p0, p1, p2, { 0.3, 0.3 }, { 0.3, 0.3 }, { 0.3, 0.3 }),
    MakeBumpFrame(p0, p1, p2, { 0, 0 }, { 0.5, 0.5 }, { 1, 1 }),
    MakeBumpFrame(p0, p1, p2, { 0, 0 }, { 0.5, 0.5 }, { 1, 1 + 1e-12 }),
    // zero area in space, a repeated point, non-finite points or (u, v)
    MakeBumpFrame(p0, p1, glm::dvec3(2, 0, 0), { 0, 0 }, { 1, 0 }, { 0, 1 }),
    MakeBumpFrame(p0, p0, p2),
    MakeBumpFrame(p0, glm::dvec3(nan, 0, 0), p2),
    MakeBumpFrame(p0, p1, p2, { 0, 0 }, { nan, 0 }, { 0, 1 }),
    MakeBumpFrame(p0, p1, glm::dvec3(0, 1e300, 0), { 0, 0 }, { 1, 0 }, { 0, 1e-300 }),
  };
  for (const BumpFrame& f : frames)
  {
    CHECK(!f.Valid);
    CHECK(BlinnOffset(f, n, { 3.0f, 4.0f }) == glm::vec3(0.0f));
    CHECK(SameBits(BumpNormal(map, f, 5.0f, { 0.4f, 0.6f }, n), n));
  }
  // Huge offsets and scales never give NaN: a unit vector, or n.
  const BumpFrame f = MakeBumpFrame(p0, p1, p2);
  const glm::vec3 big = PerturbNormal(n, BlinnOffset(f, n, { 1e30f, 1e30f }), 1e30f);
  CHECK(Finite(big));
  CHECK_NEAR(glm::length(big), 1.0, 1e-6);
  const float inf = std::numeric_limits<float>::infinity();
  CHECK(Finite(PerturbNormal(n, glm::vec3(inf, 0, 0), 1.0f)));
}

void TestIdentity()
{
  // Scale 0 returns the input bit for bit, even a non-unit one; so does a flat map.
  const glm::vec3 n(0.3f, -0.7f, 2.1f);
  HeightMap map = Ramp(8, 8, 1.0f, 2.0f, WrapMode::Repeat);
  HeightMap flat = Ramp(8, 8, 0.0f, 0.0f, WrapMode::Clamp);
  const BumpFrame f =
    MakeBumpFrame({ 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0 }, { 1, 0 }, { 0, 1 });
  CHECK(SameBits(BumpNormal(map, f, 0.0f, { 0.4f, 0.6f }, n), n));
  CHECK(SameBits(BumpNormal(map, f, -0.0f, { 0.4f, 0.6f }, n), n));
  CHECK(SameBits(PerturbNormal(n, glm::vec3(1, 2, 3), 0.0f), n));
  CHECK(SameBits(BumpNormal(flat, f, 3.0f, { 0.4f, 0.6f }, n), n));
  // A non-zero scale gives unit length.
  CHECK_NEAR(glm::length(BumpNormal(map, f, 0.01f, { 0.4f, 0.6f }, glm::normalize(n))), 1.0, 1e-6);
}

// Per pixel on the plane z = 0, (u, v) = (x, y), height image s = sin(k u), k = 2 pi m, sampled
// at the texel centres, F = a s: the normal of the displaced surface is (-a k cos(k x), 0, 1)
// normalised. Maximum angle error over a fine set of (u, v), for texture widths 16 .. 1024:
// central differences and linear interpolation of them are both O(texel^2), so the error falls
// by about 4 per doubling.
void TestConvergence()
{
  const int m = 2;
  const double k = 2 * kPi * m;
  const double a = 0.5 / k; // slopes up to 0.5
  const BumpFrame f =
    MakeBumpFrame({ 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0 }, { 1, 0 }, { 0, 1 });
  const glm::vec3 n(0, 0, 1);
  std::vector<double> errors;
  std::printf("per-pixel BumpNormal, h = a sin(kx), a k = 0.5, %d periods; max angle error over "
              "4001 (u, v):\n",
    m);
  for (int width = 16; width <= 1024; width *= 2)
  {
    HeightMap map;
    map.Width = width;
    map.Height = 4;
    map.Wrap = WrapMode::Repeat;
    for (int j = 0; j < map.Height; ++j)
    {
      for (int i = 0; i < width; ++i)
      {
        map.Samples.push_back(static_cast<float>(std::sin(k * (i + 0.5) / width)));
      }
    }
    double worst = 0;
    for (int s = 0; s <= 4000; ++s)
    {
      const double u = s / 4000.0;
      const glm::vec3 got = BumpNormal(map, f, float(a), { float(u), 0.37f }, n);
      const glm::dvec3 exact = glm::normalize(glm::dvec3(-a * k * std::cos(k * u), 0, 1));
      const double c = glm::dot(glm::dvec3(got), exact);
      const double angle = std::atan2(glm::length(glm::cross(glm::dvec3(got), exact)), c);
      worst = std::max(worst, angle);
    }
    errors.push_back(worst);
    const double rate = errors.size() > 1 ? std::log2(errors[errors.size() - 2] / worst) : 0.0;
    std::printf("  width %5d  max error %.3e rad", width, worst);
    if (errors.size() > 1)
    {
      std::printf("  rate %.2f", rate);
      CHECK(rate > 1.8 && rate < 2.2);
    }
    std::printf("\n");
  }
  CHECK(errors.back() < 2e-5);
}
} // namespace

int main()
{
  TestSampling();
  TestDerivatives();
  TestFrame();
  TestDegenerate();
  TestIdentity();
  TestConvergence();
  return coretest::Finish();
}
