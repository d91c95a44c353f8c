// Accuracy of vtkBoundaryAwareNormals' weightings against analytic normals.
//
// Surfaces: a unit sphere, a torus (R = 1, r = 0.4) and a height field z = f(x, y), each
// tessellated on a regular parameter grid and on a randomly perturbed one (fixed seed: every
// grid point moved in parameter space by up to 20% of a cell (so no triangle can fold over),
// diagonals chosen at random). Every point lies exactly on the surface, so the error is the angle
// between the computed normal and the exact one. The height field's border points are left out:
// their one-sided fans measure the border, not the weighting.
//
// Prints the table and asserts what it finds: the filter's default weighting is the one with the
// lowest error averaged over all six cases, and on every perturbed tessellation Angle beats
// Unweighted (the corner-angle weights do not depend on how a surface is cut into triangles).

#include "vtkBoundaryAwareNormals.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace
{
using Vec = std::array<double, 3>;

struct Surface
{
  std::string Name;
  vtkSmartPointer<vtkPolyData> Mesh;
  std::vector<Vec> Exact;         // analytic unit normal of each input point
  std::vector<unsigned char> Use; // points that count in the statistics
};

Vec Normalized(const Vec& v)
{
  const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return { v[0] / l, v[1] / l, v[2] / l };
}

// A grid of (ni+1) x (nj+1) parameter points (periodic in i and/or j), mapped by `map` to a
// point and its exact normal. `ijOutward`: whether d/di x d/dj points along the normal.
// Points on the closing seam of a periodic direction are shared, not repeated.
Surface Grid(const std::string& name, int ni, int nj, bool periodicI, bool periodicJ,
  bool ijOutward, bool perturbed,
  const std::function<void(double u, double v, Vec& p, Vec& n)>& map,
  const std::function<bool(int i, int j)>& pinned = nullptr)
{
  Surface s;
  s.Name = name;
  std::mt19937 rng(20240611u);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  const int pi = periodicI ? ni : ni + 1;
  const int pj = periodicJ ? nj : nj + 1;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  auto id = [&](int i, int j) { return vtkIdType((j % pj) * pi + (i % pi)); };
  for (int j = 0; j < pj; ++j)
  {
    for (int i = 0; i < pi; ++i)
    {
      double u = i, v = j;
      const bool border =
        (!periodicI && (i == 0 || i == ni)) || (!periodicJ && (j == 0 || j == nj));
      if (perturbed && !border && !(pinned && pinned(i, j)))
      {
        u += jitter(rng);
        v += jitter(rng);
      }
      Vec p, n;
      map(u / ni, v / nj, p, n);
      points->InsertNextPoint(p.data());
      s.Exact.push_back(n);
      s.Use.push_back(border ? 0 : 1);
    }
  }
  vtkNew<vtkCellArray> tris;
  auto add = [&](vtkIdType x, vtkIdType y, vtkIdType z)
  {
    const vtkIdType t[3] = { x, ijOutward ? y : z, ijOutward ? z : y };
    tris->InsertNextCell(3, t);
  };
  for (int j = 0; j < nj; ++j)
  {
    for (int i = 0; i < ni; ++i)
    {
      const vtkIdType a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if (perturbed && (rng() & 1))
      {
        add(a, b, d);
        add(b, c, d);
      }
      else
      {
        add(a, b, c);
        add(a, c, d);
      }
    }
  }
  s.Mesh = vtkSmartPointer<vtkPolyData>::New();
  s.Mesh->SetPoints(points);
  s.Mesh->SetPolys(tris);
  return s;
}

// A latitude/longitude sphere: rings j = 1..nj-1 plus two pole points with triangle fans.
Surface Sphere(bool perturbed)
{
  const int ni = 48, nj = 24;
  Surface s;
  s.Name = perturbed ? "sphere, perturbed" : "sphere, regular";
  std::mt19937 rng(7u);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  auto addPoint = [&](double theta, double phi)
  {
    const Vec p = { std::sin(phi) * std::cos(theta), std::sin(phi) * std::sin(theta),
      std::cos(phi) };
    points->InsertNextPoint(p.data());
    s.Exact.push_back(p);
    s.Use.push_back(1);
  };
  for (int j = 1; j < nj; ++j)
  {
    for (int i = 0; i < ni; ++i)
    {
      // Near the poles a cell is far narrower in longitude than in latitude: jitter both by the
      // same fraction of the narrower side, or the latitude jitter alone would fold the cells.
      const double phi = vtkMath::Pi() * j / nj;
      const double narrow = std::min(1.0, std::sin(phi) * (2.0 * nj) / ni);
      double u = i, v = j;
      if (perturbed)
      {
        u += jitter(rng);
        v += narrow * jitter(rng);
      }
      addPoint(2.0 * vtkMath::Pi() * u / ni, vtkMath::Pi() * v / nj);
    }
  }
  const vtkIdType north = points->GetNumberOfPoints();
  addPoint(0.0, 0.0);
  const vtkIdType south = points->GetNumberOfPoints();
  addPoint(0.0, vtkMath::Pi());
  auto id = [&](int i, int j) { return vtkIdType((j - 1) * ni + (i % ni)); };
  vtkNew<vtkCellArray> tris;
  auto add = [&](vtkIdType x, vtkIdType y, vtkIdType z)
  {
    const vtkIdType t[3] = { x, y, z };
    tris->InsertNextCell(3, t);
  };
  for (int i = 0; i < ni; ++i)
  {
    add(north, id(i, 1), id(i + 1, 1));
    add(south, id(i + 1, nj - 1), id(i, nj - 1));
  }
  for (int j = 1; j + 1 < nj; ++j)
  {
    for (int i = 0; i < ni; ++i)
    {
      // i runs east, j south: d/dj x d/di points outwards.
      const vtkIdType a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if (perturbed && (rng() & 1))
      {
        add(a, d, b);
        add(b, d, c);
      }
      else
      {
        add(a, d, c);
        add(a, c, b);
      }
    }
  }
  s.Mesh = vtkSmartPointer<vtkPolyData>::New();
  s.Mesh->SetPoints(points);
  s.Mesh->SetPolys(tris);
  return s;
}

Surface Torus(bool perturbed)
{
  const double R = 1.0, r = 0.4;
  return Grid(perturbed ? "torus, perturbed" : "torus, regular", 48, 24, true, true, true,
    perturbed,
    [&](double u, double v, Vec& p, Vec& n)
    {
      const double a = 2.0 * vtkMath::Pi() * u, b = 2.0 * vtkMath::Pi() * v;
      p = { (R + r * std::cos(b)) * std::cos(a), (R + r * std::cos(b)) * std::sin(a),
        r * std::sin(b) };
      n = { std::cos(b) * std::cos(a), std::cos(b) * std::sin(a), std::sin(b) };
    });
}

Surface HeightField(bool perturbed)
{
  return Grid(perturbed ? "height field, perturbed" : "height field, regular", 32, 32, false, false,
    true, perturbed,
    [](double u, double v, Vec& p, Vec& n)
    {
      const double x = 2.0 * u - 1.0, y = 2.0 * v - 1.0;
      const double z = 0.25 * std::sin(2.5 * x) * std::cos(2.0 * y);
      const double fx = 0.625 * std::cos(2.5 * x) * std::cos(2.0 * y);
      const double fy = -0.5 * std::sin(2.5 * x) * std::sin(2.0 * y);
      p = { x, y, z };
      n = Normalized({ -fx, -fy, 1.0 });
    });
}

struct Error
{
  double Mean = 0.0;
  double Max = 0.0;
};

Error Measure(const Surface& s, int weighting)
{
  vtkNew<vtkBoundaryAwareNormals> f;
  f->SetInputData(s.Mesh);
  f->SetWeighting(weighting);
  f->SplittingOff(); // smooth surfaces: no feature edges
  f->GenerateOriginalPointIdsOn();
  f->Update();
  vtkPolyData* out = f->GetOutput();
  vtkDataArray* normals = out->GetPointData()->GetNormals();
  vtkDataArray* orig = out->GetPointData()->GetArray("OriginalPointIds");
  Error e;
  int count = 0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    const vtkIdType o = static_cast<vtkIdType>(orig->GetComponent(i, 0));
    if (!s.Use[o])
    {
      continue;
    }
    double n[3];
    normals->GetTuple(i, n);
    const Vec& x = s.Exact[o];
    const double cross[3] = { n[1] * x[2] - n[2] * x[1], n[2] * x[0] - n[0] * x[2],
      n[0] * x[1] - n[1] * x[0] };
    const double angle = vtkMath::DegreesFromRadians(
      std::atan2(vtkMath::Norm(cross), n[0] * x[0] + n[1] * x[1] + n[2] * x[2]));
    e.Mean += angle;
    e.Max = std::max(e.Max, angle);
    ++count;
  }
  e.Mean /= std::max(count, 1);
  return e;
}
} // namespace

int main()
{
  const char* names[3] = { "Unweighted", "Area", "Angle" };
  std::vector<Surface> surfaces = { Sphere(false), Sphere(true), Torus(false), Torus(true),
    HeightField(false), HeightField(true) };
  int failures = 0;
  double overall[3] = { 0.0, 0.0, 0.0 };
  std::printf("mean / max angular error (degrees) against the analytic normal\n");
  std::printf(
    "| %-24s | %-17s | %-17s | %-17s | best (mean) |\n", "surface", names[0], names[1], names[2]);
  int angleBeatsUnweighted = 0, perturbedCases = 0;
  for (const Surface& s : surfaces)
  {
    Error e[3];
    int best = 0;
    for (int w = 0; w < 3; ++w)
    {
      e[w] = Measure(s, w);
      overall[w] += e[w].Mean / surfaces.size();
      best = e[w].Mean < e[best].Mean ? w : best;
      if (!(e[w].Mean < 5.0 && e[w].Max < 20.0)) // sanity: a flipped normal costs 180
      {
        std::printf("FAIL: %s %s error %g / %g: wrong orientation or broken topology\n",
          s.Name.c_str(), names[w], e[w].Mean, e[w].Max);
        ++failures;
      }
    }
    std::printf("| %-24s | %7.4f / %7.4f | %7.4f / %7.4f | %7.4f / %7.4f | %-11s |\n",
      s.Name.c_str(), e[0].Mean, e[0].Max, e[1].Mean, e[1].Max, e[2].Mean, e[2].Max, names[best]);
    if (s.Name.find("perturbed") != std::string::npos)
    {
      ++perturbedCases;
      angleBeatsUnweighted += e[2].Mean < e[0].Mean ? 1 : 0;
    }
  }
  int best = 0;
  for (int w = 1; w < 3; ++w)
  {
    best = overall[w] < overall[best] ? w : best;
  }
  std::printf("mean over all cases: Unweighted %.4f, Area %.4f, Angle %.4f -> best %s\n",
    overall[0], overall[1], overall[2], names[best]);

  vtkNew<vtkBoundaryAwareNormals> defaults;
  if (defaults->GetWeighting() != best)
  {
    std::printf("FAIL: the default weighting is %s but the measured best is %s\n",
      defaults->GetWeightingAsString(), names[best]);
    ++failures;
  }
  if (angleBeatsUnweighted != perturbedCases)
  {
    std::printf("FAIL: Angle beats Unweighted on only %d of %d perturbed tessellations\n",
      angleBeatsUnweighted, perturbedCases);
    ++failures;
  }
  return failures == 0 ? 0 : 1;
}
