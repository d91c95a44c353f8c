// The benchmark's scenes and their analytic reference images.
//
// A reference pixel is computed on a path that shares nothing with the rasterizer but the
// camera matrix and the illumination model: the ray through the pixel centre (i + 0.5, j + 0.5)
// in window coordinates (row 0 at the bottom) is un-projected with the inverse of the core
// Camera's WorldToClip, intersected with the exact surface, and the core IlluminationModel is
// evaluated there with the exact normal, the eye-relative position and v pointing to the eye.
#pragma once

#include "AccuracyMeshes.h"
#include "AnalyticSurfaces.h"

#include "Camera.h"
#include "Illumination.h"

#include <cstdint>
#include <string>
#include <vector>

namespace scanshade
{
namespace accuracy
{

/// A vtkCamera's settings (the VTK layer turns them into a Camera and into a vtkCamera).
struct CameraSpec
{
  glm::dvec3 Position;
  glm::dvec3 FocalPoint;
  glm::dvec3 ViewUp;
  double ViewAngle = 30.0; // degrees, vertical
  double Near = 0.5, Far = 20.0;
};

enum class ShapeKind
{
  Sphere,
  Torus,
  Wave
};

struct ShapeCase
{
  ShapeKind Kind = ShapeKind::Sphere;
  std::string Name;
  Sphere SphereShape;
  Torus TorusShape;
  WavePlane WaveShape;
  CameraSpec View;

  bool Intersect(const Ray& ray, SurfaceHit& hit) const;
  ParametricMesh MakeMesh(int level) const;
  /// One light (above left, in front) or two (the second below right, dimmer). Positional,
  /// cone angle 180, the lecture's attenuation 1 / (K + d) with K = 1.
  std::vector<Light> Lights(int count) const;
};

ShapeCase MakeShapeCase(ShapeKind kind);
const char* ToString(ShapeKind kind);

/// ambient (Ia * ka) 0.1, kd 0.6, ks 0.3, shininess t.
Material BenchmarkMaterial(double shininess);

/// The ray through window point (x, y) (a pixel centre is (i + 0.5, j + 0.5)).
Ray PixelRay(const Camera& camera, int width, int height, double x, double y);

struct ReferenceGeometry
{
  int Width = 0, Height = 0;
  std::vector<std::uint8_t> Mask; // 1 where the exact surface is hit
  std::vector<SurfaceHit> Hits;
  std::vector<Ray> Rays;
};

/// Traces every pixel centre (offset by shift pixels in x and y: 0 for the reference; the
/// tests use 0.5 to show that a half-pixel convention error is detected). Uses `threads`
/// std::threads over rows.
ReferenceGeometry TraceReference(const ShapeCase& shape, const Camera& camera, int width,
  int height, double shift = 0.0, int threads = 2);

/// The reference intensity (clamped to [0, 1], as the renderers clamp), background 0.
/// Two-sided as the renderers: a normal facing away from the viewer is flipped.
std::vector<float> ShadeReference(const ReferenceGeometry& geometry, const Camera& camera,
  const Material& material, const std::vector<Light>& lights);

/// Per pixel, the mesh triangle the pixel's ray hits (found around the exact hit), or -1.
std::vector<std::int32_t> CastLabels(
  const ReferenceGeometry& geometry, const ParametricMesh& mesh, int threads = 2);

} // namespace accuracy
} // namespace scanshade
