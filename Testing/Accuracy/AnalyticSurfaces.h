// Exact surfaces for the analytic reference: ray intersection, the exact unit normal, and the
// surface parameters (u, v) of a point, which tell which cell of the tessellated mesh lies
// under it. Nothing here touches the rasterizer: the reference is computed on its own path.
//
// Each surface is also the parametric source of the meshes the benchmark renders
// (AccuracyMeshes.h): Position(u, v) and Normal(u, v) are the same functions.
#pragma once

#include <glm/vec3.hpp>

namespace scanshade
{
namespace accuracy
{

struct Ray
{
  glm::dvec3 Origin;
  glm::dvec3 Direction; // unit
};

struct SurfaceHit
{
  double T = 0.0;    // ray parameter (distance, the direction being unit)
  glm::dvec3 Point;  // world
  glm::dvec3 Normal; // world, unit, outward (the side the mesh winding faces)
  double U = 0.0;    // surface parameters of the point
  double V = 0.0;
};

/// Sphere of radius R about Centre, its axis (the poles) along world +y:
/// P(u, v) = C + R (sin v sin u, cos v, sin v cos u), u in [0, 2 pi) longitude, v in [0, pi]
/// colatitude from +y.
struct Sphere
{
  glm::dvec3 Centre{ 0.0 };
  double Radius = 1.0;

  glm::dvec3 Position(double u, double v) const;
  glm::dvec3 Normal(double u, double v) const;
  /// The nearest hit with T > 0; false if the ray misses.
  bool Intersect(const Ray& ray, SurfaceHit& hit) const;
};

/// Torus about Centre with its axis along world +z: ring radius R (centre to tube centre), tube
/// radius r < R. P(u, v) = C + ((R + r cos v) cos u, (R + r cos v) sin u, r sin v).
struct Torus
{
  glm::dvec3 Centre{ 0.0 };
  double RingRadius = 1.0;
  double TubeRadius = 0.4;

  glm::dvec3 Position(double u, double v) const;
  glm::dvec3 Normal(double u, double v) const;
  /// The implicit function (|q|^2 + R^2 - r^2)^2 - 4 R^2 (qx^2 + qy^2), q = p - C: zero on
  /// the surface, negative inside the tube.
  double Implicit(const glm::dvec3& p) const;
  /// All hits along the ray with T in [0, tMax], ascending; returns how many (at most 4).
  /// The quartic in T is solved by root isolation (Polynomial.h) on the stretch of the ray
  /// inside the bounding sphere, in a parameter shifted to that stretch's start so its
  /// coefficients are of the torus's size, not of the camera distance's.
  int IntersectAll(const Ray& ray, double tMax, double* t) const;
  bool Intersect(const Ray& ray, SurfaceHit& hit) const;
};

/// The displaced plane of the bump-mapping scenes, a height field over a square patch:
/// z = A sin(K x) for |x| <= HalfSize, |y| <= HalfSize, with normal (-A K cos(K x), 0, 1) / |.|.
/// P(u, v) = (u, v, A sin(K u)).
struct WavePlane
{
  double Amplitude = 0.06;
  double WaveNumber = 9.42477796076938; // 3 pi: one and a half periods across the patch
  double HalfSize = 1.0;

  glm::dvec3 Position(double u, double v) const;
  glm::dvec3 Normal(double u, double v) const;
  double Height(double x) const;
  /// The first crossing of the surface inside the patch: ray marching with steps no longer
  /// than |f| / L (L bounds |df/dt| for f = z - A sin(K x) along the ray, so no crossing is
  /// stepped over; steps have a floor of 1e-6 of the patch size, which can only miss a pair of
  /// crossings closer together than that) and bisection of the bracket to full precision.
  bool Intersect(const Ray& ray, SurfaceHit& hit) const;
};

} // namespace accuracy
} // namespace scanshade
