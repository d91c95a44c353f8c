// The tessellated meshes the benchmark renders, built from the same parametric functions as the
// analytic surfaces (AnalyticSurfaces.h): vertices on the exact surface, vertex normals the
// exact (analytic) normals, triangles wound counter-clockwise seen from outside (the renderer's
// two-sided lighting and VTK's gl_FrontFacing both decide by winding).
//
// Each mesh remembers its parameter grid, so the triangle a ray hits can be found by testing
// only the cells around the exact surface's hit (CastTriangle): a triangle-id image made without
// the rasterizer, which tells the Mach band measure where triangle edges lie.
#pragma once

#include "AnalyticSurfaces.h"

#include "Mesh.h"

#include <array>
#include <cstdint>
#include <vector>

namespace scanshade
{
namespace accuracy
{

struct ParametricMesh
{
  TriangleMesh Mesh;
  int CellsU = 0, CellsV = 0; // the parameter grid
  double U0 = 0.0, U1 = 1.0, V0 = 0.0, V1 = 1.0;
  bool WrapU = false, WrapV = false;
  std::vector<std::array<std::int32_t, 2>> CellTriangles; // per cell (u fastest); -1 if none

  /// The triangle hit first by the ray among the cells within `radius` cells of the exact hit's
  /// parameters (u, v); -1 if none there is hit.
  std::int32_t CastTriangle(const Ray& ray, double u, double v, int radius = 2) const;
};

/// UV sphere: 2m longitudes, m latitude bands, single pole vertices: 4m(m-1) triangles.
ParametricMesh MakeSphereMesh(const Sphere& sphere, int m);
/// Torus: 2m cells around the ring, m around the tube: 4m^2 triangles.
ParametricMesh MakeTorusMesh(const Torus& torus, int m);
/// Wave plane: 2m cells along x (across the waves), m along y: 4m^2 triangles.
ParametricMesh MakeWaveMesh(const WavePlane& wave, int m);

} // namespace accuracy
} // namespace scanshade
