#include "AccuracyMeshes.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <limits>

namespace scanshade
{
namespace accuracy
{

namespace
{
constexpr double kPi = 3.14159265358979323846;

// Appends triangle (a, b, c), wound so that its facet normal agrees with the analytic normals
// of its corners.
void AddTriangle(ParametricMesh& p, std::uint32_t a, std::uint32_t b, std::uint32_t c, int cell)
{
  TriangleMesh& mesh = p.Mesh;
  const glm::dvec3 facet = FacetNormal(mesh.Points[a], mesh.Points[b], mesh.Points[c]);
  const glm::dvec3 average =
    glm::dvec3(mesh.Normals[a]) + glm::dvec3(mesh.Normals[b]) + glm::dvec3(mesh.Normals[c]);
  if (glm::dot(facet, average) < 0.0)
  {
    std::swap(b, c);
  }
  const auto id = static_cast<std::int32_t>(mesh.Triangles.size());
  mesh.Triangles.emplace_back(a, b, c);
  auto& slots = p.CellTriangles[cell];
  (slots[0] < 0 ? slots[0] : slots[1]) = id;
}

std::uint32_t AddVertex(TriangleMesh& mesh, const glm::dvec3& point, const glm::dvec3& normal)
{
  mesh.Points.push_back(point);
  mesh.Normals.emplace_back(glm::normalize(normal));
  return static_cast<std::uint32_t>(mesh.Points.size() - 1);
}

// Ray-triangle distance (Moller-Trumbore, double); +inf when missed.
double RayTriangle(const Ray& ray, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c)
{
  const glm::dvec3 e1 = b - a, e2 = c - a;
  const glm::dvec3 p = glm::cross(ray.Direction, e2);
  const double det = glm::dot(e1, p);
  if (det == 0.0 || !std::isfinite(det))
  {
    return std::numeric_limits<double>::infinity();
  }
  const double inverse = 1.0 / det;
  const glm::dvec3 s = ray.Origin - a;
  const double u = glm::dot(s, p) * inverse;
  if (u < 0.0 || u > 1.0)
  {
    return std::numeric_limits<double>::infinity();
  }
  const glm::dvec3 q = glm::cross(s, e1);
  const double v = glm::dot(ray.Direction, q) * inverse;
  if (v < 0.0 || u + v > 1.0)
  {
    return std::numeric_limits<double>::infinity();
  }
  const double t = glm::dot(e2, q) * inverse;
  return t > 0.0 ? t : std::numeric_limits<double>::infinity();
}
} // namespace

std::int32_t ParametricMesh::CastTriangle(const Ray& ray, double u, double v, int radius) const
{
  const int cu =
    static_cast<int>(std::floor((u - this->U0) / (this->U1 - this->U0) * this->CellsU));
  const int cv =
    static_cast<int>(std::floor((v - this->V0) / (this->V1 - this->V0) * this->CellsV));
  double nearest = std::numeric_limits<double>::infinity();
  std::int32_t best = -1;
  for (int dv = -radius; dv <= radius; ++dv)
  {
    int j = cv + dv;
    if (this->WrapV)
    {
      j = ((j % this->CellsV) + this->CellsV) % this->CellsV;
    }
    else if (j < 0 || j >= this->CellsV)
    {
      continue;
    }
    for (int du = -radius; du <= radius; ++du)
    {
      int i = cu + du;
      if (this->WrapU)
      {
        i = ((i % this->CellsU) + this->CellsU) % this->CellsU;
      }
      else if (i < 0 || i >= this->CellsU)
      {
        continue;
      }
      for (std::int32_t id : this->CellTriangles[std::size_t(j) * this->CellsU + i])
      {
        if (id < 0)
        {
          continue;
        }
        const glm::u32vec3& t = this->Mesh.Triangles[id];
        const double distance = RayTriangle(
          ray, this->Mesh.Points[t[0]], this->Mesh.Points[t[1]], this->Mesh.Points[t[2]]);
        if (distance < nearest)
        {
          nearest = distance;
          best = id;
        }
      }
    }
  }
  return best;
}

ParametricMesh MakeSphereMesh(const Sphere& sphere, int m)
{
  ParametricMesh p;
  const int n = 2 * m;
  p.CellsU = n;
  p.CellsV = m;
  p.U0 = 0.0;
  p.U1 = 2.0 * kPi;
  p.V0 = 0.0;
  p.V1 = kPi;
  p.WrapU = true;
  p.CellTriangles.assign(std::size_t(n) * m, { -1, -1 });
  TriangleMesh& mesh = p.Mesh;
  const std::uint32_t north = AddVertex(mesh, sphere.Position(0.0, 0.0), sphere.Normal(0.0, 0.0));
  auto ring = [&](int j, int i) { return 1u + std::uint32_t((j - 1) * n + (i % n)); };
  for (int j = 1; j < m; ++j)
  {
    const double v = kPi * j / m;
    for (int i = 0; i < n; ++i)
    {
      const double u = 2.0 * kPi * i / n;
      AddVertex(mesh, sphere.Position(u, v), sphere.Normal(u, v));
    }
  }
  const std::uint32_t south = AddVertex(mesh, sphere.Position(0.0, kPi), sphere.Normal(0.0, kPi));
  for (int j = 0; j < m; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const int cell = j * n + i;
      if (j == 0)
      {
        AddTriangle(p, north, ring(1, i), ring(1, i + 1), cell);
      }
      else if (j == m - 1)
      {
        AddTriangle(p, ring(j, i), south, ring(j, i + 1), cell);
      }
      else
      {
        AddTriangle(p, ring(j, i), ring(j + 1, i), ring(j + 1, i + 1), cell);
        AddTriangle(p, ring(j, i), ring(j + 1, i + 1), ring(j, i + 1), cell);
      }
    }
  }
  return p;
}

ParametricMesh MakeTorusMesh(const Torus& torus, int m)
{
  ParametricMesh p;
  const int nu = 2 * m, nv = m;
  p.CellsU = nu;
  p.CellsV = nv;
  p.U0 = 0.0;
  p.U1 = 2.0 * kPi;
  p.V0 = 0.0;
  p.V1 = 2.0 * kPi;
  p.WrapU = p.WrapV = true;
  p.CellTriangles.assign(std::size_t(nu) * nv, { -1, -1 });
  for (int j = 0; j < nv; ++j)
  {
    for (int i = 0; i < nu; ++i)
    {
      const double u = 2.0 * kPi * i / nu, v = 2.0 * kPi * j / nv;
      AddVertex(p.Mesh, torus.Position(u, v), torus.Normal(u, v));
    }
  }
  auto id = [&](int i, int j) { return std::uint32_t((j % nv) * nu + (i % nu)); };
  for (int j = 0; j < nv; ++j)
  {
    for (int i = 0; i < nu; ++i)
    {
      const int cell = j * nu + i;
      AddTriangle(p, id(i, j), id(i + 1, j), id(i + 1, j + 1), cell);
      AddTriangle(p, id(i, j), id(i + 1, j + 1), id(i, j + 1), cell);
    }
  }
  return p;
}

ParametricMesh MakeWaveMesh(const WavePlane& wave, int m)
{
  ParametricMesh p;
  const int nx = 2 * m, ny = m;
  p.CellsU = nx;
  p.CellsV = ny;
  p.U0 = p.V0 = -wave.HalfSize;
  p.U1 = p.V1 = wave.HalfSize;
  p.CellTriangles.assign(std::size_t(nx) * ny, { -1, -1 });
  for (int j = 0; j <= ny; ++j)
  {
    for (int i = 0; i <= nx; ++i)
    {
      const double u = -wave.HalfSize + 2.0 * wave.HalfSize * i / nx;
      const double v = -wave.HalfSize + 2.0 * wave.HalfSize * j / ny;
      AddVertex(p.Mesh, wave.Position(u, v), wave.Normal(u, v));
    }
  }
  auto id = [&](int i, int j) { return std::uint32_t(j * (nx + 1) + i); };
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      const int cell = j * nx + i;
      AddTriangle(p, id(i, j), id(i + 1, j), id(i + 1, j + 1), cell);
      AddTriangle(p, id(i, j), id(i + 1, j + 1), id(i, j + 1), cell);
    }
  }
  return p;
}

} // namespace accuracy
} // namespace scanshade
