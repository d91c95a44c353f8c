#include "AccuracyReference.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <thread>

namespace scanshade
{
namespace accuracy
{

namespace
{
void ParallelRows(int rows, int threads, const std::function<void(int)>& body)
{
  threads = std::max(1, threads);
  std::vector<std::thread> pool;
  for (int k = 0; k < threads; ++k)
  {
    pool.emplace_back(
      [&, k]()
      {
        for (int row = k; row < rows; row += threads)
        {
          body(row);
        }
      });
  }
  for (std::thread& thread : pool)
  {
    thread.join();
  }
}
} // namespace

const char* ToString(ShapeKind kind)
{
  switch (kind)
  {
    case ShapeKind::Sphere:
      return "sphere";
    case ShapeKind::Torus:
      return "torus";
    case ShapeKind::Wave:
      return "wave";
  }
  return "unknown";
}

ShapeCase MakeShapeCase(ShapeKind kind)
{
  ShapeCase shape;
  shape.Kind = kind;
  shape.Name = ToString(kind);
  switch (kind)
  {
    case ShapeKind::Sphere:
      // A globe seen from in front and a little above, in strong perspective.
      shape.View = { { 0.0, 0.9, 3.5 }, { 0.0, 0.0, 0.0 }, { 0.0, 1.0, 0.0 }, 38.0, 0.5, 20.0 };
      break;
    case ShapeKind::Torus:
      // Seen from above the ring's plane, so the hole, the inner saddle and the outer rim show.
      shape.View = { { 0.0, -3.2, 2.4 }, { 0.0, 0.0, 0.0 }, { 0.0, 0.0, 1.0 }, 40.0, 0.5, 20.0 };
      break;
    case ShapeKind::Wave:
      shape.View = { { 0.0, -2.4, 1.9 }, { 0.0, 0.05, 0.0 }, { 0.0, 0.0, 1.0 }, 46.0, 0.5, 20.0 };
      break;
  }
  return shape;
}

bool ShapeCase::Intersect(const Ray& ray, SurfaceHit& hit) const
{
  switch (this->Kind)
  {
    case ShapeKind::Sphere:
      return this->SphereShape.Intersect(ray, hit);
    case ShapeKind::Torus:
      return this->TorusShape.Intersect(ray, hit);
    case ShapeKind::Wave:
      return this->WaveShape.Intersect(ray, hit);
  }
  return false;
}

ParametricMesh ShapeCase::MakeMesh(int level) const
{
  switch (this->Kind)
  {
    case ShapeKind::Sphere:
      return MakeSphereMesh(this->SphereShape, level);
    case ShapeKind::Torus:
      return MakeTorusMesh(this->TorusShape, level);
    case ShapeKind::Wave:
      return MakeWaveMesh(this->WaveShape, level);
  }
  return {};
}

std::vector<Light> ShapeCase::Lights(int count) const
{
  // Placed in the camera's frame: right, up and back (towards the viewer) from the focal point.
  const glm::dvec3 back = glm::normalize(this->View.Position - this->View.FocalPoint);
  const glm::dvec3 right = glm::normalize(glm::cross(this->View.ViewUp, back));
  const glm::dvec3 up = glm::cross(back, right);
  auto place = [&](double r, double u, double b)
  { return this->View.FocalPoint + r * right + u * up + b * back; };
  std::vector<Light> lights;
  Light first;
  first.positional = true;
  // Above left, in front; for the wave plane (seen obliquely) above and behind it, so that its
  // crests carry highlights towards the camera.
  const bool wave = this->Kind == ShapeKind::Wave;
  first.position = wave ? place(-1.5, 4.0, -0.8) : place(-3.0, 3.5, 4.0);
  first.intensity = 6.0;
  first.attenuation = Attenuation::Lecture(1.0);
  first.coneAngleDegrees = 180.0;
  first.direction = this->View.FocalPoint - first.position;
  lights.push_back(first);
  if (count > 1)
  {
    Light second = first;
    second.position = wave ? place(3.0, 1.0, 2.0) : place(4.0, -1.5, 2.5);
    second.intensity = wave ? 1.5 : 3.0;
    second.direction = this->View.FocalPoint - second.position;
    lights.push_back(second);
  }
  return lights;
}

Material BenchmarkMaterial(double shininess)
{
  Material material;
  material.ambient = 0.1;
  material.diffuse = 0.6;
  material.specular = 0.3;
  material.shininess = shininess;
  return material;
}

Ray PixelRay(const Camera& camera, int width, int height, double x, double y)
{
  const glm::dmat4 clipToWorld = glm::inverse(camera.WorldToClip);
  const double ndcX = 2.0 * x / width - 1.0;
  const double ndcY = 2.0 * y / height - 1.0;
  const glm::dvec4 nearH = clipToWorld * glm::dvec4(ndcX, ndcY, -1.0, 1.0);
  const glm::dvec4 farH = clipToWorld * glm::dvec4(ndcX, ndcY, 1.0, 1.0);
  const glm::dvec3 nearPoint = glm::dvec3(nearH) / nearH.w;
  const glm::dvec3 farPoint = glm::dvec3(farH) / farH.w;
  Ray ray;
  ray.Direction = glm::normalize(farPoint - nearPoint);
  // Perspective: every ray leaves the eye (the near point lies on the segment eye -> far).
  ray.Origin = camera.Parallel ? nearPoint : camera.Position;
  return ray;
}

ReferenceGeometry TraceReference(
  const ShapeCase& shape, const Camera& camera, int width, int height, double shift, int threads)
{
  ReferenceGeometry g;
  g.Width = width;
  g.Height = height;
  const std::size_t pixels = std::size_t(width) * height;
  g.Mask.assign(pixels, 0);
  g.Hits.resize(pixels);
  g.Rays.resize(pixels);
  ParallelRows(height, threads,
    [&](int j)
    {
      for (int i = 0; i < width; ++i)
      {
        const std::size_t pixel = std::size_t(j) * width + i;
        g.Rays[pixel] = PixelRay(camera, width, height, i + 0.5 + shift, j + 0.5 + shift);
        g.Mask[pixel] = shape.Intersect(g.Rays[pixel], g.Hits[pixel]) ? 1 : 0;
      }
    });
  return g;
}

std::vector<float> ShadeReference(const ReferenceGeometry& geometry, const Camera& camera,
  const Material& material, const std::vector<Light>& lights)
{
  const IlluminationModel model(material, lights, camera.Position);
  std::vector<float> intensity(geometry.Mask.size(), 0.0f);
  for (std::size_t pixel = 0; pixel < geometry.Mask.size(); ++pixel)
  {
    if (!geometry.Mask[pixel])
    {
      continue;
    }
    const SurfaceHit& hit = geometry.Hits[pixel];
    glm::dvec3 normal = hit.Normal;
    if (glm::dot(normal, geometry.Rays[pixel].Direction) > 0.0)
    {
      normal = -normal;
    }
    const glm::dvec3 p = hit.Point - camera.Position;
    const glm::vec3 v =
      camera.Parallel ? glm::vec3(-geometry.Rays[pixel].Direction) : glm::vec3(-p / glm::length(p));
    const float value = model.Evaluate(glm::vec3(p), glm::vec3(normal), v);
    intensity[pixel] = std::min(std::max(value, 0.0f), 1.0f);
  }
  return intensity;
}

std::vector<std::int32_t> CastLabels(
  const ReferenceGeometry& geometry, const ParametricMesh& mesh, int threads)
{
  std::vector<std::int32_t> labels(geometry.Mask.size(), -1);
  ParallelRows(geometry.Height, threads,
    [&](int j)
    {
      for (int i = 0; i < geometry.Width; ++i)
      {
        const std::size_t pixel = std::size_t(j) * geometry.Width + i;
        if (geometry.Mask[pixel])
        {
          labels[pixel] =
            mesh.CastTriangle(geometry.Rays[pixel], geometry.Hits[pixel].U, geometry.Hits[pixel].V);
        }
      }
    });
  return labels;
}

} // namespace accuracy
} // namespace scanshade
