#include "BumpMap.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace scanshade
{
namespace
{
// Where a texture coordinate falls between two texel centres: columns i0, i1 and the weight t
// of i1. Returns false for a non-finite coordinate.
struct Lerp
{
  int i0 = 0;
  int i1 = 0;
  double t = 0.0;
};

bool Locate(double u, int n, WrapMode wrap, Lerp& out)
{
  if (!std::isfinite(u))
  {
    return false;
  }
  if (wrap == WrapMode::Repeat)
  {
    u -= std::floor(u); // [0, 1]: 1 only for tiny negative u, which still maps consistently
    const double x = u * n - 0.5;
    const double x0 = std::floor(x);
    const int i = static_cast<int>(x0); // in [-1, n - 1]
    out.i0 = i < 0 ? n - 1 : i;
    out.i1 = i + 1 == n ? 0 : i + 1;
    out.t = x - x0;
  }
  else
  {
    const double x = std::min(std::max(u * n - 0.5, 0.0), static_cast<double>(n - 1));
    const double x0 = std::floor(x);
    out.i0 = static_cast<int>(x0);
    out.i1 = std::min(out.i0 + 1, n - 1);
    out.t = x - x0;
  }
  return true;
}

// The two neighbours of texel i along an axis of n texels for a central difference, and the
// reciprocal of their distance in texels (0: no derivative along this axis).
struct Stencil
{
  int lo = 0;
  int hi = 0;
  double invDistance = 0.0;
};

Stencil Neighbours(int i, int n, WrapMode wrap)
{
  if (wrap == WrapMode::Repeat)
  {
    if (n < 3)
    {
      return { i, i, 0.0 }; // one texel, or two (both neighbours are the same texel)
    }
    return { i == 0 ? n - 1 : i - 1, i == n - 1 ? 0 : i + 1, 0.5 };
  }
  const int lo = std::max(i - 1, 0);
  const int hi = std::min(i + 1, n - 1);
  if (hi == lo)
  {
    return { i, i, 0.0 };
  }
  return { lo, hi, 1.0 / (hi - lo) };
}

// a + t (b - a): exact when a == b, so constant maps sample exactly.
inline double Mix(double a, double b, double t)
{
  return a + t * (b - a);
}

inline double Bilinear(double a, double b, double c, double d, double tx, double ty)
{
  return Mix(Mix(a, b, tx), Mix(c, d, tx), ty);
}

inline bool Finite(const glm::dvec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

inline bool Finite(const glm::vec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
} // namespace

float SampleHeight(const HeightMap& map, const glm::vec2& uv)
{
  Lerp x, y;
  if (!map.IsValid() || !Locate(uv.x, map.Width, map.Wrap, x) ||
    !Locate(uv.y, map.Height, map.Wrap, y))
  {
    return 0.0f;
  }
  return static_cast<float>(Bilinear(
    map.At(x.i0, y.i0), map.At(x.i1, y.i0), map.At(x.i0, y.i1), map.At(x.i1, y.i1), x.t, y.t));
}

glm::vec2 HeightGradient(const HeightMap& map, const glm::vec2& uv)
{
  Lerp x, y;
  if (!map.IsValid() || !Locate(uv.x, map.Width, map.Wrap, x) ||
    !Locate(uv.y, map.Height, map.Wrap, y))
  {
    return glm::vec2(0.0f);
  }
  // The central differences at the four texel centres around (u, v), each
  // (s(hi) - s(lo)) / distance, in height units per unit of u and v.
  const Stencil sx0 = Neighbours(x.i0, map.Width, map.Wrap);
  const Stencil sx1 = Neighbours(x.i1, map.Width, map.Wrap);
  const Stencil sy0 = Neighbours(y.i0, map.Height, map.Wrap);
  const Stencil sy1 = Neighbours(y.i1, map.Height, map.Wrap);
  auto du = [&map](const Stencil& s, int j)
  { return (static_cast<double>(map.At(s.hi, j)) - map.At(s.lo, j)) * s.invDistance; };
  auto dv = [&map](const Stencil& s, int i)
  { return (static_cast<double>(map.At(i, s.hi)) - map.At(i, s.lo)) * s.invDistance; };
  const double fu =
    Bilinear(du(sx0, y.i0), du(sx1, y.i0), du(sx0, y.i1), du(sx1, y.i1), x.t, y.t) * map.Width;
  const double fv =
    Bilinear(dv(sy0, x.i0), dv(sy0, x.i1), dv(sy1, x.i0), dv(sy1, x.i1), x.t, y.t) * map.Height;
  return glm::vec2(static_cast<float>(fu), static_cast<float>(fv));
}

BumpFrame MakeBumpFrame(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2,
  const glm::dvec2& uv0, const glm::dvec2& uv1, const glm::dvec2& uv2)
{
  BumpFrame frame;
  const glm::dvec3 e1 = p1 - p0;
  const glm::dvec3 e2 = p2 - p0;
  const glm::dvec2 t1 = uv1 - uv0;
  const glm::dvec2 t2 = uv2 - uv0;
  const double a = t1.x * t2.y;
  const double b = t2.x * t1.y;
  const double det = a - b;
  // Degenerate in (u, v): the determinant is zero, or lost in the rounding of its two products
  // (texture coordinates usually arrive in float, about 1e-7 relative).
  const double magnitude = std::max(std::abs(a), std::abs(b));
  if (!std::isfinite(det) || !(std::abs(det) > 1e-7 * magnitude))
  {
    return frame;
  }
  const glm::dvec3 pu = (e1 * t2.y - e2 * t1.y) / det;
  const glm::dvec3 pv = (e2 * t1.x - e1 * t2.x) / det;
  const glm::dvec3 n = glm::cross(pu, pv);
  const double lengthN = glm::length(n);
  // Degenerate in space: zero area, or P_u and P_v (relatively) parallel.
  if (!Finite(pu) || !Finite(pv) || !std::isfinite(lengthN) ||
    !(lengthN > 1e-7 * glm::length(pu) * glm::length(pv)))
  {
    return frame;
  }
  frame.Pu = glm::vec3(pu);
  frame.Pv = glm::vec3(pv);
  frame.PuOverN = glm::vec3(pu / lengthN);
  frame.PvOverN = glm::vec3(pv / lengthN);
  frame.Axis = glm::vec3(n / lengthN);
  if (!Finite(frame.Pu) || !Finite(frame.Pv) || !Finite(frame.PuOverN) || !Finite(frame.PvOverN))
  {
    return BumpFrame{}; // beyond float range
  }
  frame.Valid = true;
  return frame;
}

BumpFrame MakeBumpFrame(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2)
{
  return MakeBumpFrame(
    p0, p1, p2, glm::dvec2(0.0, 0.0), glm::dvec2(1.0, 0.0), glm::dvec2(0.0, 1.0));
}

glm::vec3 BlinnOffset(const BumpFrame& frame, const glm::vec3& n, const glm::vec2& dF)
{
  if (!frame.Valid)
  {
    return glm::vec3(0.0f);
  }
  const glm::vec3 offset =
    dF.x * glm::cross(n, frame.PvOverN) - dF.y * glm::cross(n, frame.PuOverN);
  return glm::dot(n, frame.Axis) < 0.0f ? -offset : offset;
}

glm::vec3 PerturbNormal(const glm::vec3& n, const glm::vec3& offset, float scale)
{
  if (scale == 0.0f || (offset.x == 0.0f && offset.y == 0.0f && offset.z == 0.0f))
  {
    return n;
  }
  // In double: a large scale or offset must not overflow the length.
  const glm::dvec3 m = glm::dvec3(n) + static_cast<double>(scale) * glm::dvec3(offset);
  const double length = glm::length(m);
  if (!(length > 0.0) || !std::isfinite(length))
  {
    return n;
  }
  return glm::vec3(m / length);
}

glm::vec3 BumpNormal(const HeightMap& map, const BumpFrame& frame, float scale, const glm::vec2& uv,
  const glm::vec3& n)
{
  if (scale == 0.0f || !frame.Valid)
  {
    return n;
  }
  return PerturbNormal(n, BlinnOffset(frame, n, HeightGradient(map, uv)), scale);
}

} // namespace scanshade
