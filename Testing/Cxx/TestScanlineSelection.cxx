// Hardware selection (vtkHardwareSelector) of actors drawn by vtkScanlinePolyDataMapper in a
// live window (run under xvfb-run). Cells: a rectangle selects exactly the cells the mapper's own
// per-pixel ids show in it, which for a plane of quads seen head-on are known in advance and
// equal what VTK's OpenGL mapper selects in the same view (of the plane without the vertex cell,
// which OpenGL draws and the scanline renderer does not); cell ids skip verts and lines as
// vtkPolyData numbers cells; a cell-id array (ParaView's vtkOriginalCellIds) is reported instead
// of the index, values past 24 bits included (the high pass); composite input reports each
// block's flat index; a GPU actor in front hides what it covers. Points: the same point sets as
// vtkOpenGLPolyDataMapper (vtkCompositePolyDataMapper2 for composite input) selects in the same
// scenes, which decide by 6-pixel squares, a 2/65000 depth offset, the last point drawn and
// depth writes left off; point-id arrays; GPU actors in front and just behind.
#include "vtkScanlinePolyDataMapper.h"

#include "CoreTest.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCompositePolyDataMapper2.h>
#include <vtkCubeSource.h>
#include <vtkDataSetAttributes.h>
#include <vtkHardwareSelector.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSelection.h>
#include <vtkSelectionNode.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>

#include <algorithm>
#include <array>
#include <iostream>
#include <iterator>
#include <map>
#include <set>
#include <utility>

namespace
{

constexpr int kWidth = 200;
constexpr int kHeight = 150;

using CellSet = std::set<std::pair<unsigned int, vtkIdType>>; // (composite index, cell id)

// A plane of 4 x 3 quads in z = 0, [0, 4] x [0, 3], cells 0-11 row by row from the bottom.
vtkSmartPointer<vtkPolyData> Plane(int columns = 4, int rows = 3)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(0.0, 0.0, 0.0);
  plane->SetPoint1(4.0, 0.0, 0.0);
  plane->SetPoint2(0.0, 3.0, 0.0);
  plane->SetResolution(columns, rows);
  plane->Update();
  vtkSmartPointer<vtkPolyData> output = plane->GetOutput();
  return output;
}

// The same plane with a vertex cell before its quads: the quads are cells 1-12.
vtkSmartPointer<vtkPolyData> PlaneAfterVertex()
{
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->DeepCopy(Plane());
  vtkNew<vtkCellArray> verts;
  const vtkIdType point = 0;
  verts->InsertNextCell(1, &point);
  data->SetVerts(verts);
  return data;
}

// A box drawn by VTK's OpenGL mapper over [-1, right] x [-1, 4] x [1, 2], in front of the plane.
vtkSmartPointer<vtkActor> AddGpuBox(vtkRenderer* renderer, double right)
{
  vtkNew<vtkCubeSource> cube;
  cube->SetBounds(-1.0, right, -1.0, 4.0, 1.0, 2.0);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(cube->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  renderer->AddActor(actor);
  return actor;
}

// An id array past 24 bits: 2^30 + step * k for the k-th of count tuples.
void AddIdArray(vtkDataSetAttributes* attributes, const char* name, vtkIdType count, int step)
{
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName(name);
  for (vtkIdType k = 0; k < count; ++k)
  {
    ids->InsertNextValue((vtkIdType(1) << 30) + step * k);
  }
  attributes->AddArray(ids);
}

// A strip of 8 triangles over [0, 4] x [top - 1, top] in z = 0: the zigzag (0,top-1) (0,top)
// (1,top-1) (1,top) ..., points 0-9.
vtkSmartPointer<vtkPolyData> ZigzagStrip(double top)
{
  auto strip = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  for (int k = 0; k <= 4; ++k)
  {
    points->InsertNextPoint(k, top - 1.0, 0.0);
    points->InsertNextPoint(k, top, 0.0);
  }
  vtkNew<vtkCellArray> strips;
  vtkIdType zigzag[10];
  for (int k = 0; k < 10; ++k)
  {
    zigzag[k] = k;
  }
  strips->InsertNextCell(10, zigzag);
  strip->SetStrips(strips);
  strip->SetPoints(points);
  return strip;
}

// Head on, parallel projection: [0, 4] x [0, 3] fills [20, 180) x [15, 135) of the window, 40
// pixels a quad, quad edges between pixel centres.
void HeadOn(vtkCamera* camera)
{
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(2.0, 1.5, 0.0);
  camera->SetPosition(2.0, 1.5, 10.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetParallelScale(kHeight / 2.0 / 40.0);
  camera->SetClippingRange(1.0, 20.0);
}

void SetCamera(vtkRenderer* renderer)
{
  HeadOn(renderer->GetActiveCamera());
}

// What the selector gives for the rectangle, per prop.
std::map<vtkProp*, CellSet> Select(
  vtkRenderer* renderer, int field, unsigned x0, unsigned y0, unsigned x1, unsigned y1)
{
  vtkNew<vtkHardwareSelector> selector;
  selector->SetRenderer(renderer);
  selector->SetFieldAssociation(field);
  selector->SetArea(x0, y0, x1, y1);
  std::map<vtkProp*, CellSet> found;
  vtkSmartPointer<vtkSelection> selection;
  selection.TakeReference(selector->Select());
  for (unsigned int n = 0; selection && n < selection->GetNumberOfNodes(); ++n)
  {
    vtkSelectionNode* node = selection->GetNode(n);
    auto* prop = vtkProp::SafeDownCast(node->GetProperties()->Get(vtkSelectionNode::PROP()));
    const unsigned int composite = node->GetProperties()->Has(vtkSelectionNode::COMPOSITE_INDEX())
      ? node->GetProperties()->Get(vtkSelectionNode::COMPOSITE_INDEX())
      : 0;
    auto* ids = vtkIdTypeArray::SafeDownCast(node->GetSelectionList());
    for (vtkIdType k = 0; ids && k < ids->GetNumberOfTuples(); ++k)
    {
      found[prop].insert({ composite, ids->GetValue(k) });
    }
  }
  return found;
}

// The cells the mapper's last per-pixel ids show in the rectangle; composite 1 for a
// vtkPolyData input, as VTK's mappers report it.
CellSet Visible(vtkScanlinePolyDataMapper* mapper, bool composite, unsigned x0, unsigned y0,
  unsigned x1, unsigned y1)
{
  CellSet cells;
  const unsigned int* ids = mapper->GetLastTriangleIds();
  CHECK(ids != nullptr);
  for (unsigned y = y0; ids && y <= y1; ++y)
  {
    for (unsigned x = x0; x <= x1; ++x)
    {
      const unsigned int triangle = ids[y * kWidth + x];
      unsigned int flat = 0;
      vtkIdType cell = -1;
      if (triangle != 0xffffffffu && mapper->GetSelectionCell(triangle, flat, cell))
      {
        cells.insert({ composite ? flat : 1u, cell });
      }
    }
  }
  return cells;
}

CellSet Cells(unsigned int composite, std::initializer_list<vtkIdType> ids)
{
  CellSet cells;
  for (vtkIdType id : ids)
  {
    cells.insert({ composite, id });
  }
  return cells;
}

void Print(const char* what, const CellSet& cells)
{
  std::cout << what << ":";
  for (const auto& cell : cells)
  {
    std::cout << " " << cell.first << "/" << cell.second;
  }
  std::cout << "\n";
}

struct View
{
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  View()
  {
    this->Window->SetSize(kWidth, kHeight);
    this->Window->SetMultiSamples(0);
    this->Window->AddRenderer(this->Renderer);
    SetCamera(this->Renderer);
  }
};

// The ids in one set and not the other.
CellSet Minus(const CellSet& a, const CellSet& b)
{
  CellSet difference;
  std::set_difference(
    a.begin(), a.end(), b.begin(), b.end(), std::inserter(difference, difference.end()));
  return difference;
}

// A Scanline and an OpenGL actor of the same data in two windows of the same view.
struct Pair
{
  View Scanline;
  View Gpu;
  vtkNew<vtkScanlinePolyDataMapper> Mapper;
  vtkNew<vtkActor> Actor;
  vtkNew<vtkActor> GpuActor;
  Pair(vtkDataObject* data, vtkMapper* gpuMapper)
  {
    this->Mapper->SetInputDataObject(data);
    this->Actor->SetMapper(this->Mapper);
    this->Scanline.Renderer->AddActor(this->Actor);
    gpuMapper->SetInputDataObject(data);
    this->GpuActor->SetMapper(gpuMapper);
    this->Gpu.Renderer->AddActor(this->GpuActor);
  }
  void Camera(void (*place)(vtkCamera*))
  {
    place(this->Scanline.Renderer->GetActiveCamera());
    place(this->Gpu.Renderer->GetActiveCamera());
    this->Scanline.Window->Render();
    this->Gpu.Window->Render();
  }
  // The points both select in the rectangle; false, printing the differences, if they differ
  // in more than allowed points.
  bool SamePoints(const char* what, unsigned x0, unsigned y0, unsigned x1, unsigned y1,
    std::size_t allowed = 0, std::size_t* count = nullptr)
  {
    const int points = vtkDataObject::FIELD_ASSOCIATION_POINTS;
    CellSet scanline = Select(this->Scanline.Renderer, points, x0, y0, x1, y1)[this->Actor];
    CellSet gpu = Select(this->Gpu.Renderer, points, x0, y0, x1, y1)[this->GpuActor];
    const CellSet onlyScanline = Minus(scanline, gpu);
    const CellSet onlyGpu = Minus(gpu, scanline);
    std::cout << what << ": " << scanline.size() << " points (OpenGL " << gpu.size() << "), "
              << onlyScanline.size() + onlyGpu.size() << " differ\n";
    if (!onlyScanline.empty())
    {
      Print("  only scanline", onlyScanline);
    }
    if (!onlyGpu.empty())
    {
      Print("  only opengl  ", onlyGpu);
    }
    if (count)
    {
      *count = scanline.size();
    }
    return !scanline.empty() && onlyScanline.size() + onlyGpu.size() <= allowed;
  }
};

// The sphere seen from an angle, in perspective, about 75 pixels across.
void Oblique(vtkCamera* camera)
{
  camera->ParallelProjectionOff();
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(1.2, 1.5, 3.4);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetViewAngle(40.0);
  camera->SetClippingRange(1.0, 10.0);
}

void ObliqueParallel(vtkCamera* camera)
{
  Oblique(camera);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(0.6);
}

// A sphere of radius 0.5, theta x 2/3 theta facets.
vtkSmartPointer<vtkPolyData> Sphere(int theta)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(theta);
  sphere->SetPhiResolution(theta * 2 / 3);
  sphere->Update();
  vtkSmartPointer<vtkPolyData> output = sphere->GetOutput();
  return output;
}

} // namespace

int main()
{
  const int cells = vtkDataObject::FIELD_ASSOCIATION_CELLS;

  // One plane, Scanline and OpenGL mappers side by side in two windows of the same view.
  {
    View view;
    vtkNew<vtkScanlinePolyDataMapper> mapper;
    mapper->SetInputData(PlaneAfterVertex());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    view.Renderer->AddActor(actor);
    view.Window->Render();

    View gpuView;
    vtkNew<vtkPolyDataMapper> gpuMapper;
    gpuMapper->SetInputData(Plane()); // OpenGL draws the vertex too: the plane alone
    vtkNew<vtkActor> gpuActor;
    gpuActor->SetMapper(gpuMapper);
    gpuView.Renderer->AddActor(gpuActor);
    gpuView.Window->Render();

    struct Case
    {
      unsigned X0, Y0, X1, Y1;
      CellSet Expected;
    };
    const Case cases[] = {
      { 0, 0, kWidth - 1, kHeight - 1, Cells(1, { 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12 }) },
      { 25, 20, 50, 50, Cells(1, { 1 }) },          // inside the first quad
      { 55, 50, 90, 60, Cells(1, { 1, 2, 5, 6 }) }, // across two rows and columns
      { 175, 130, 199, 149, Cells(1, { 12 }) },     // the last quad's corner and background
      { 0, 0, 10, 10, CellSet() },                  // background only
    };
    for (const Case& c : cases)
    {
      std::map<vtkProp*, CellSet> found = Select(view.Renderer, cells, c.X0, c.Y0, c.X1, c.Y1);
      CHECK(found.count(actor) == (c.Expected.empty() ? 0u : 1u));
      const CellSet visible = Visible(mapper, false, c.X0, c.Y0, c.X1, c.Y1);
      std::map<vtkProp*, CellSet> gpu = Select(gpuView.Renderer, cells, c.X0, c.Y0, c.X1, c.Y1);
      Print("scanline", found[actor]);
      Print("visible ", visible);
      Print("opengl  ", gpu[gpuActor]);
      CHECK(found[actor] == visible);
      CHECK(found[actor] == c.Expected);
      CellSet expectedGpu; // the same quads, numbered from 0
      for (const auto& cell : c.Expected)
      {
        expectedGpu.insert({ cell.first, cell.second - 1 });
      }
      CHECK(gpu[gpuActor] == expectedGpu);
    }

    // After the selections the next frame renders into the arrays of the one before: a
    // selection does not keep the frame's depth (the bridge never writes an array someone else
    // holds, so it would allocate and write a whole new frame).
    vtkDataArray* depthBefore = mapper->GetOutputImage()->GetPointData()->GetArray("Depth");
    view.Window->Render();
    CHECK(
      depthBefore && mapper->GetOutputImage()->GetPointData()->GetArray("Depth") == depthBefore);

    // A GPU cube in front of the left half hides those quads; it is selected itself.
    vtkSmartPointer<vtkActor> cubeActor = AddGpuBox(view.Renderer, 2.0);
    view.Window->Render();
    std::map<vtkProp*, CellSet> found = Select(view.Renderer, cells, 0, 0, kWidth - 1, kHeight - 1);
    Print("behind the cube", found[actor]);
    CHECK(found[actor] == Cells(1, { 3, 4, 7, 8, 11, 12 }));
    CHECK(!found[cubeActor].empty());
    view.Renderer->RemoveActor(cubeActor);

    // The property's culling, changed between two selections with no render in between: the
    // ids of the last selection are not reused. The plane faces the camera, so front-face
    // culling leaves nothing to select, and with both on only back faces are culled, as the
    // OpenGL mapper culls.
    for (vtkActor* each : { actor.GetPointer(), gpuActor.GetPointer() })
    {
      each->GetProperty()->FrontfaceCullingOn();
    }
    found = Select(view.Renderer, cells, 0, 0, kWidth - 1, kHeight - 1);
    CHECK(found.count(actor) == 0);
    CHECK(Select(gpuView.Renderer, cells, 0, 0, kWidth - 1, kHeight - 1).count(gpuActor) == 0);
    for (vtkActor* each : { actor.GetPointer(), gpuActor.GetPointer() })
    {
      each->GetProperty()->BackfaceCullingOn();
    }
    found = Select(view.Renderer, cells, 0, 0, kWidth - 1, kHeight - 1);
    CHECK(found[actor].size() == 12);
    CHECK(Select(gpuView.Renderer, cells, 0, 0, kWidth - 1, kHeight - 1)[gpuActor].size() == 12);
    for (vtkActor* each : { actor.GetPointer(), gpuActor.GetPointer() })
    {
      each->GetProperty()->FrontfaceCullingOff();
      each->GetProperty()->BackfaceCullingOff();
    }

    // A cell-id array is reported instead of the index, past 24 bits too (the high pass).
    vtkSmartPointer<vtkPolyData> tagged = PlaneAfterVertex();
    AddIdArray(tagged->GetCellData(), "vtkOriginalCellIds", tagged->GetNumberOfCells(), 7);
    mapper->SetInputData(tagged);
    mapper->SetCellIdArrayName("vtkOriginalCellIds");
    view.Window->Render();
    found = Select(view.Renderer, cells, 55, 50, 90, 60);
    Print("original ids", found[actor]);
    const vtkIdType base = vtkIdType(1) << 30;
    CHECK(found[actor] == Cells(1, { base + 7, base + 14, base + 35, base + 42 }));
  }

  // Composite input: two blocks side by side, the second made of a triangle strip after a line;
  // averaged normals (the filters' renumbering of strips is undone).
  {
    View view;
    vtkNew<vtkMultiBlockDataSet> blocks;
    blocks->SetNumberOfBlocks(2);
    blocks->SetBlock(0, Plane());
    // A strip over [0, 4] x [-1, 0], below the plane, after a line cell.
    vtkSmartPointer<vtkPolyData> strip = ZigzagStrip(0.0);
    vtkNew<vtkCellArray> lines;
    const vtkIdType line[2] = { 0, 1 };
    lines->InsertNextCell(2, line);
    strip->SetLines(lines);
    blocks->SetBlock(1, strip);

    vtkNew<vtkScanlinePolyDataMapper> mapper;
    mapper->SetInputDataObject(blocks);
    mapper->SetNormalsSource(1); // averaged: through vtkBoundaryAwareNormals
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    view.Renderer->AddActor(actor);
    vtkCamera* camera = view.Renderer->GetActiveCamera();
    camera->SetFocalPoint(2.0, 1.0, 0.0); // [0, 4] x [-1, 3] at 30 pixels a unit
    camera->SetPosition(2.0, 1.0, 10.0);
    camera->SetParallelScale(kHeight / 2.0 / 30.0);
    view.Window->Render();
    std::map<vtkProp*, CellSet> found = Select(view.Renderer, cells, 0, 0, kWidth - 1, kHeight - 1);
    const CellSet visible = Visible(mapper, true, 0, 0, kWidth - 1, kHeight - 1);
    Print("composite", found[actor]);
    CHECK(found[actor] == visible);
    CellSet expected = Cells(1, { 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11 });
    expected.insert({ 2, 1 }); // the strip, after the line
    CHECK(found[actor] == expected);
  }

  // Quads 4 pixels a side: each point's 6 x 6 square overlaps its neighbours', and a pixel two
  // squares share shows the point drawn last, in VTK's order: each quad's fan (0,1,2) (0,2,3),
  // so a quad's point 0 after its point 1. Only in the last column is a quad the last cell of
  // both: pixel 177 of row 55, between points 449 (x = 176) and 450 (x = 180), shows 449 in
  // OpenGL; drawn in the cell's own order, it would show 450.
  {
    Pair pair(Plane(40, 30), vtkNew<vtkPolyDataMapper>());
    pair.Camera(HeadOn);
    std::size_t count = 0;
    for (const auto& r : { std::array<unsigned, 4>{ 41, 33, 70, 60 }, { 42, 34, 43, 35 },
           { 100, 80, 101, 81 }, { 177, 55, 177, 55 }, { 178, 95, 178, 95 } })
    {
      CHECK(pair.SamePoints("dense plane", r[0], r[1], r[2], r[3], 0, &count));
    }
    const int points = vtkDataObject::FIELD_ASSOCIATION_POINTS;
    CHECK(
      Select(pair.Scanline.Renderer, points, 177, 55, 177, 55)[pair.Actor] == Cells(1, { 449 }));
  }

  // Point selection, against VTK's OpenGL mappers in the same views. The plane head on: its 20
  // points, 40 pixels apart, each a 6 x 6 square of pixels 57-62 for a point at x = 60.
  {
    Pair pair(Plane(), vtkNew<vtkPolyDataMapper>());
    pair.Camera(HeadOn);
    std::size_t count = 0;
    CHECK(pair.SamePoints("plane, whole view", 0, 0, kWidth - 1, kHeight - 1, 0, &count));
    CHECK(count == 20);
    CHECK(pair.SamePoints("plane, one point's square", 56, 50, 62, 60, 0, &count));
    CHECK(count == 1);
    CHECK(pair.SamePoints("plane, four squares' corners", 62, 57, 97, 92, 0, &count));
    CHECK(count == 4);
    const int points = vtkDataObject::FIELD_ASSOCIATION_POINTS;
    CHECK(Select(pair.Scanline.Renderer, points, 63, 58, 96, 91).count(pair.Actor) == 0);
    CHECK(Select(pair.Gpu.Renderer, points, 63, 58, 96, 91).count(pair.GpuActor) == 0);

    // A point-id array is reported instead of the index, past 24 bits too (the high pass).
    vtkSmartPointer<vtkPolyData> tagged = Plane();
    AddIdArray(tagged->GetPointData(), "vtkOriginalPointIds", tagged->GetNumberOfPoints(), 5);
    pair.Mapper->SetInputData(tagged);
    pair.Mapper->SetPointIdArrayName("vtkOriginalPointIds");
    pair.Scanline.Window->Render();
    CellSet tags = Select(pair.Scanline.Renderer, points, 56, 50, 102, 60)[pair.Actor];
    Print("original point ids", tags);
    const vtkIdType base = vtkIdType(1) << 30;
    CHECK(tags == Cells(1, { base + 5 * 6, base + 5 * 7 })); // points 6 and 7 of row 1
    pair.Mapper->SetInputData(Plane());
    pair.Mapper->SetPointIdArrayName(nullptr);

    // A GPU cube in front of the left half hides those points in both.
    for (View* view : { &pair.Scanline, &pair.Gpu })
    {
      AddGpuBox(view->Renderer, 2.1);
      view->Window->Render();
    }
    CHECK(pair.SamePoints("plane behind a cube", 0, 0, kWidth - 1, kHeight - 1, 0, &count));
    CHECK(count == 8);
  }

  // A GPU plane drawn after the plane, 0.0003 behind it: within the 2/65000 of depth range
  // (0.00058 here) points are moved forward, so its points pass against the surface depth and,
  // drawn later, show over the plane's, in OpenGL as here (the point passes write no depth).
  {
    View views[2];
    std::map<vtkProp*, CellSet> found[2];
    std::size_t counts[2][2];
    for (int k = 0; k < 2; ++k)
    {
      vtkNew<vtkScanlinePolyDataMapper> scanline;
      vtkNew<vtkPolyDataMapper> gpu;
      vtkMapper* first = k == 0 ? static_cast<vtkMapper*>(scanline) : gpu;
      first->SetInputDataObject(Plane());
      vtkNew<vtkActor> front;
      front->SetMapper(first);
      vtkNew<vtkPolyDataMapper> behindMapper;
      behindMapper->SetInputData(Plane());
      vtkNew<vtkActor> behind;
      behind->SetMapper(behindMapper);
      behind->SetPosition(0.0, 0.0, -0.0003);
      views[k].Renderer->AddActor(front);
      views[k].Renderer->AddActor(behind);
      views[k].Window->Render();
      found[k] = Select(
        views[k].Renderer, vtkDataObject::FIELD_ASSOCIATION_POINTS, 0, 0, kWidth - 1, kHeight - 1);
      counts[k][0] = found[k][front].size();
      counts[k][1] = found[k][behind].size();
      std::cout << (k == 0 ? "scanline" : "opengl  ")
                << " plane, GPU plane behind: " << counts[k][0] << " and " << counts[k][1]
                << " points\n";
    }
    CHECK(counts[0][0] == counts[1][0] && counts[0][1] == counts[1][1]);
    CHECK(counts[1][0] == 0 && counts[1][1] == 20);
  }

  // A sphere in perspective: points behind the front are hidden but for those a silhouette
  // lets through (their squares reach past it), squares overlap and the last drawn wins a
  // pixel. The same with duplicated vertices (face normals), with back faces culled, with the
  // actor rotated and scaled under a parallel projection, and much denser (about 15 points a
  // pixel), where the last drawn is decided by depths and window positions to their last bits.
  for (int variant = 0; variant < 5; ++variant)
  {
    const char* names[] = { "sphere", "sphere, face normals", "sphere, culled",
      "sphere, parallel, actor matrix", "dense sphere" };
    vtkSmartPointer<vtkPolyData> sphere = Sphere(variant == 4 ? 300 : 24);
    Pair pair(sphere, vtkNew<vtkPolyDataMapper>());
    if (variant == 1)
    {
      pair.Mapper->SetNormalsSource(2);
    }
    for (vtkActor* actor : { pair.Actor.GetPointer(), pair.GpuActor.GetPointer() })
    {
      actor->GetProperty()->SetBackfaceCulling(variant == 2);
      if (variant == 3)
      {
        actor->RotateX(30.0);
        actor->SetScale(1.3, 0.8, 1.0);
      }
    }
    pair.Camera(variant == 3 ? ObliqueParallel : Oblique);
    const std::string name = names[variant];
    // Measured: no difference but for the dense sphere, where 1 pixel of the 2903 its points
    // show goes to another point than in OpenGL (float rounding), which may change the set.
    const std::size_t allowed = variant == 4 ? 2 : 0;
    CHECK(pair.SamePoints((name + ", whole view").c_str(), 0, 0, kWidth - 1, kHeight - 1, allowed));
    CHECK(pair.SamePoints((name + ", a rectangle").c_str(), 80, 60, 110, 85, allowed));
    CHECK(pair.SamePoints((name + ", across the silhouette").c_str(), 40, 30, 75, 70, allowed));
  }

  // Composite input: the plane and a strip below it, against vtkCompositePolyDataMapper2;
  // first with a gap between them, then touching: the strip's top row of points on the
  // plane's bottom row. Where two blocks' points coincide, this mapper shows the later block's
  // (flat index order); VTK draws blocks in an order of its own (grouped by which arrays they
  // have, then by address), which here shows the plane's. Only those points may differ.
  for (const double top : { -0.5, 0.0 })
  {
    vtkNew<vtkMultiBlockDataSet> blocks;
    blocks->SetNumberOfBlocks(2);
    blocks->SetBlock(0, Plane());
    blocks->SetBlock(1, ZigzagStrip(top));
    Pair pair(blocks, vtkNew<vtkCompositePolyDataMapper2>());
    pair.Camera(
      [](vtkCamera* camera)
      {
        HeadOn(camera);
        camera->SetFocalPoint(2.0, 0.75, 0.0); // [0, 4] x [-1.5, 3] at 30 pixels a unit
        camera->SetPosition(2.0, 0.75, 10.0);
        camera->SetParallelScale(kHeight / 2.0 / 30.0);
      });
    const int field = vtkDataObject::FIELD_ASSOCIATION_POINTS;
    const CellSet scanline =
      Select(pair.Scanline.Renderer, field, 0, 0, kWidth - 1, kHeight - 1)[pair.Actor];
    const CellSet gpu =
      Select(pair.Gpu.Renderer, field, 0, 0, kWidth - 1, kHeight - 1)[pair.GpuActor];
    Print("composite", scanline);
    CHECK(scanline.size() == (top < 0.0 ? 30u : 25u));
    CellSet shared; // the plane's bottom row (points 0-4), the strip's top (odd points)
    for (vtkIdType k = 0; top == 0.0 && k < 5; ++k)
    {
      shared.insert({ 1u, k });
      shared.insert({ 2u, 2 * k + 1 });
    }
    CHECK(Minus(scanline, shared) == Minus(gpu, shared));
    CHECK(Minus(scanline, gpu).size() == (top < 0.0 ? 0u : 5u));
    if (top == 0.0)
    {
      CHECK(Minus(shared, scanline) == Cells(1, { 0, 1, 2, 3, 4 })); // the strip's shown
    }
  }
  return coretest::Finish();
}
