// A camera as the core sees it: vtkCamera's composite projection (world to OpenGL clip
// coordinates, for the image's aspect ratio and depth range [-1, 1]) and where the eye is.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace scanshade
{

struct Camera
{
  glm::dmat4 WorldToClip{ 1.0 };
  glm::dvec3 Position{ 0.0, 0.0, 1.0 };
  glm::dvec3 ViewDirection{ 0.0, 0.0, -1.0 }; // unit
  bool Parallel = false;
};

} // namespace scanshade
