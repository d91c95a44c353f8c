// BenchNormals: vtkBoundaryAwareNormals against vtkPolyDataNormals (splitting and consistency on,
// same feature angle) and vtkTriangleMeshPointNormals (no splitting) on a 1M-triangle sphere and
// a 1M-triangle box with sharp edges. Prints the median of repeated runs, the ratios, and the
// largest angle between vtkBoundaryAwareNormals' and vtkPolyDataNormals' normals at the points
// that both split alike.
//
//   BenchNormals [runs=7] [threads=0 (all)]
//
// vtkSMPTools runs on the STDThread backend (ParaView's VTK defaults to Sequential).
// "cold" runs a new filter (builds the OpenMesh mesh); "warm" changes only the feature angle
// on the same filter, which reuses the mesh.

#include "vtkBoundaryAwareNormals.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkTimerLog.h"
#include "vtkTriangleMeshPointNormals.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <unordered_map>
#include <vector>

namespace
{
const double FeatureAngle = 30.0;

vtkSmartPointer<vtkPolyData> Sphere()
{
  vtkNew<vtkSphereSource> s;
  s->SetThetaResolution(1000);
  s->SetPhiResolution(502); // 1000 * (2 * 500) = 1,000,000 triangles
  s->Update();
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->DeepCopy(s->GetOutput());
  pd->GetPointData()->Initialize();
  return pd;
}

// The surface of [-1,1]^3, each face an n x n grid of split quads, points shared along the
// cube's edges and corners (so the sharp edges must be found by the feature angle).
vtkSmartPointer<vtkPolyData> Box(int n)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> tris;
  std::unordered_map<long long, vtkIdType> ids;
  auto point = [&](int i, int j, int k)
  {
    const long long key = (static_cast<long long>(i) * (n + 1) + j) * (n + 1) + k;
    auto it = ids.find(key);
    if (it != ids.end())
    {
      return it->second;
    }
    const vtkIdType id =
      points->InsertNextPoint(2.0 * i / n - 1.0, 2.0 * j / n - 1.0, 2.0 * k / n - 1.0);
    ids.emplace(key, id);
    return id;
  };
  // For each axis and side, a grid in the two other axes, wound outwards.
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int side = 0; side < 2; ++side)
    {
      const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
      for (int u = 0; u < n; ++u)
      {
        for (int v = 0; v < n; ++v)
        {
          vtkIdType q[4];
          const int du[4] = { 0, 1, 1, 0 }, dv[4] = { 0, 0, 1, 1 };
          for (int c = 0; c < 4; ++c)
          {
            int ijk[3];
            ijk[axis] = side * n;
            ijk[a1] = u + du[c];
            ijk[a2] = v + dv[c];
            q[c] = point(ijk[0], ijk[1], ijk[2]);
          }
          // e_a1 x e_a2 = e_axis: counter-clockwise is outward on the + side.
          const vtkIdType t0[3] = { q[0], side ? q[1] : q[2], side ? q[2] : q[1] };
          const vtkIdType t1[3] = { q[0], side ? q[2] : q[3], side ? q[3] : q[2] };
          tris->InsertNextCell(3, t0);
          tris->InsertNextCell(3, t1);
        }
      }
    }
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetPolys(tris);
  return pd;
}

double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

double TimeMs(const std::function<void()>& f)
{
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  f();
  timer->StopTimer();
  return 1000.0 * timer->GetElapsedTime();
}

// Largest angle between the two filters' normals over the corners of the points that both
// split alike: both keep the cells in order, so corner k of cell c is the same input point in
// both outputs; a point splits alike when the two partitions of its corners into output points
// are the same (a one-to-one map between the two filters' output ids).
void Compare(vtkPolyData* input, vtkPolyData* ours, vtkPolyData* theirs, const char* what)
{
  const vtkIdType numPts = input->GetNumberOfPoints();
  std::vector<vtkIdType> oursToTheirs(ours->GetNumberOfPoints(), -1);
  std::vector<vtkIdType> theirsToOurs(theirs->GetNumberOfPoints(), -1);
  std::vector<unsigned char> alike(numPts, 1);
  vtkCellArray* inPolys = input->GetPolys();
  vtkCellArray* a = ours->GetPolys();
  vtkCellArray* b = theirs->GetPolys();
  if (a->GetNumberOfCells() != b->GetNumberOfCells())
  {
    std::printf("  %s: cell counts differ\n", what);
    return;
  }
  vtkNew<vtkIdList> in, ia, ib;
  for (int pass = 0; pass < 2; ++pass)
  {
    double worst = 0.0;
    vtkIdType corners = 0, compared = 0;
    for (vtkIdType c = 0; c < a->GetNumberOfCells(); ++c)
    {
      inPolys->GetCellAtId(c, in);
      a->GetCellAtId(c, ia);
      b->GetCellAtId(c, ib);
      for (vtkIdType k = 0; k < in->GetNumberOfIds(); ++k)
      {
        const vtkIdType p = in->GetId(k), x = ia->GetId(k), y = ib->GetId(k);
        if (pass == 0)
        {
          vtkIdType& xy = oursToTheirs[x];
          vtkIdType& yx = theirsToOurs[y];
          if ((xy >= 0 && xy != y) || (yx >= 0 && yx != x))
          {
            alike[p] = 0;
          }
          xy = y;
          yx = x;
          continue;
        }
        ++corners;
        if (!alike[p])
        {
          continue;
        }
        ++compared;
        double n0[3], n1[3], cross[3];
        ours->GetPointData()->GetNormals()->GetTuple(x, n0);
        theirs->GetPointData()->GetNormals()->GetTuple(y, n1);
        vtkMath::Cross(n0, n1, cross);
        worst = std::max(worst,
          vtkMath::DegreesFromRadians(std::atan2(vtkMath::Norm(cross), vtkMath::Dot(n0, n1))));
      }
    }
    if (pass == 1)
    {
      vtkIdType alikePoints = 0;
      for (unsigned char v : alike)
      {
        alikePoints += v;
      }
      std::printf("  max angle to vtkPolyDataNormals (%s): %.3g deg over %lld of %lld corners "
                  "(%lld of %lld points split alike)\n",
        what, worst, (long long)compared, (long long)corners, (long long)alikePoints,
        (long long)numPts);
    }
  }
}

void Bench(const char* name, vtkPolyData* mesh, int runs)
{
  std::printf("%s: %lld triangles, %lld points\n", name, (long long)mesh->GetNumberOfPolys(),
    (long long)mesh->GetNumberOfPoints());
  std::vector<double> cold, warm, vtk, tri;
  vtkSmartPointer<vtkPolyData> oursOut, vtkOut;
  vtkNew<vtkBoundaryAwareNormals> reused;
  reused->SetInputData(mesh);
  reused->SetFeatureAngle(FeatureAngle);
  reused->Update();
  for (int r = 0; r < runs; ++r)
  {
    {
      vtkNew<vtkBoundaryAwareNormals> f;
      f->SetInputData(mesh);
      f->SetFeatureAngle(FeatureAngle);
      cold.push_back(TimeMs([&] { f->Update(); }));
      oursOut = f->GetOutput();
    }
    // Only the feature angle changes: the OpenMesh mesh is reused.
    reused->SetFeatureAngle(r % 2 ? FeatureAngle : FeatureAngle + 1e-9);
    warm.push_back(TimeMs([&] { reused->Update(); }));
    if (!reused->GetMeshReused())
    {
      std::printf("  (warm run did not reuse the mesh)\n");
    }
    {
      vtkNew<vtkPolyDataNormals> f;
      f->SetInputData(mesh);
      f->SetFeatureAngle(FeatureAngle);
      f->SplittingOn();
      f->ConsistencyOn();
      vtk.push_back(TimeMs([&] { f->Update(); }));
      vtkOut = f->GetOutput();
    }
    {
      vtkNew<vtkTriangleMeshPointNormals> f;
      f->SetInputData(mesh);
      tri.push_back(TimeMs([&] { f->Update(); }));
    }
  }
  const double mCold = Median(cold), mWarm = Median(warm), mVtk = Median(vtk), mTri = Median(tri);
  std::printf("  vtkBoundaryAwareNormals (cold, builds mesh)  median %8.1f ms\n", mCold);
  std::printf("  vtkBoundaryAwareNormals (warm, mesh reused)  median %8.1f ms\n", mWarm);
  std::printf("  vtkPolyDataNormals (splitting, consistency)  median %8.1f ms\n", mVtk);
  std::printf("  vtkTriangleMeshPointNormals (no splitting)   median %8.1f ms\n", mTri);
  std::printf(
    "  speed-up over vtkPolyDataNormals: cold %.2fx, warm %.2fx\n", mVtk / mCold, mVtk / mWarm);
  std::printf("  output points: vtkBoundaryAwareNormals %lld, vtkPolyDataNormals %lld\n",
    (long long)oursOut->GetNumberOfPoints(), (long long)vtkOut->GetNumberOfPoints());
  Compare(mesh, oursOut, vtkOut, "default Angle weighting");
  {
    vtkNew<vtkBoundaryAwareNormals> f;
    f->SetInputData(mesh);
    f->SetFeatureAngle(FeatureAngle);
    f->SetWeightingToUnweighted(); // vtkPolyDataNormals' own weighting
    f->Update();
    Compare(mesh, f->GetOutput(), vtkOut, "Unweighted, as vtkPolyDataNormals");
  }
}
} // namespace

int main(int argc, char* argv[])
{
  const int runs = argc > 1 ? std::max(5, std::atoi(argv[1])) : 7;
  const int threads = argc > 2 ? std::atoi(argv[2]) : 0;
  if (!vtkSMPTools::SetBackend("STDThread"))
  {
    std::printf("STDThread backend not available; using %s\n", vtkSMPTools::GetBackend());
  }
  vtkSMPTools::Initialize(threads);
  std::printf("BenchNormals: %d runs, vtkSMPTools backend %s, %d threads, feature angle %g\n", runs,
    vtkSMPTools::GetBackend(), vtkSMPTools::GetEstimatedNumberOfThreads(), FeatureAngle);
  Bench("sphere", Sphere(), runs);
  Bench("box", Box(289), runs); // 6 * 289^2 * 2 = 1,002,252 triangles
  return 0;
}
