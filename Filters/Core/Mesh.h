// The triangle mesh the core renders: points in double (model coordinates), optional unit
// vertex normals, and triangles as point-index triples in input cell order.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace scanshade
{

struct TriangleMesh
{
  std::vector<glm::dvec3> Points;
  std::vector<glm::vec3> Normals;   // one per point, or empty
  std::vector<glm::vec2> TexCoords; // one per point, or empty (per-pixel bump mapping)
  std::vector<glm::u32vec3> Triangles;

  bool HasNormals() const
  {
    return !this->Normals.empty() && this->Normals.size() == this->Points.size();
  }
  bool HasTexCoords() const
  {
    return !this->TexCoords.empty() && this->TexCoords.size() == this->Points.size();
  }
  void Clear()
  {
    this->Points.clear();
    this->Normals.clear();
    this->TexCoords.clear();
    this->Triangles.clear();
  }
};

/// Unit normal of triangle (a, b, c) following its winding; zero for a degenerate triangle
/// (zero area, or coordinates so large the cross product is not finite).
glm::dvec3 FacetNormal(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);

/// The lecture's vertex normal: the plain average of the unit normals of the triangles meeting
/// at each point, renormalised. A point whose average is zero (opposing facets) takes the normal
/// of its first non-degenerate triangle; a point in no triangle gets (0,0,0).
std::vector<glm::vec3> AveragedVertexNormals(const TriangleMesh& mesh);

} // namespace scanshade
