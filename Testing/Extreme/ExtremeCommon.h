// Shared helpers of the numerical stability suite (Testing/Extreme): cameras built like
// vtkCamera's (OpenGL clip space), meshes, an exact ray-cast reference, finiteness checks, and
// FIGURE lines (the measured numbers each case prints, collected in the suite's note).
#pragma once

#include "CoreScenes.h"
#include "CoreTest.h"
#include "Rasterizer.h"
#include "Renderer.h"

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

namespace extreme
{
using namespace scanshade;
using coretest::Directional;
using coretest::LookAt;
using coretest::MakeMaterial;
using coretest::Point;

inline void Figure(const std::string& name, double value)
{
  std::printf("FIGURE %s = %.9g\n", name.c_str(), value);
  std::fflush(stdout);
}

/// A parallel camera looking down -z whose window coordinates are the world's x and y:
/// world (x, y, z) lands on window (x, y) for an image of width x height, eye at z = eyeZ.
inline Camera WindowCamera(int width, int height, double eyeZ = 10.0, double farPlane = 100.0)
{
  Camera camera;
  const glm::dmat4 view =
    glm::lookAt(glm::dvec3(0.0, 0.0, eyeZ), glm::dvec3(0.0, 0.0, 0.0), glm::dvec3(0, 1, 0));
  camera.WorldToClip = glm::ortho(0.0, double(width), 0.0, double(height), 0.01, farPlane) * view;
  camera.Position = glm::dvec3(0.0, 0.0, eyeZ);
  camera.ViewDirection = glm::dvec3(0.0, 0.0, -1.0);
  camera.Parallel = true;
  return camera;
}

/// A UV sphere with analytic unit normals (outwards), counter-clockwise seen from outside.
inline TriangleMesh Sphere(int theta, int phi, double radius = 1.0, glm::dvec3 centre = {})
{
  TriangleMesh mesh;
  for (int j = 0; j <= phi; ++j)
  {
    const double v = M_PI * j / phi;
    for (int i = 0; i < theta; ++i)
    {
      const double u = 2.0 * M_PI * i / theta;
      const glm::dvec3 n(std::sin(v) * std::cos(u), std::sin(v) * std::sin(u), std::cos(v));
      mesh.Points.push_back(centre + radius * n);
      mesh.Normals.emplace_back(n);
    }
  }
  for (int j = 0; j < phi; ++j)
  {
    for (int i = 0; i < theta; ++i)
    {
      const auto a = std::uint32_t(j * theta + i);
      const auto b = std::uint32_t(j * theta + (i + 1) % theta);
      const auto c = a + std::uint32_t(theta), d = b + std::uint32_t(theta);
      if (j > 0)
        mesh.Triangles.emplace_back(a, c, b);
      if (j + 1 < phi)
        mesh.Triangles.emplace_back(b, c, d);
    }
  }
  return mesh;
}

/// A grid of n x n quads over [x0,x1] x [y0,y1] at z (two triangles a quad), normals +z.
inline TriangleMesh Grid(
  int n, double x0, double x1, double y0, double y1, double z = 0.0, bool normals = true)
{
  TriangleMesh mesh;
  mesh.Points.reserve(std::size_t(n + 1) * (n + 1));
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      mesh.Points.emplace_back(x0 + (x1 - x0) * i / n, y0 + (y1 - y0) * j / n, z);
  if (normals)
    mesh.Normals.assign(mesh.Points.size(), glm::vec3(0.0f, 0.0f, 1.0f));
  mesh.Triangles.reserve(std::size_t(2) * n * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
    {
      const auto a = std::uint32_t(j * (n + 1) + i);
      mesh.Triangles.emplace_back(a, a + 1, a + n + 2);
      mesh.Triangles.emplace_back(a, a + n + 2, a + n + 1);
    }
  return mesh;
}

/// No NaN anywhere; Intensity finite everywhere; Depth finite where covered and +inf elsewhere;
/// Mask 0 or 1. Returns the number of offending pixels.
inline std::size_t BadPixels(const FrameBuffer& f)
{
  std::size_t bad = 0;
  for (std::size_t p = 0; p < f.Intensity.size(); ++p)
  {
    const bool ok = std::isfinite(f.Intensity[p]) && f.Mask[p] <= 1 &&
      (f.Mask[p] ? std::isfinite(f.Depth[p]) : (std::isinf(f.Depth[p]) && f.Depth[p] > 0));
    bad += !ok;
  }
  return bad;
}

inline std::size_t Covered(const FrameBuffer& f)
{
  std::size_t n = 0;
  for (auto m : f.Mask)
    n += m;
  return n;
}

inline bool SameBits(const FrameBuffer& a, const FrameBuffer& b)
{
  return a.Intensity.size() == b.Intensity.size() && a.Mask == b.Mask &&
    std::memcmp(a.Intensity.data(), b.Intensity.data(), a.Intensity.size() * sizeof(float)) == 0 &&
    std::memcmp(a.Depth.data(), b.Depth.data(), a.Depth.size() * sizeof(float)) == 0;
}

/// Exact (double) reference: the ray through a window position, in world coordinates.
struct Ray
{
  glm::dvec3 Origin, Direction; // Direction unit
};

inline Ray WindowRay(const Camera& camera, int width, int height, double x, double y)
{
  const glm::dmat4 inverse = glm::inverse(camera.WorldToClip);
  const double nx = 2.0 * x / width - 1.0, ny = 2.0 * y / height - 1.0;
  glm::dvec4 a = inverse * glm::dvec4(nx, ny, -1.0, 1.0);
  glm::dvec4 b = inverse * glm::dvec4(nx, ny, 1.0, 1.0);
  const glm::dvec3 pa = glm::dvec3(a) / a.w, pb = glm::dvec3(b) / b.w;
  Ray r;
  r.Origin = camera.Parallel ? pa : camera.Position;
  r.Direction = glm::normalize(pb - pa);
  return r;
}

/// Nearest hit of the ray on the triangles whose eye depth lies within [nearDepth, farDepth]:
/// returns the eye depth (along the view direction) or +inf, and the triangle's index.
inline double CastRay(const Ray& ray, const Camera& camera, const TriangleMesh& mesh,
  double nearDepth, double farDepth, std::size_t* hitTriangle = nullptr, glm::dvec3* bary = nullptr)
{
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t < mesh.Triangles.size(); ++t)
  {
    const glm::dvec3& a = mesh.Points[mesh.Triangles[t][0]];
    const glm::dvec3& b = mesh.Points[mesh.Triangles[t][1]];
    const glm::dvec3& c = mesh.Points[mesh.Triangles[t][2]];
    const glm::dvec3 e1 = b - a, e2 = c - a;
    const glm::dvec3 pv = glm::cross(ray.Direction, e2);
    const double det = glm::dot(e1, pv);
    if (std::abs(det) < 1e-300)
      continue;
    const glm::dvec3 tv = ray.Origin - a;
    const double u = glm::dot(tv, pv) / det;
    const glm::dvec3 qv = glm::cross(tv, e1);
    const double v = glm::dot(ray.Direction, qv) / det;
    if (u < 0.0 || v < 0.0 || u + v > 1.0)
      continue;
    const double s = glm::dot(e2, qv) / det;
    const glm::dvec3 hit = ray.Origin + s * ray.Direction;
    const double depth = glm::dot(hit - camera.Position, camera.ViewDirection);
    if (depth < nearDepth || depth > farDepth || depth >= best)
      continue;
    best = depth;
    if (hitTriangle)
      *hitTriangle = t;
    if (bary)
      *bary = glm::dvec3(1.0 - u - v, u, v);
  }
  return best;
}

/// Compares a frame with the exact ray-cast reference. A coverage mismatch is excused only
/// where the exact coverage changes within `margin` pixels of the centre (the centre lies on an
/// edge, up to rounding); depths are compared where both cover. Returns the unexcused
/// mismatches; reports the worst relative depth error.
struct ReferenceComparison
{
  std::size_t Mismatches = 0;
  std::size_t Excused = 0;
  std::size_t Covered = 0;
  double WorstRelativeDepth = 0.0;
};

inline ReferenceComparison CompareWithRayCast(const FrameBuffer& f, const Camera& camera,
  const TriangleMesh& mesh, double nearDepth, double farDepth, double margin = 1e-4)
{
  ReferenceComparison result;
  for (int j = 0; j < f.Height; ++j)
  {
    for (int i = 0; i < f.Width; ++i)
    {
      const std::size_t p = std::size_t(j) * f.Width + i;
      const double depth = CastRay(
        WindowRay(camera, f.Width, f.Height, i + 0.5, j + 0.5), camera, mesh, nearDepth, farDepth);
      const bool expected = std::isfinite(depth);
      result.Covered += expected;
      if (expected != bool(f.Mask[p]))
      {
        bool ambiguous = false;
        for (const auto& o : { glm::dvec2(margin, 0), glm::dvec2(-margin, 0), glm::dvec2(0, margin),
               glm::dvec2(0, -margin) })
        {
          const double d =
            CastRay(WindowRay(camera, f.Width, f.Height, i + 0.5 + o.x, j + 0.5 + o.y), camera,
              mesh, nearDepth, farDepth);
          ambiguous = ambiguous || (std::isfinite(d) != expected);
        }
        // A depth right at the near or far plane is on the clipping boundary.
        ambiguous = ambiguous ||
          (expected && (depth < nearDepth * (1 + 1e-6) || depth > farDepth * (1 - 1e-6)));
        (ambiguous ? result.Excused : result.Mismatches)++;
      }
      else if (expected)
      {
        result.WorstRelativeDepth =
          std::max(result.WorstRelativeDepth, std::abs(f.Depth[p] - depth) / depth);
      }
    }
  }
  return result;
}

/// Resident memory of this process in bytes (Linux), 0 if unknown.
inline std::size_t ResidentBytes()
{
  std::ifstream status("/proc/self/statm");
  std::size_t pages = 0, resident = 0;
  status >> pages >> resident;
  return resident * 4096;
}

inline double Seconds(
  std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b)
{
  return std::chrono::duration<double>(b - a).count();
}

/// True when the suite runs under a sanitizer build (SCANSHADE_EXTREME_REDUCED=1): the heavy
/// cases shrink their sizes, the assertions stay.
inline bool Reduced()
{
  const char* v = std::getenv("SCANSHADE_EXTREME_REDUCED");
  return v && *v && std::strcmp(v, "0") != 0;
}

} // namespace extreme
