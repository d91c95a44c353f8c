// Unit tests of vtkBoundaryAwareNormals. One executable, one CTest test per case:
//   TestBoundaryAwareNormals <Case>
// Every check compares computed numbers with known values and fails the test when they differ.

#include "vtkBoundaryAwareNormals.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"

#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace
{
int Failures = 0;

#define CHECK(cond, ...)                                                                           \
  do                                                                                               \
  {                                                                                                \
    if (!(cond))                                                                                   \
    {                                                                                              \
      std::printf("FAIL %s:%d: %s: ", __FILE__, __LINE__, #cond);                                  \
      std::printf(__VA_ARGS__);                                                                    \
      std::printf("\n");                                                                           \
      ++Failures;                                                                                  \
    }                                                                                              \
  } while (0)

using Vec = std::array<double, 3>;

vtkSmartPointer<vtkPolyData> MakeMesh(
  const std::vector<Vec>& pts, const std::vector<std::vector<vtkIdType>>& polys)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const Vec& p : pts)
  {
    points->InsertNextPoint(p.data());
  }
  vtkNew<vtkCellArray> cells;
  for (const auto& c : polys)
  {
    cells->InsertNextCell(static_cast<vtkIdType>(c.size()), c.data());
  }
  pd->SetPoints(points);
  pd->SetPolys(cells);
  return pd;
}

// Counts the errors (and warnings) an algorithm reports.
struct ErrorCounter
{
  int Errors = 0;
  int Warnings = 0;
  vtkNew<vtkCallbackCommand> Command;
  explicit ErrorCounter(vtkObject* watched)
  {
    this->Command->SetClientData(this);
    this->Command->SetCallback(
      [](vtkObject*, unsigned long event, void* data, void*)
      {
        auto* self = static_cast<ErrorCounter*>(data);
        if (event == vtkCommand::ErrorEvent)
        {
          ++self->Errors;
        }
        else
        {
          ++self->Warnings;
        }
      });
    watched->AddObserver(vtkCommand::ErrorEvent, this->Command);
    watched->AddObserver(vtkCommand::WarningEvent, this->Command);
  }
};

// Coordinates that count the reads of points that are not there, instead of making them: a
// read past the corners of a cell array shows up here in any build, not only under ASan.
class vtkCheckedPoints : public vtkDoubleArray
{
public:
  static vtkCheckedPoints* New();
  vtkTypeMacro(vtkCheckedPoints, vtkDoubleArray);
  using vtkDoubleArray::GetTuple;
  void GetTuple(vtkIdType i, double* tuple) override
  {
    if (i < 0 || i >= this->GetNumberOfTuples())
    {
      ++this->OutOfRange;
      std::fill(tuple, tuple + this->GetNumberOfComponents(), 0.0);
      return;
    }
    this->Superclass::GetTuple(i, tuple);
  }
  int OutOfRange = 0;
};
vtkStandardNewMacro(vtkCheckedPoints);

vtkSmartPointer<vtkPolyData> Run(vtkPolyData* input,
  const std::function<void(vtkBoundaryAwareNormals*)>& configure = nullptr, int* errors = nullptr)
{
  vtkNew<vtkBoundaryAwareNormals> filter;
  filter->SetInputData(input);
  if (configure)
  {
    configure(filter);
  }
  ErrorCounter counter(filter);
  filter->Update();
  if (errors)
  {
    *errors = counter.Errors;
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(filter->GetOutput());
  return out;
}

Vec PointNormal(vtkPolyData* pd, vtkIdType id)
{
  double n[3];
  pd->GetPointData()->GetNormals()->GetTuple(id, n);
  return { n[0], n[1], n[2] };
}

Vec PointAt(vtkPolyData* pd, vtkIdType id)
{
  double p[3];
  pd->GetPoint(id, p);
  return { p[0], p[1], p[2] };
}

double Dot(const Vec& a, const Vec& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
double Norm(const Vec& a)
{
  return std::sqrt(Dot(a, a));
}
Vec Sub(const Vec& a, const Vec& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
Vec Cross(const Vec& a, const Vec& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}
double AngleDeg(const Vec& a, const Vec& b)
{
  return vtkMath::DegreesFromRadians(std::atan2(Norm(Cross(a, b)), Dot(a, b)));
}

// A cell's point ids from the cell arrays, numbered as vtkPolyData numbers cells (verts, lines,
// polys, strips): GetCellPoints builds the cell map, which VTK 9.1 refuses for the polygons of
// fewer than three points the robustness test keeps, and then reads out of bounds.
std::vector<vtkIdType> CellIds(vtkPolyData* pd, vtkIdType cell)
{
  for (vtkCellArray* cells : { pd->GetVerts(), pd->GetLines(), pd->GetPolys(), pd->GetStrips() })
  {
    const vtkIdType count = cells ? cells->GetNumberOfCells() : 0;
    if (cell < count)
    {
      vtkNew<vtkIdList> ids;
      cells->GetCellAtId(cell, ids);
      return std::vector<vtkIdType>(ids->begin(), ids->end());
    }
    cell -= count;
  }
  return {};
}

bool AllUnitAndFinite(vtkPolyData* pd, double tol)
{
  vtkDataArray* n = pd->GetPointData()->GetNormals();
  if (!n)
  {
    return false;
  }
  for (vtkIdType i = 0; i < n->GetNumberOfTuples(); ++i)
  {
    const Vec v = PointNormal(pd, i);
    if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]) ||
      std::fabs(Norm(v) - 1.0) > tol)
    {
      return false;
    }
  }
  return true;
}

// Points used by at least one polygon.
std::set<vtkIdType> UsedPoints(vtkPolyData* pd)
{
  std::set<vtkIdType> used;
  for (vtkIdType c = 0; c < pd->GetNumberOfCells(); ++c)
  {
    for (vtkIdType id : CellIds(pd, c))
    {
      used.insert(id);
    }
  }
  return used;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPolyData> Cube()
{
  std::vector<Vec> pts;
  for (int i = 0; i < 8; ++i)
  {
    pts.push_back({ double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1) });
  }
  // Outward-wound quads, each split into two triangles.
  const int quads[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 },
    { 0, 4, 6, 2 }, { 1, 3, 7, 5 } };
  std::vector<std::vector<vtkIdType>> tris;
  for (const auto& q : quads)
  {
    tris.push_back({ q[0], q[1], q[2] });
    tris.push_back({ q[0], q[2], q[3] });
  }
  return MakeMesh(pts, tris);
}

void TestCube()
{
  for (int w = vtkBoundaryAwareNormals::UNWEIGHTED; w <= vtkBoundaryAwareNormals::ANGLE; ++w)
  {
    auto in = Cube();
    auto out = Run(in,
      [&](vtkBoundaryAwareNormals* f)
      {
        f->SetWeighting(w);
        f->ComputeCellNormalsOn();
        f->GenerateOriginalPointIdsOn();
      });
    CHECK(out->GetNumberOfPoints() == 24, "weighting %d: %lld points", w,
      (long long)out->GetNumberOfPoints());
    CHECK(out->GetNumberOfCells() == 12, "%lld cells", (long long)out->GetNumberOfCells());
    CHECK(out->GetPointData()->GetNormals()->GetDataType() == VTK_FLOAT, "normals not float32");
    std::set<std::pair<std::vector<double>, std::vector<double>>> seen;
    vtkIdTypeArray* orig =
      vtkIdTypeArray::SafeDownCast(out->GetPointData()->GetArray("OriginalPointIds"));
    CHECK(orig != nullptr, "no OriginalPointIds");
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      const Vec n = PointNormal(out, i);
      const Vec p = PointAt(out, i);
      int ones = 0, zeros = 0;
      for (int k = 0; k < 3; ++k)
      {
        ones += (n[k] == 1.0 || n[k] == -1.0) ? 1 : 0;
        zeros += n[k] == 0.0 ? 1 : 0;
      }
      CHECK(ones == 1 && zeros == 2, "point %lld normal (%.9g %.9g %.9g) not exactly axis-aligned",
        (long long)i, n[0], n[1], n[2]);
      // Outward: the normal points away from the cube's centre along its axis.
      const Vec centre = { 0.5, 0.5, 0.5 };
      CHECK(Dot(n, Sub(p, centre)) > 0.0, "point %lld normal points inwards", (long long)i);
      seen.insert({ { p[0], p[1], p[2] }, { n[0], n[1], n[2] } });
      if (orig)
      {
        const Vec po = PointAt(in, orig->GetValue(i));
        CHECK(po == p, "OriginalPointIds[%lld] = %lld is elsewhere", (long long)i,
          (long long)orig->GetValue(i));
        CHECK(i >= 8 || orig->GetValue(i) == i, "input point %lld renumbered", (long long)i);
      }
    }
    CHECK(seen.size() == 24, "only %zu distinct (point, normal) pairs", seen.size());
    // Each corner of a cell uses the output point whose normal is that cell's normal.
    vtkDataArray* cn = out->GetCellData()->GetNormals();
    CHECK(cn && cn->GetNumberOfTuples() == 12, "cell normals missing");
    for (vtkIdType c = 0; cn && c < 12; ++c)
    {
      double cnv[3];
      cn->GetTuple(c, cnv);
      for (vtkIdType id : CellIds(out, c))
      {
        const Vec n = PointNormal(out, id);
        CHECK(n[0] == cnv[0] && n[1] == cnv[1] && n[2] == cnv[2],
          "cell %lld corner normal differs from its cell normal", (long long)c);
      }
    }
  }
}

//------------------------------------------------------------------------------
// A prism around the z axis with shared ring points; caps either single N-gons or fans.
vtkSmartPointer<vtkPolyData> Cylinder(int n, bool triangulate)
{
  std::vector<Vec> pts;
  for (int z = 0; z < 2; ++z)
  {
    for (int i = 0; i < n; ++i)
    {
      const double a = 2.0 * vtkMath::Pi() * i / n;
      pts.push_back({ std::cos(a), std::sin(a), double(z) });
    }
  }
  std::vector<std::vector<vtkIdType>> cells;
  for (int i = 0; i < n; ++i)
  {
    const vtkIdType a = i, b = (i + 1) % n, c = n + (i + 1) % n, d = n + i;
    if (triangulate)
    {
      cells.push_back({ a, b, c });
      cells.push_back({ a, c, d });
    }
    else
    {
      cells.push_back({ a, b, c, d });
    }
  }
  if (triangulate)
  {
    pts.push_back({ 0, 0, 0 });
    pts.push_back({ 0, 0, 1 });
    const vtkIdType c0 = 2 * n, c1 = 2 * n + 1;
    for (int i = 0; i < n; ++i)
    {
      cells.push_back({ c0, vtkIdType((i + 1) % n), vtkIdType(i) });
      cells.push_back({ c1, vtkIdType(n + i), vtkIdType(n + (i + 1) % n) });
    }
  }
  else
  {
    std::vector<vtkIdType> bottom, top;
    for (int i = 0; i < n; ++i)
    {
      bottom.push_back(n - 1 - i);
      top.push_back(n + i);
    }
    cells.push_back(bottom);
    cells.push_back(top);
  }
  return MakeMesh(pts, cells);
}

// Largest deviation (as |difference| of unit vectors) from the radial/axial normal.
double CylinderError(vtkPolyData* out, int& sidePoints, int& capPoints)
{
  double worst = 0.0;
  sidePoints = capPoints = 0;
  for (vtkIdType id : UsedPoints(out))
  {
    const Vec p = PointAt(out, id);
    const Vec n = PointNormal(out, id);
    Vec expected;
    if (std::fabs(n[2]) > 0.5)
    {
      ++capPoints;
      expected = { 0.0, 0.0, p[2] > 0.5 ? 1.0 : -1.0 };
    }
    else
    {
      ++sidePoints;
      const double r = std::hypot(p[0], p[1]);
      expected = { p[0] / r, p[1] / r, 0.0 };
    }
    worst = std::max(worst, Norm(Sub(n, expected)));
  }
  return worst;
}

void TestCylinder()
{
  const int n = 24;
  // Polygons: the caps are single 24-gons sharing the ring points with the side quads.
  {
    for (int w = vtkBoundaryAwareNormals::UNWEIGHTED; w <= vtkBoundaryAwareNormals::ANGLE; ++w)
    {
      auto out = Run(Cylinder(n, false), [&](vtkBoundaryAwareNormals* f) { f->SetWeighting(w); });
      int side, cap;
      const double err = CylinderError(out, side, cap);
      CHECK(out->GetNumberOfPoints() == 4 * n, "polygon cylinder: %lld points",
        (long long)out->GetNumberOfPoints());
      CHECK(out->GetNumberOfCells() == n + 2, "cells %lld", (long long)out->GetNumberOfCells());
      CHECK(side == 2 * n && cap == 2 * n, "side %d cap %d", side, cap);
      CHECK(err < 1e-6, "weighting %d: error %g", w, err);
    }
  }
  // Triangles with diagonals all one way: only the angle weighting is tessellation independent,
  // the others lean towards the side quad that contributes two triangles at a vertex.
  {
    auto in = Cylinder(n, true);
    int side, cap;
    auto outAngle = Run(in, [](vtkBoundaryAwareNormals* f) { f->SetWeightingToAngle(); });
    const double errAngle = CylinderError(outAngle, side, cap);
    CHECK(outAngle->GetNumberOfPoints() == 4 * n + 2, "triangle cylinder: %lld points",
      (long long)outAngle->GetNumberOfPoints());
    CHECK(side == 2 * n && cap == 2 * n + 2, "side %d cap %d", side, cap);
    CHECK(errAngle < 1e-6, "angle-weighted error %g", errAngle);
    auto outPlain = Run(in, [](vtkBoundaryAwareNormals* f) { f->SetWeightingToUnweighted(); });
    const double errPlain = CylinderError(outPlain, side, cap);
    CHECK(errPlain > 1e-3, "unweighted error %g: expected the tessellation bias", errPlain);
    std::printf(
      "triangulated cylinder: max |n - n_exact| angle %.3g, unweighted %.3g\n", errAngle, errPlain);
  }
}

//------------------------------------------------------------------------------
// Two squares sharing the edge (1,0)-(1,1), tilted by `fold` degrees about it.
vtkSmartPointer<vtkPolyData> TwoSquares(double foldDeg, int label0, int label1)
{
  const double a = vtkMath::RadiansFromDegrees(foldDeg);
  std::vector<Vec> pts = { { 0, 0, 0 }, { 1, 0, 0 }, { 1 + std::cos(a), 0, std::sin(a) },
    { 0, 1, 0 }, { 1, 1, 0 }, { 1 + std::cos(a), 1, std::sin(a) } };
  auto pd = MakeMesh(pts, { { 0, 1, 4, 3 }, { 1, 2, 5, 4 } });
  vtkNew<vtkIntArray> region;
  region->SetName("Region");
  region->InsertNextValue(label0);
  region->InsertNextValue(label1);
  pd->GetCellData()->AddArray(region);
  return pd;
}

Vec FacetNormal(vtkPolyData* pd, vtkIdType cell)
{
  auto ids = CellIds(pd, cell);
  const Vec n = Cross(
    Sub(PointAt(pd, ids[1]), PointAt(pd, ids[0])), Sub(PointAt(pd, ids[2]), PointAt(pd, ids[0])));
  const double len = Norm(n);
  return { n[0] / len, n[1] / len, n[2] / len };
}

void TestRegions()
{
  for (double fold : { 0.0, 10.0 })
  {
    // Different labels: the shared edge's two points are duplicated, each face keeps its own
    // normal. Selected both by name and by the ParaView array selection.
    for (int how = 0; how < 2; ++how)
    {
      auto in = TwoSquares(fold, 3, 7);
      auto out = Run(in,
        [&](vtkBoundaryAwareNormals* f)
        {
          if (how == 0)
          {
            f->SetRegionArrayName("Region");
          }
          else
          {
            f->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "Region");
          }
        });
      CHECK(out->GetNumberOfPoints() == 8, "fold %g: %lld points", fold,
        (long long)out->GetNumberOfPoints());
      auto c0 = CellIds(out, 0), c1 = CellIds(out, 1);
      for (vtkIdType a : c0)
      {
        for (vtkIdType b : c1)
        {
          CHECK(a != b, "cells still share point %lld", (long long)a);
        }
      }
      for (int c = 0; c < 2; ++c)
      {
        const Vec fn = FacetNormal(out, c);
        for (vtkIdType id : CellIds(out, c))
        {
          CHECK(AngleDeg(PointNormal(out, id), fn) < 1e-5, "fold %g cell %d: normal off by %g deg",
            fold, c, AngleDeg(PointNormal(out, id), fn));
        }
      }
      CHECK(out->GetCellData()->GetArray("Region") &&
          out->GetCellData()->GetArray("Region")->GetComponent(1, 0) == 7,
        "cell data not passed");
    }
    // Equal labels: nothing duplicated, and when folded the shared points average both faces.
    {
      auto in = TwoSquares(fold, 5, 5);
      auto out = Run(in, [](vtkBoundaryAwareNormals* f) { f->SetRegionArrayName("Region"); });
      CHECK(out->GetNumberOfPoints() == 6, "equal labels: %lld points",
        (long long)out->GetNumberOfPoints());
      const Vec mid = { -std::sin(vtkMath::RadiansFromDegrees(fold / 2)), 0.0,
        std::cos(vtkMath::RadiansFromDegrees(fold / 2)) };
      CHECK(AngleDeg(PointNormal(out, 1), mid) < 1e-5, "shared point normal off by %g deg",
        AngleDeg(PointNormal(out, 1), mid));
    }
  }
  // An unknown array name: a warning, and no labels.
  {
    auto in = TwoSquares(0.0, 3, 7);
    vtkNew<vtkBoundaryAwareNormals> f;
    f->SetInputData(in);
    f->SetRegionArrayName("NoSuchArray");
    ErrorCounter counter(f);
    f->Update();
    CHECK(counter.Warnings == 1 && counter.Errors == 0, "warnings %d errors %d", counter.Warnings,
      counter.Errors);
    CHECK(f->GetOutput()->GetNumberOfPoints() == 6, "%lld points",
      (long long)f->GetOutput()->GetNumberOfPoints());
    CHECK(std::string(f->GetRegionArrayName()) == "NoSuchArray", "name not kept");
    f->SetRegionArrayName(nullptr);
    CHECK(f->GetRegionArrayName() == nullptr, "name not cleared");
  }
}

//------------------------------------------------------------------------------
void TestNonManifold()
{
  // A book: three fins (two triangles each) on the edge (0,0,0)-(0,0,1).
  {
    std::vector<Vec> pts = { { 0, 0, 0 }, { 0, 0, 1 } };
    std::vector<std::vector<vtkIdType>> tris;
    for (int i = 0; i < 3; ++i)
    {
      const double a = 2.0 * vtkMath::Pi() * i / 3.0;
      const vtkIdType c = static_cast<vtkIdType>(pts.size());
      pts.push_back({ std::cos(a), std::sin(a), 0 });
      pts.push_back({ std::cos(a), std::sin(a), 1 });
      tris.push_back({ 0, c, c + 1 });
      tris.push_back({ 0, c + 1, 1 });
    }
    auto in = MakeMesh(pts, tris);

    // OpenMesh's own add_face refuses the third fin: this is the case the filter must handle.
    {
      OpenMesh::PolyMesh_ArrayKernelT<> om;
      for (const Vec& p : pts)
      {
        om.add_vertex(OpenMesh::Vec3f(float(p[0]), float(p[1]), float(p[2])));
      }
      int refused = 0;
      std::printf("(OpenMesh is expected to report a complex edge below)\n");
      for (const auto& t : tris)
      {
        std::vector<OpenMesh::VertexHandle> vh;
        for (vtkIdType id : t)
        {
          vh.emplace_back(static_cast<int>(id));
        }
        refused += om.add_face(vh).is_valid() ? 0 : 1;
      }
      CHECK(refused == 2, "OpenMesh add_face refused %d faces", refused); // fins 2 and 3
    }

    auto out = Run(in, [](vtkBoundaryAwareNormals* f) { f->GenerateOriginalPointIdsOn(); });
    CHECK(out->GetNumberOfCells() == in->GetNumberOfCells(), "book: %lld of %lld faces kept",
      (long long)out->GetNumberOfCells(), (long long)in->GetNumberOfCells());
    CHECK(AllUnitAndFinite(out, 1e-6), "book: a normal is not unit length");
    // The spine's points get one copy per fin, and each fin is flat: its own normal everywhere.
    CHECK(out->GetNumberOfPoints() == 12, "book: %lld points", (long long)out->GetNumberOfPoints());
    for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
    {
      const Vec fn = FacetNormal(out, c);
      for (vtkIdType id : CellIds(out, c))
      {
        CHECK(AngleDeg(PointNormal(out, id), fn) < 1e-5, "book cell %lld off by %g deg",
          (long long)c, AngleDeg(PointNormal(out, id), fn));
      }
    }
  }
  // Two closed cones touching at their apex (a bow-tie vertex).
  {
    const int n = 32;
    std::vector<Vec> pts = { { 0, 0, 0 } };
    std::vector<std::vector<vtkIdType>> cells;
    for (int s = 0; s < 2; ++s)
    {
      const double z = s == 0 ? 1.0 : -1.0;
      const vtkIdType base = static_cast<vtkIdType>(pts.size());
      for (int i = 0; i < n; ++i)
      {
        const double a = 2.0 * vtkMath::Pi() * i / n;
        pts.push_back({ std::cos(a), std::sin(a), z });
      }
      std::vector<vtkIdType> cap;
      for (int i = 0; i < n; ++i)
      {
        const vtkIdType a = base + i, b = base + (i + 1) % n;
        // Outward winding for both cones.
        cells.push_back(
          s == 0 ? std::vector<vtkIdType>{ 0, b, a } : std::vector<vtkIdType>{ 0, a, b });
        cap.push_back(s == 0 ? base + i : base + n - 1 - i);
      }
      cells.push_back(cap);
    }
    auto in = MakeMesh(pts, cells);
    auto out = Run(in, [](vtkBoundaryAwareNormals* f) { f->GenerateOriginalPointIdsOn(); });
    CHECK(out->GetNumberOfCells() == in->GetNumberOfCells(), "cones: %lld of %lld faces kept",
      (long long)out->GetNumberOfCells(), (long long)in->GetNumberOfCells());
    CHECK(AllUnitAndFinite(out, 1e-6), "cones: a normal is not unit length");
    // The apex: one copy per cone, pointing along the axis away from each cone.
    vtkIdTypeArray* orig =
      vtkIdTypeArray::SafeDownCast(out->GetPointData()->GetArray("OriginalPointIds"));
    std::vector<Vec> apex;
    for (vtkIdType i = 0; orig && i < out->GetNumberOfPoints(); ++i)
    {
      if (orig->GetValue(i) == 0)
      {
        apex.push_back(PointNormal(out, i));
      }
    }
    CHECK(apex.size() == 2, "apex has %zu copies", apex.size());
    if (apex.size() == 2)
    {
      const bool ok =
        (AngleDeg(apex[0], { 0, 0, -1 }) < 1e-5 && AngleDeg(apex[1], { 0, 0, 1 }) < 1e-5) ||
        (AngleDeg(apex[1], { 0, 0, -1 }) < 1e-5 && AngleDeg(apex[0], { 0, 0, 1 }) < 1e-5);
      CHECK(ok, "apex normals (%g %g %g) (%g %g %g)", apex[0][0], apex[0][1], apex[0][2],
        apex[1][0], apex[1][1], apex[1][2]);
    }
    // Base rims are sharp (side/cap): 2 copies per rim point; plus two apexes.
    CHECK(out->GetNumberOfPoints() == 2 * 2 * n + 2, "cones: %lld points",
      (long long)out->GetNumberOfPoints());
  }
}

//------------------------------------------------------------------------------
// A wavy open sheet with every other triangle wound the wrong way.
vtkSmartPointer<vtkPolyData> MixedSheet(int n, unsigned seed)
{
  std::vector<Vec> pts;
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      pts.push_back({ double(i) / n, double(j) / n, 0.05 * std::sin(6.0 * i / n) });
    }
  }
  std::mt19937 rng(seed);
  std::vector<std::vector<vtkIdType>> tris;
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const vtkIdType a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      tris.push_back({ a, b, c });
      tris.push_back({ a, c, d });
    }
  }
  for (size_t t = 0; t < tris.size(); ++t)
  {
    if (t == 0 || (rng() & 1))
    {
      std::swap(tris[t][1], tris[t][2]); // the first face wrong too: nothing is privileged
    }
  }
  return MakeMesh(pts, tris);
}

vtkSmartPointer<vtkPolyData> Sphere(int theta, int phi)
{
  vtkNew<vtkSphereSource> s;
  s->SetThetaResolution(theta);
  s->SetPhiResolution(phi);
  s->Update();
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->DeepCopy(s->GetOutput());
  pd->GetPointData()->Initialize(); // drop the source's analytic normals
  return pd;
}

void TestConsistency()
{
  auto in = MixedSheet(12, 7);
  auto out = Run(in, [](vtkBoundaryAwareNormals* f) { f->ConsistencyOn(); });
  int up = 0, down = 0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    const double z = PointNormal(out, i)[2];
    up += z > 0.9 ? 1 : 0;
    down += z < -0.9 ? 1 : 0;
  }
  CHECK((up == 0) != (down == 0) && up + down == out->GetNumberOfPoints(),
    "consistency on: %d up, %d down of %lld", up, down, (long long)out->GetNumberOfPoints());
  CHECK(out->GetNumberOfPoints() == in->GetNumberOfPoints(), "sheet split into %lld points",
    (long long)out->GetNumberOfPoints());
  // Reversed cells are written reversed: every cell's own winding now agrees with its normals.
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    const Vec fn = FacetNormal(out, c);
    CHECK(Dot(fn, PointNormal(out, CellIds(out, c)[0])) > 0.9, "cell %lld winding disagrees",
      (long long)c);
  }
  // Without it, both sides appear (so the check above can fail).
  auto raw = Run(in, [](vtkBoundaryAwareNormals* f) { f->ConsistencyOff(); });
  int rawUp = 0, rawDown = 0;
  for (vtkIdType i = 0; i < raw->GetNumberOfPoints(); ++i)
  {
    const double z = PointNormal(raw, i)[2];
    rawUp += z > 0.9 ? 1 : 0;
    rawDown += z < -0.9 ? 1 : 0;
  }
  CHECK(rawUp > 0 && rawDown > 0, "consistency off: %d up %d down", rawUp, rawDown);
  CHECK(raw->GetNumberOfCells() == in->GetNumberOfCells(), "faces lost");

  // AutoOrient: a closed sphere with random faces reversed ends up outward everywhere.
  auto sphere = Sphere(24, 13);
  {
    vtkCellArray* polys = sphere->GetPolys();
    vtkNew<vtkCellArray> flipped;
    std::mt19937 rng(3);
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < polys->GetNumberOfCells(); ++c)
    {
      polys->GetCellAtId(c, ids);
      if (c == 0 || (rng() & 1))
      {
        std::reverse(ids->begin(), ids->end());
      }
      flipped->InsertNextCell(ids);
    }
    sphere->SetPolys(flipped);
  }
  for (int autoOrient = 0; autoOrient < 2; ++autoOrient)
  {
    auto o = Run(sphere, [&](vtkBoundaryAwareNormals* f) { f->SetAutoOrient(autoOrient); });
    int outward = 0;
    for (vtkIdType i = 0; i < o->GetNumberOfPoints(); ++i)
    {
      outward += Dot(PointNormal(o, i), PointAt(o, i)) > 0.0 ? 1 : 0;
    }
    if (autoOrient)
    {
      CHECK(outward == o->GetNumberOfPoints(), "autoorient: %d of %lld outward", outward,
        (long long)o->GetNumberOfPoints());
    }
    else
    {
      CHECK(outward == 0, "consistency alone follows the reversed first face: %d outward", outward);
    }
  }
}

//------------------------------------------------------------------------------
void TestRobustness()
{
  // NaN and infinite coordinates: an error and an empty output.
  for (double bad : { std::nan(""), HUGE_VAL, -HUGE_VAL })
  {
    auto in = Cube();
    in->GetPoints()->SetPoint(3, 0.0, bad, 1.0);
    int errors = 0;
    auto out = Run(in, nullptr, &errors);
    CHECK(errors == 1, "bad coordinate %g: %d errors", bad, errors);
    CHECK(out->GetNumberOfPoints() == 0 && out->GetNumberOfCells() == 0, "output not empty");
  }
  // Empty input: empty output, no error (input without polygons: TestNoPolygons).
  {
    vtkNew<vtkPolyData> empty;
    int errors = 0;
    auto out = Run(empty, nullptr, &errors);
    CHECK(errors == 0 && out->GetNumberOfPoints() == 0, "empty input: %d errors", errors);
  }
  // Point ids outside the point list (too large, negative): an error and an empty output.
  for (vtkIdType badId : { vtkIdType(8), vtkIdType(1000000), vtkIdType(-1) })
  {
    auto in = Cube();
    const vtkIdType tri[3] = { 0, 1, badId };
    in->GetPolys()->InsertNextCell(3, tri);
    int errors = 0;
    auto out = Run(in, nullptr, &errors);
    CHECK(errors == 1, "point id %lld: %d errors", (long long)badId, errors);
    CHECK(out->GetNumberOfPoints() == 0 && out->GetNumberOfCells() == 0, "output not empty");
  }
  // Degenerate faces: collinear, zero-area (coincident points), repeated ids, two-point
  // polygons. None may produce NaN; all are kept; the good faces keep their exact normals.
  {
    std::vector<Vec> pts = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 2, 0, 0 }, { 1, 0, 0 },
      { 5, 5, 5 }, { 5, 5, 5 }, { 5, 5, 5 }, { 7, 7, 7 } };
    auto in = MakeMesh(pts,
      { { 0, 1, 2 }, { 0, 1, 3 }, { 1, 4, 2 }, { 5, 6, 7 }, { 0, 0, 2 }, { 0, 2 }, { 2, 1, 1, 0 },
        { 8 } });
    for (int w = vtkBoundaryAwareNormals::UNWEIGHTED; w <= vtkBoundaryAwareNormals::ANGLE; ++w)
    {
      int errors = 0;
      auto out = Run(
        in,
        [&](vtkBoundaryAwareNormals* f)
        {
          f->SetWeighting(w);
          f->ComputeCellNormalsOn();
          f->SplittingOff(); // let the degenerate faces join the good one's surface
        },
        &errors);
      CHECK(errors == 0, "%d errors", errors);
      CHECK(out->GetNumberOfCells() == in->GetNumberOfCells(), "%lld of %lld cells kept",
        (long long)out->GetNumberOfCells(), (long long)in->GetNumberOfCells());
      vtkDataArray* n = out->GetPointData()->GetNormals();
      for (vtkIdType i = 0; i < n->GetNumberOfTuples(); ++i)
      {
        const Vec v = PointNormal(out, i);
        CHECK(std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]),
          "point %lld normal not finite", (long long)i);
      }
      vtkDataArray* cn = out->GetCellData()->GetNormals();
      for (vtkIdType c = 0; c < cn->GetNumberOfTuples(); ++c)
      {
        double v[3];
        cn->GetTuple(c, v);
        CHECK(std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]),
          "cell %lld normal not finite", (long long)c);
      }
      for (vtkIdType id : CellIds(out, 0))
      {
        CHECK(PointNormal(out, id) == Vec({ 0, 0, 1 }), "weighting %d: good face's point %lld", w,
          (long long)id);
      }
      // Point 3 is used only by the collinear triangle (0,1,3): it falls back to a face normal
      // of its vertex's faces, here the good face through the shared points... or zero.
      const Vec n3 = PointNormal(out, 3);
      CHECK(Norm(n3) == 0.0 || std::fabs(Norm(n3) - 1.0) < 1e-6, "point 3: |n| = %g", Norm(n3));
    }
  }
  // A quad with a repeated corner, (0,1,2,2), as vtkCleanPolyData leaves one: point 1 belongs to
  // it alone and takes its normal (it kept (0,0,0), and Gouraud lit that corner by the ambient
  // term only). Points of good faces keep theirs; a reversed loose polygon on the same points
  // cancels, and a loose polygon without area leaves its points' zero normals.
  {
    auto in = MakeMesh({ { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 4, 0, 0 },
                         { 5, 0, 0 }, { 5, 1, 0 }, { 7, 0, 0 }, { 8, 0, 0 } },
      { { 0, 1, 2, 2 }, { 0, 2, 3 }, { 4, 5, 5, 6 }, { 6, 5, 5, 4 }, { 7, 8, 8 } });
    for (int w = vtkBoundaryAwareNormals::UNWEIGHTED; w <= vtkBoundaryAwareNormals::ANGLE; ++w)
    {
      for (bool autoOrient : { false, true })
      {
        int errors = 0;
        auto out = Run(
          in,
          [&](vtkBoundaryAwareNormals* f)
          {
            f->SetWeighting(w);
            f->SetAutoOrient(autoOrient);
          },
          &errors);
        CHECK(errors == 0 && out->GetNumberOfPoints() == 9, "weighting %d: %d errors, %lld points",
          w, errors, (long long)out->GetNumberOfPoints());
        for (vtkIdType id : { 0, 1, 2, 3 })
        {
          CHECK(PointNormal(out, id) == Vec({ 0, 0, 1 }), "weighting %d: point %lld (%g,%g,%g)", w,
            (long long)id, PointNormal(out, id)[0], PointNormal(out, id)[1],
            PointNormal(out, id)[2]);
        }
        for (vtkIdType id : { 4, 5, 6, 7, 8 })
        {
          CHECK(PointNormal(out, id) == Vec({ 0, 0, 0 }), "weighting %d: point %lld not zero", w,
            (long long)id);
        }
      }
    }
  }
  // Tiny triangles, whose area vector's squared length underflows (|n|^2 about 1e-320 and
  // 1e-400): unit normals, +z, whatever the weighting (the fuzzer found 1.0008 long ones).
  for (double side : { 1e-80, 1e-100 })
  {
    auto in = MakeMesh({ { 0, 0, 0 }, { side, 0, 0 }, { 0, side, 0 } }, { { 0, 1, 2 } });
    for (int w = vtkBoundaryAwareNormals::UNWEIGHTED; w <= vtkBoundaryAwareNormals::ANGLE; ++w)
    {
      int errors = 0;
      auto out = Run(
        in, [&](vtkBoundaryAwareNormals* f) { f->SetWeighting(w); }, &errors);
      CHECK(errors == 0 && out->GetNumberOfPoints() == 3, "side %g: %d errors", side, errors);
      for (vtkIdType i = 0; i < 3; ++i)
      {
        const Vec v = PointNormal(out, i);
        CHECK(v == Vec({ 0, 0, 1 }), "side %g, weighting %d: point %lld normal (%.9g %.9g %.9g)",
          side, w, (long long)i, v[0], v[1], v[2]);
      }
    }
  }
  // A mesh of nothing but degenerate triangles.
  {
    auto in = MakeMesh(
      { { 0, 0, 0 }, { 1, 1, 1 }, { 2, 2, 2 }, { 3, 3, 3 } }, { { 0, 1, 2 }, { 1, 3, 2 } });
    int errors = 0;
    auto out = Run(in, nullptr, &errors);
    CHECK(errors == 0 && out->GetNumberOfCells() == 2, "errors %d", errors);
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      const Vec v = PointNormal(out, i);
      CHECK(v == Vec({ 0, 0, 0 }), "all-degenerate: point %lld normal (%g %g %g)", (long long)i,
        v[0], v[1], v[2]);
    }
  }
}

//------------------------------------------------------------------------------
// Point data "Temperature", 100 + the point id: shows where each output point's data came from.
void AddTemperature(vtkPolyData* pd)
{
  vtkNew<vtkFloatArray> temp;
  temp->SetName("Temperature");
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
  {
    temp->InsertNextValue(float(100 + i));
  }
  pd->GetPointData()->AddArray(temp);
}

//------------------------------------------------------------------------------
// Verts, lines, polygons and strips together: cells stay in order and cell data aligned.
void TestCellTypes()
{
  std::vector<Vec> pts = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 1, 1, 0 }, { 2, 0, 0 },
    { 2, 1, 0 }, { 5, 5, 5 } };
  auto in = MakeMesh(pts, { { 0, 1, 3, 2 } });
  vtkNew<vtkCellArray> verts, lines, strips;
  const vtkIdType v[1] = { 6 }, l[2] = { 0, 6 }, s[4] = { 1, 4, 3, 5 };
  verts->InsertNextCell(1, v);
  lines->InsertNextCell(2, l);
  strips->InsertNextCell(4, s);
  in->SetVerts(verts);
  in->SetLines(lines);
  in->SetStrips(strips);
  vtkNew<vtkIntArray> tag; // cell order: vert, line, poly, strip
  tag->SetName("Tag");
  for (int t : { 10, 20, 30, 40 })
  {
    tag->InsertNextValue(t);
  }
  in->GetCellData()->AddArray(tag);
  AddTemperature(in);

  auto out = Run(in,
    [](vtkBoundaryAwareNormals* f)
    {
      f->ComputeCellNormalsOn();
      f->GenerateOriginalPointIdsOn();
      f->SetFeatureAngle(10);
    });
  CHECK(out->GetNumberOfVerts() == 1 && out->GetNumberOfLines() == 1, "verts/lines lost");
  CHECK(out->GetNumberOfPolys() == 3 && out->GetNumberOfStrips() == 0, "polys %lld strips %lld",
    (long long)out->GetNumberOfPolys(), (long long)out->GetNumberOfStrips());
  CHECK(CellIds(out, 2).size() == 4, "the quad is no longer a quad");
  vtkDataArray* outTag = out->GetCellData()->GetArray("Tag");
  const double expected[5] = { 10, 20, 30, 40, 40 };
  for (vtkIdType c = 0; outTag && c < 5; ++c)
  {
    CHECK(outTag->GetComponent(c, 0) == expected[c], "cell %lld tag %g", (long long)c,
      outTag->GetComponent(c, 0));
  }
  vtkDataArray* cn = out->GetCellData()->GetNormals();
  CHECK(cn && cn->GetNumberOfTuples() == 5, "cell normals size");
  for (vtkIdType c = 2; cn && c < 5; ++c)
  {
    CHECK(
      std::fabs(std::fabs(cn->GetComponent(c, 2)) - 1.0) < 1e-7, "cell %lld normal", (long long)c);
  }
  // Every output point carries its input point's data.
  vtkDataArray* outTemp = out->GetPointData()->GetArray("Temperature");
  vtkDataArray* orig = out->GetPointData()->GetArray("OriginalPointIds");
  CHECK(outTemp && orig && outTemp->GetNumberOfTuples() == out->GetNumberOfPoints(),
    "point data not copied");
  for (vtkIdType i = 0; outTemp && orig && i < out->GetNumberOfPoints(); ++i)
  {
    CHECK(outTemp->GetComponent(i, 0) == 100 + orig->GetComponent(i, 0), "point %lld data",
      (long long)i);
  }
  // Strip triangles use VTK's alternating winding: all normals +z here.
  for (vtkIdType id : UsedPoints(out))
  {
    if (id != 6)
    {
      CHECK(PointNormal(out, id)[2] > 0.999, "point %lld normal z %g", (long long)id,
        PointNormal(out, id)[2]);
    }
  }
}

//------------------------------------------------------------------------------
// Field data passes through, as vtkPolyDataNormals passes it.
void TestFieldData()
{
  auto in = Cube();
  vtkNew<vtkIntArray> meta;
  meta->SetName("meta");
  meta->InsertNextValue(42);
  in->GetFieldData()->AddArray(meta);
  auto out = Run(in);
  vtkDataArray* a = out->GetFieldData()->GetArray("meta");
  CHECK(out->GetNumberOfPoints() == 24, "%lld points", (long long)out->GetNumberOfPoints());
  CHECK(a && a->GetNumberOfTuples() == 1 && a->GetComponent(0, 0) == 42, "field data lost");
}

//------------------------------------------------------------------------------
// Without polygons or strips there is no normal to compute: the input passes unchanged, as
// vtkPolyDataNormals passes it (points, vertices, lines, every array), without an error.
void TestNoPolygons()
{
  for (bool withCells : { false, true })
  {
    auto in = Cube();
    in->SetPolys(vtkNew<vtkCellArray>());
    if (withCells)
    {
      vtkNew<vtkCellArray> verts, lines;
      const vtkIdType v[1] = { 7 }, l[3] = { 0, 1, 2 };
      verts->InsertNextCell(1, v);
      lines->InsertNextCell(3, l);
      in->SetVerts(verts);
      in->SetLines(lines);
      vtkNew<vtkIntArray> tag;
      tag->SetName("Tag");
      tag->InsertNextValue(10);
      tag->InsertNextValue(20);
      in->GetCellData()->AddArray(tag);
    }
    AddTemperature(in);
    vtkNew<vtkIntArray> meta;
    meta->SetName("meta");
    meta->InsertNextValue(42);
    in->GetFieldData()->AddArray(meta);
    int errors = 0;
    auto out = Run(in, nullptr, &errors);
    const char* what = withCells ? "verts and lines" : "points only";
    CHECK(errors == 0, "%s: %d errors", what, errors);
    CHECK(
      out->GetNumberOfPoints() == 8, "%s: %lld points", what, (long long)out->GetNumberOfPoints());
    CHECK(out->GetNumberOfVerts() == in->GetNumberOfVerts() &&
        out->GetNumberOfLines() == in->GetNumberOfLines() && out->GetNumberOfPolys() == 0,
      "%s: cells changed", what);
    CHECK(!withCells || CellIds(out, 1) == std::vector<vtkIdType>({ 0, 1, 2 }),
      "%s: the polyline changed", what);
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      CHECK(PointAt(out, i) == PointAt(in, i), "%s: point %lld moved", what, (long long)i);
    }
    CHECK(
      out->GetPointData()->GetArray("Temperature") == in->GetPointData()->GetArray("Temperature"),
      "%s: point data", what);
    CHECK(out->GetCellData()->GetArray("Tag") == in->GetCellData()->GetArray("Tag"),
      "%s: cell data", what);
    CHECK(out->GetFieldData()->GetArray("meta") == meta.Get(), "%s: field data", what);
  }
}

//------------------------------------------------------------------------------
// A polygon of no points, last in the cell array, with cell normals on: kept, normal (0,0,0), and
// no point read for it (its first corner would lie one past the corners of the cell array).
void TestEmptyPolygon()
{
  auto in =
    MakeMesh({ { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 } }, { { 0, 1, 2 }, { 0, 2, 3 } });
  in->GetPolys()->InsertNextCell(0);
  vtkNew<vtkCheckedPoints> coordinates;
  coordinates->DeepCopy(in->GetPoints()->GetData());
  in->GetPoints()->SetData(coordinates);
  int errors = 0;
  auto out = Run(
    in, [](vtkBoundaryAwareNormals* f) { f->ComputeCellNormalsOn(); }, &errors);
  CHECK(errors == 0 && out->GetNumberOfPolys() == 3, "errors %d, %lld polygons", errors,
    (long long)out->GetNumberOfPolys());
  CHECK(CellIds(out, 2).empty(), "the empty polygon got points");
  vtkDataArray* cn = out->GetCellData()->GetNormals();
  const Vec expected[3] = { { 0, 0, 1 }, { 0, 0, 1 }, { 0, 0, 0 } };
  for (vtkIdType c = 0; cn && c < 3; ++c)
  {
    double v[3];
    cn->GetTuple(c, v);
    CHECK(Vec({ v[0], v[1], v[2] }) == expected[c], "cell %lld normal (%g %g %g)", (long long)c,
      v[0], v[1], v[2]);
  }
  CHECK(cn && cn->GetNumberOfTuples() == 3, "cell normals missing");
  CHECK(coordinates->OutOfRange == 0, "%d reads of points outside [0, 4)", coordinates->OutOfRange);
}

//------------------------------------------------------------------------------
// A lumpy sphere with sharp creases: enough work to be split across threads.
vtkSmartPointer<vtkPolyData> LumpySphere(int res)
{
  auto pd = Sphere(res, res / 2 + 1);
  vtkPoints* pts = pd->GetPoints();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> jitter(-0.004, 0.004);
  for (vtkIdType i = 0; i < pts->GetNumberOfPoints(); ++i)
  {
    double p[3];
    pts->GetPoint(i, p);
    const double s = (p[2] > 0.2 ? 1.3 : 1.0) + jitter(rng); // a step ring: sharp edges
    pts->SetPoint(i, p[0] * s, p[1] * s, p[2] * s);
  }
  return pd;
}

void TestDeterminism()
{
  auto in = LumpySphere(300);
  vtkSmartPointer<vtkPolyData> results[2];
  int threads[2] = { 0, 0 };
  for (int t = 0; t < 2; ++t)
  {
    vtkSMPTools::LocalScope(vtkSMPTools::Config{ t + 1, "STDThread", false },
      [&]()
      {
        threads[t] = vtkSMPTools::GetEstimatedNumberOfThreads();
        results[t] = Run(in, [](vtkBoundaryAwareNormals* f) { f->ComputeCellNormalsOn(); });
      });
  }
  std::printf("threads %d vs %d, %lld output points\n", threads[0], threads[1],
    (long long)results[0]->GetNumberOfPoints());
  CHECK(threads[0] == 1 && threads[1] == 2, "could not select 1 and 2 STDThread threads");
  CHECK(results[0]->GetNumberOfPoints() > in->GetNumberOfPoints(), "no split points");
  CHECK(results[0]->GetNumberOfPoints() == results[1]->GetNumberOfPoints(), "point counts differ");
  auto* n0 = vtkFloatArray::SafeDownCast(results[0]->GetPointData()->GetNormals());
  auto* n1 = vtkFloatArray::SafeDownCast(results[1]->GetPointData()->GetNormals());
  CHECK(n0 && n1 && n0->GetNumberOfValues() == n1->GetNumberOfValues(), "normals missing");
  if (n0 && n1 && n0->GetNumberOfValues() == n1->GetNumberOfValues())
  {
    CHECK(std::memcmp(
            n0->GetPointer(0), n1->GetPointer(0), sizeof(float) * n0->GetNumberOfValues()) == 0,
      "point normals differ between 1 and 2 threads");
  }
  auto* c0 = vtkFloatArray::SafeDownCast(results[0]->GetCellData()->GetNormals());
  auto* c1 = vtkFloatArray::SafeDownCast(results[1]->GetCellData()->GetNormals());
  CHECK(c0 && c1 &&
      std::memcmp(c0->GetPointer(0), c1->GetPointer(0), sizeof(float) * c0->GetNumberOfValues()) ==
        0,
    "cell normals differ");
  vtkNew<vtkIdList> a, b;
  bool same = results[0]->GetNumberOfCells() == results[1]->GetNumberOfCells();
  for (vtkIdType c = 0; same && c < results[0]->GetNumberOfCells(); ++c)
  {
    results[0]->GetCellPoints(c, a);
    results[1]->GetCellPoints(c, b);
    same = std::equal(a->begin(), a->end(), b->begin(), b->end());
  }
  CHECK(same, "connectivity differs between 1 and 2 threads");
}

//------------------------------------------------------------------------------
// Unweighted normals against OpenMesh's own reference: add_face() + update_face_normals() +
// update_halfedge_normals(feature angle), which average unit facet normals over the same
// surfaces (stopping at boundaries and feature edges). Compared corner by corner.
void TestOpenMeshReference()
{
  struct Traits : public OpenMesh::DefaultTraits
  {
    using Point = OpenMesh::Vec3d;
    using Normal = OpenMesh::Vec3d;
    HalfedgeAttributes(OpenMesh::Attributes::Normal | OpenMesh::Attributes::PrevHalfedge);
    FaceAttributes(OpenMesh::Attributes::Normal);
  };
  using OM = OpenMesh::PolyMesh_ArrayKernelT<Traits>;
  std::vector<vtkSmartPointer<vtkPolyData>> meshes = { LumpySphere(60), Cylinder(16, true),
    Cylinder(16, false) }; // 12 sides would put dihedrals at exactly 30 deg
  // An open patch too: boundaries must stop the averaging exactly as in OpenMesh.
  {
    auto sheet = MixedSheet(10, 1);
    meshes.push_back(Run(sheet, nullptr)); // consistently oriented by the filter
  }
  for (size_t m = 0; m < meshes.size(); ++m)
  {
    vtkPolyData* in = meshes[m];
    const double angle = 30.0;
    OM om;
    om.request_face_normals();
    om.request_halfedge_normals();
    for (vtkIdType i = 0; i < in->GetNumberOfPoints(); ++i)
    {
      const Vec p = PointAt(in, i);
      om.add_vertex(OM::Point(p[0], p[1], p[2]));
    }
    std::vector<OpenMesh::FaceHandle> faces;
    for (vtkIdType c = 0; c < in->GetNumberOfCells(); ++c)
    {
      std::vector<OpenMesh::VertexHandle> vh;
      for (vtkIdType id : CellIds(in, c))
      {
        vh.emplace_back(static_cast<int>(id));
      }
      faces.push_back(om.add_face(vh));
      CHECK(faces.back().is_valid(), "mesh %zu: OpenMesh refused face %lld", m, (long long)c);
    }
    om.update_face_normals();
    om.update_halfedge_normals(vtkMath::RadiansFromDegrees(angle));

    auto out = Run(in,
      [&](vtkBoundaryAwareNormals* f)
      {
        f->SetWeightingToUnweighted();
        f->SetFeatureAngle(angle);
      });
    double worst = 0.0;
    for (vtkIdType c = 0; c < in->GetNumberOfCells(); ++c)
    {
      if (!faces[c].is_valid())
      {
        continue;
      }
      const auto inIds = CellIds(in, c);
      const auto outIds = CellIds(out, c);
      for (auto h : om.fh_range(faces[c]))
      {
        // A halfedge's normal is its to-vertex's normal in its face.
        const int v = om.to_vertex_handle(h).idx();
        const size_t k = std::find(inIds.begin(), inIds.end(), v) - inIds.begin();
        const OM::Normal ref = om.normal(h);
        worst = std::max(worst, AngleDeg(PointNormal(out, outIds[k]), { ref[0], ref[1], ref[2] }));
      }
    }
    std::printf("mesh %zu: largest angle to OpenMesh's halfedge normals %.3g deg\n", m, worst);
    CHECK(worst < 1e-4, "mesh %zu differs from OpenMesh by %g deg", m, worst);
  }
}

//------------------------------------------------------------------------------
// The OpenMesh mesh is kept when only parameters change, and rebuilt when the input changes.
void TestReuse()
{
  auto in = LumpySphere(80);
  vtkNew<vtkBoundaryAwareNormals> f;
  f->SetInputData(in);
  f->Update();
  CHECK(!f->GetMeshReused(), "first run reused a mesh");
  for (double angle : { 10.0, 45.0 })
  {
    for (int w = vtkBoundaryAwareNormals::UNWEIGHTED; w <= vtkBoundaryAwareNormals::ANGLE; ++w)
    {
      f->SetFeatureAngle(angle);
      f->SetWeighting(w);
      f->Update();
      CHECK(f->GetMeshReused(), "parameter change rebuilt the mesh");
      auto fresh = Run(in,
        [&](vtkBoundaryAwareNormals* g)
        {
          g->SetFeatureAngle(angle);
          g->SetWeighting(w);
        });
      auto* a = vtkFloatArray::SafeDownCast(f->GetOutput()->GetPointData()->GetNormals());
      auto* b = vtkFloatArray::SafeDownCast(fresh->GetPointData()->GetNormals());
      CHECK(a->GetNumberOfValues() == b->GetNumberOfValues() &&
          std::memcmp(a->GetPointer(0), b->GetPointer(0), sizeof(float) * a->GetNumberOfValues()) ==
            0,
        "reused mesh gives different normals (angle %g, weighting %d)", angle, w);
    }
  }
  in->GetPoints()->SetPoint(0, 0.0, 0.0, 2.0);
  in->GetPoints()->Modified();
  f->Update();
  CHECK(!f->GetMeshReused(), "modified input reused the old mesh");
  CHECK(PointAt(f->GetOutput(), 0) == Vec({ 0.0, 0.0, 2.0 }), "output does not follow input");
  f->ConsistencyOff();
  f->Update();
  CHECK(!f->GetMeshReused(), "Consistency change reused the mesh");
}

void TestPrintSelf()
{
  vtkNew<vtkBoundaryAwareNormals> f;
  f->SetRegionArrayName("Region");
  std::ostringstream os;
  f->Print(os);
  for (const char* key : { "Weighting: Angle", "FeatureAngle: 30", "Splitting: On",
         "RegionArrayName: Region", "Consistency: On", "AutoOrient: Off", "ComputeCellNormals: Off",
         "GenerateOriginalPointIds: Off", "OriginalPointIdsArrayName: OriginalPointIds" })
  {
    CHECK(os.str().find(key) != std::string::npos, "PrintSelf lacks '%s'", key);
  }
}
} // namespace

int main(int argc, char* argv[])
{
  const std::map<std::string, void (*)()> cases = { { "Cube", TestCube },
    { "Cylinder", TestCylinder }, { "Regions", TestRegions }, { "NonManifold", TestNonManifold },
    { "Consistency", TestConsistency }, { "Robustness", TestRobustness },
    { "CellTypes", TestCellTypes }, { "FieldData", TestFieldData },
    { "NoPolygons", TestNoPolygons }, { "EmptyPolygon", TestEmptyPolygon },
    { "Determinism", TestDeterminism }, { "OpenMeshReference", TestOpenMeshReference },
    { "Reuse", TestReuse }, { "PrintSelf", TestPrintSelf } };
  std::vector<std::string> run;
  if (argc > 1)
  {
    run.assign(argv + 1, argv + argc);
  }
  else
  {
    for (const auto& c : cases)
    {
      run.push_back(c.first);
    }
  }
  for (const std::string& name : run)
  {
    auto it = cases.find(name);
    if (it == cases.end())
    {
      std::printf("unknown case %s\n", name.c_str());
      return 2;
    }
    const int before = Failures;
    it->second();
    std::printf("%s: %s\n", name.c_str(), Failures == before ? "passed" : "FAILED");
  }
  return Failures == 0 ? 0 : 1;
}
