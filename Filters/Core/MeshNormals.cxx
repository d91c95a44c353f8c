#include "Mesh.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace scanshade
{

glm::dvec3 FacetNormal(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c)
{
  const glm::dvec3 n = glm::cross(b - a, c - a);
  const double length = glm::length(n);
  if (!(length > 0.0) || !std::isfinite(length))
  {
    return glm::dvec3(0.0);
  }
  return n / length;
}

std::vector<glm::vec3> AveragedVertexNormals(const TriangleMesh& mesh)
{
  std::vector<glm::dvec3> sums(mesh.Points.size(), glm::dvec3(0.0));
  std::vector<glm::dvec3> fallback(mesh.Points.size(), glm::dvec3(0.0));
  for (const glm::u32vec3& t : mesh.Triangles)
  {
    const glm::dvec3 n = FacetNormal(mesh.Points[t[0]], mesh.Points[t[1]], mesh.Points[t[2]]);
    for (int k = 0; k < 3; ++k)
    {
      sums[t[k]] += n;
      if (fallback[t[k]] == glm::dvec3(0.0))
      {
        fallback[t[k]] = n;
      }
    }
  }
  std::vector<glm::vec3> normals(mesh.Points.size());
  for (std::size_t i = 0; i < sums.size(); ++i)
  {
    const double length = glm::length(sums[i]);
    // A cancelled sum (length far below one facet's unit contribution) has no direction left.
    normals[i] = glm::vec3(length > 1e-12 ? sums[i] / length : fallback[i]);
  }
  return normals;
}

} // namespace scanshade
