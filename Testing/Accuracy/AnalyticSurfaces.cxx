#include "AnalyticSurfaces.h"

#include "Polynomial.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace scanshade
{
namespace accuracy
{

namespace
{
constexpr double kPi = 3.14159265358979323846;

double WrapAngle(double angle)
{
  angle = std::fmod(angle, 2.0 * kPi);
  return angle < 0.0 ? angle + 2.0 * kPi : angle;
}

// [t0, t1] of the ray inside a sphere; false if it misses or the sphere is behind the origin.
bool SphereInterval(const Ray& ray, const glm::dvec3& centre, double radius, double& t0, double& t1)
{
  const glm::dvec3 oc = ray.Origin - centre;
  const double b = glm::dot(oc, ray.Direction);
  // The distance of the centre from the ray, computed without the cancellation of b^2 - c.
  const glm::dvec3 closest = oc - b * ray.Direction;
  const double discriminant = radius * radius - glm::dot(closest, closest);
  if (discriminant < 0.0)
  {
    return false;
  }
  const double h = std::sqrt(discriminant);
  t0 = -b - h;
  t1 = -b + h;
  return t1 > 0.0;
}
} // namespace

glm::dvec3 Sphere::Position(double u, double v) const
{
  return this->Centre + this->Radius * this->Normal(u, v);
}

glm::dvec3 Sphere::Normal(double u, double v) const
{
  return { std::sin(v) * std::sin(u), std::cos(v), std::sin(v) * std::cos(u) };
}

bool Sphere::Intersect(const Ray& ray, SurfaceHit& hit) const
{
  double t0, t1;
  if (!SphereInterval(ray, this->Centre, this->Radius, t0, t1))
  {
    return false;
  }
  hit.T = t0 > 0.0 ? t0 : t1;
  hit.Point = ray.Origin + hit.T * ray.Direction;
  hit.Normal = glm::normalize(hit.Point - this->Centre);
  hit.U = WrapAngle(std::atan2(hit.Normal.x, hit.Normal.z));
  hit.V = std::acos(std::clamp(hit.Normal.y, -1.0, 1.0));
  return true;
}

glm::dvec3 Torus::Position(double u, double v) const
{
  const double rho = this->RingRadius + this->TubeRadius * std::cos(v);
  return this->Centre +
    glm::dvec3(rho * std::cos(u), rho * std::sin(u), this->TubeRadius * std::sin(v));
}

glm::dvec3 Torus::Normal(double u, double v) const
{
  return { std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v) };
}

double Torus::Implicit(const glm::dvec3& p) const
{
  const glm::dvec3 q = p - this->Centre;
  const double R2 = this->RingRadius * this->RingRadius;
  const double s = glm::dot(q, q) + R2 - this->TubeRadius * this->TubeRadius;
  return s * s - 4.0 * R2 * (q.x * q.x + q.y * q.y);
}

int Torus::IntersectAll(const Ray& ray, double tMax, double* t) const
{
  double t0, t1;
  const double bound = this->RingRadius + this->TubeRadius;
  // A little beyond the bounding sphere, so a hit on it is not lost at an interval end.
  if (!SphereInterval(ray, this->Centre, bound * (1.0 + 1e-9), t0, t1))
  {
    return 0;
  }
  const double start = std::max(t0, 0.0);
  const double end = std::min(t1, tMax);
  if (!(start <= end))
  {
    return 0;
  }
  // q(s) = o + s d with o the ray point at T = start relative to the centre: |o| <= R + r.
  const glm::dvec3 o = ray.Origin + start * ray.Direction - this->Centre;
  const glm::dvec3& d = ray.Direction;
  const double R2 = this->RingRadius * this->RingRadius;
  const double dd = glm::dot(d, d);
  const double beta = 2.0 * glm::dot(o, d);
  const double gamma = glm::dot(o, o) + R2 - this->TubeRadius * this->TubeRadius;
  const double A = d.x * d.x + d.y * d.y;
  const double B = 2.0 * (o.x * d.x + o.y * d.y);
  const double C = o.x * o.x + o.y * o.y;
  // (dd s^2 + beta s + gamma)^2 - 4 R^2 (A s^2 + B s + C)
  const double c[5] = {
    gamma * gamma - 4.0 * R2 * C,
    2.0 * beta * gamma - 4.0 * R2 * B,
    beta * beta + 2.0 * dd * gamma - 4.0 * R2 * A,
    2.0 * dd * beta,
    dd * dd,
  };
  double s[4];
  const int count = RealRootsInInterval(c, 4, 0.0, end - start, s);
  for (int k = 0; k < count; ++k)
  {
    t[k] = start + s[k];
  }
  return count;
}

bool Torus::Intersect(const Ray& ray, SurfaceHit& hit) const
{
  double t[4];
  const int count = this->IntersectAll(ray, std::numeric_limits<double>::infinity(), t);
  for (int k = 0; k < count; ++k)
  {
    if (t[k] > 0.0)
    {
      hit.T = t[k];
      hit.Point = ray.Origin + hit.T * ray.Direction;
      const glm::dvec3 q = hit.Point - this->Centre;
      const double rho = std::sqrt(q.x * q.x + q.y * q.y);
      hit.U = WrapAngle(std::atan2(q.y, q.x));
      hit.V = WrapAngle(std::atan2(q.z, rho - this->RingRadius));
      // The exact normal: from the tube's centre circle to the point.
      const glm::dvec3 ring = rho > 0.0 ? glm::dvec3(q.x / rho, q.y / rho, 0.0) * this->RingRadius
                                        : glm::dvec3(this->RingRadius, 0.0, 0.0);
      hit.Normal = glm::normalize(q - ring);
      return true;
    }
  }
  return false;
}

double WavePlane::Height(double x) const
{
  return this->Amplitude * std::sin(this->WaveNumber * x);
}

glm::dvec3 WavePlane::Position(double u, double v) const
{
  return { u, v, this->Height(u) };
}

glm::dvec3 WavePlane::Normal(double u, double) const
{
  const double slope = this->Amplitude * this->WaveNumber * std::cos(this->WaveNumber * u);
  return glm::normalize(glm::dvec3(-slope, 0.0, 1.0));
}

bool WavePlane::Intersect(const Ray& ray, SurfaceHit& hit) const
{
  // Clip the ray to the box |x|, |y| <= HalfSize, |z| <= Amplitude (slabs).
  const double lows[3] = { -this->HalfSize, -this->HalfSize, -this->Amplitude };
  const double highs[3] = { this->HalfSize, this->HalfSize, this->Amplitude };
  double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 3; ++axis)
  {
    const double o = ray.Origin[axis], d = ray.Direction[axis];
    if (d == 0.0)
    {
      if (o < lows[axis] || o > highs[axis])
      {
        return false;
      }
      continue;
    }
    double a = (lows[axis] - o) / d, b = (highs[axis] - o) / d;
    if (a > b)
    {
      std::swap(a, b);
    }
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  if (!(t0 <= t1))
  {
    return false;
  }
  auto f = [&](double t)
  {
    const glm::dvec3 p = ray.Origin + t * ray.Direction;
    return p.z - this->Height(p.x);
  };
  // |df/dt| <= |dz| + A K |dx|: a step of |f| / L cannot pass a zero of f.
  const double lipschitz =
    std::abs(ray.Direction.z) + this->Amplitude * this->WaveNumber * std::abs(ray.Direction.x);
  const double minimumStep = 1e-6 * this->HalfSize;
  double t = t0;
  double ft = f(t);
  while (ft != 0.0 && t < t1)
  {
    const double next = std::min(t1, t + std::max(std::abs(ft) / lipschitz, minimumStep));
    const double fnext = f(next);
    if ((fnext < 0.0) != (ft < 0.0) || fnext == 0.0)
    {
      // Bisection of [t, next] to full double precision.
      double a = t, b = next, fa = ft;
      for (int iteration = 0; iteration < 100 && b - a > 0.0; ++iteration)
      {
        const double m = 0.5 * (a + b);
        if (m <= a || m >= b)
        {
          break;
        }
        const double fm = f(m);
        if ((fm < 0.0) == (fa < 0.0) && fm != 0.0)
        {
          a = m;
          fa = fm;
        }
        else
        {
          b = m;
        }
      }
      t = 0.5 * (a + b);
      ft = 0.0;
      break;
    }
    t = next;
    ft = fnext;
  }
  if (ft != 0.0)
  {
    return false;
  }
  hit.T = t;
  hit.Point = ray.Origin + t * ray.Direction;
  hit.U = hit.Point.x;
  hit.V = hit.Point.y;
  hit.Normal = this->Normal(hit.U, hit.V);
  return std::abs(hit.U) <= this->HalfSize && std::abs(hit.V) <= this->HalfSize;
}

} // namespace accuracy
} // namespace scanshade
