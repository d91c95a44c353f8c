// Scene pieces the VTK-free tests share: cameras built as vtkCamera gives them (OpenGL clip
// space, depth [-1, 1]), lights and materials.
#pragma once

#include "Camera.h"
#include "Illumination.h"

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>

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

} // namespace coretest
