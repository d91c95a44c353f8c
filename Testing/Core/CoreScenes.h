// Scene pieces the VTK-free tests share: cameras built as vtkCamera gives them (OpenGL clip
// space, depth [-1, 1]), lights, materials, a closed sphere, and a bitwise image comparison.
#pragma once

#include "Camera.h"
#include "FrameBuffer.h"
#include "Illumination.h"
#include "Mesh.h"

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace coretest
{

/// A perspective (or parallel) camera as vtkCamera gives it.
inline scanshade::Camera LookAt(const glm::dvec3& eye, const glm::dvec3& target, double fovyDegrees,
  double aspect, double nearPlane, double farPlane, bool parallel = false,
  double parallelScale = 1.0, const glm::dvec3& up = glm::dvec3(0.0, 1.0, 0.0))
{
  scanshade::Camera camera;
  const glm::dmat4 view = glm::lookAt(eye, target, up);
  const glm::dmat4 projection = parallel
    ? glm::ortho(-parallelScale * aspect, parallelScale * aspect, -parallelScale, parallelScale,
        nearPlane, farPlane)
    : glm::perspective(glm::radians(fovyDegrees), aspect, nearPlane, farPlane);
  camera.WorldToClip = projection * view;
  camera.Position = eye;
  camera.ViewDirection = glm::normalize(target - eye);
  camera.Parallel = parallel;
  return camera;
}

inline scanshade::Light Directional(const glm::dvec3& travels, double intensity = 1.0)
{
  scanshade::Light light;
  light.positional = false;
  light.direction = travels;
  light.intensity = intensity;
  return light;
}

inline scanshade::Light Point(const glm::dvec3& position,
  const scanshade::Attenuation& attenuation = scanshade::Attenuation::None(),
  double intensity = 1.0)
{
  scanshade::Light light;
  light.positional = true;
  light.position = position;
  light.attenuation = attenuation;
  light.intensity = intensity;
  return light;
}

inline scanshade::Material MakeMaterial(double ambient, double kd, double ks, double t)
{
  scanshade::Material m;
  m.ambient = ambient;
  m.diffuse = kd;
  m.specular = ks;
  m.shininess = t;
  return m;
}

/// A closed UV sphere of radius 0.5 about the origin, wound counter-clockwise seen from
/// outside, with its exact normals.
inline scanshade::TriangleMesh UvSphere(int stacks, int slices)
{
  scanshade::TriangleMesh mesh;
  for (int i = 0; i <= stacks; ++i)
  {
    for (int j = 0; j <= slices; ++j)
    {
      const double theta = M_PI * i / stacks, phi = 2.0 * M_PI * j / slices;
      const glm::dvec3 p(
        std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
      mesh.Points.push_back(0.5 * p);
      mesh.Normals.emplace_back(p);
    }
  }
  for (int i = 0; i < stacks; ++i)
  {
    for (int j = 0; j < slices; ++j)
    {
      const auto a = std::uint32_t(i * (slices + 1) + j), b = a + slices + 1;
      mesh.Triangles.emplace_back(a, b, b + 1);
      mesh.Triangles.emplace_back(a, b + 1, a + 1);
    }
  }
  return mesh;
}

/// The same intensities, depths and mask, bit for bit.
inline bool SameBits(const scanshade::FrameBuffer& a, const scanshade::FrameBuffer& b)
{
  auto sameFloats = [](const std::vector<float>& x, const std::vector<float>& y) {
    return x.size() == y.size() && std::memcmp(x.data(), y.data(), x.size() * sizeof(float)) == 0;
  };
  return sameFloats(a.Intensity, b.Intensity) && sameFloats(a.Depth, b.Depth) && a.Mask == b.Mask;
}

} // namespace coretest
