// The numerical stability suite at the VTK level (issue 7): bad input to vtkScanlineShade,
// vtkScanlinePolyDataMapper and vtkBoundaryAwareNormals (each reports with vtkErrorMacro and
// gives an empty output, or -- where documented -- a defined, finite result), and scenes far from
// the origin through the VTK classes. One CTest test per case: `TestExtremeFilters <Case>`.
// Cases already covered by Testing/Cxx (NaN/Inf points, a missing point, short normals, 0 x 10,
// 20000 x 20000, a light of intensity -1 into vtkScanlineShade; NaN points and bad ids into
// vtkBoundaryAwareNormals) are not repeated.
#include "vtkBoundaryAwareNormals.h"
#include "vtkScanlinePolyDataMapper.h"
#include "vtkScanlineShade.h"

#include "CoreTest.h"

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkExecutive.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkLight.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkOutputWindow.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkTexturedSphereSource.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <string>

namespace
{
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

void Figure(const std::string& name, double value)
{
  std::printf("FIGURE %s = %.9g\n", name.c_str(), value);
}

// Counts the ErrorEvents of an object (and of the executive, which reports wrong input types).
struct ErrorCounter
{
  int Errors = 0;
  vtkNew<vtkCallbackCommand> Command;
  explicit ErrorCounter(vtkObject* object)
  {
    this->Command->SetClientData(this);
    this->Command->SetCallback(
      [](vtkObject*, unsigned long, void* self, void* text)
      {
        ++static_cast<ErrorCounter*>(self)->Errors;
        std::cout << "  (reported: " << (text ? static_cast<const char*>(text) : "") << ")\n";
      });
    object->AddObserver(vtkCommand::ErrorEvent, this->Command);
    if (auto* algorithm = vtkAlgorithm::SafeDownCast(object))
      algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this->Command);
  }
};

vtkSmartPointer<vtkPolyData> Sphere(int resolution = 16, double radius = 0.5)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution);
  sphere->SetRadius(radius);
  sphere->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  sphere->Update();
  vtkSmartPointer<vtkPolyData> copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(sphere->GetOutput());
  return copy;
}

void Configure(vtkScanlineShade* shade)
{
  shade->SetImageSize(48, 40);
  shade->SetAmbient(0.1);
  shade->SetDiffuse(0.7);
  shade->SetSpecular(0.3);
  shade->SetSpecularPower(30.0);
}

// A rendered image (not an empty one) with no NaN: Intensity finite; Depth finite or +inf.
bool ImageFinite(vtkImageData* image)
{
  if (image->GetNumberOfPoints() == 0)
    return false;
  for (const char* name : { "Intensity", "Depth" })
  {
    vtkDataArray* a = image->GetPointData()->GetArray(name);
    if (!a)
      return false;
    for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
    {
      const double v = a->GetTuple1(i);
      if (std::isnan(v) || (std::string(name) == "Intensity" && !std::isfinite(v)) || v == -kInf)
        return false;
    }
  }
  return true;
}

vtkIdType Covered(vtkImageData* image)
{
  auto* mask = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetArray("Mask"));
  vtkIdType n = 0;
  for (vtkIdType i = 0; mask && i < mask->GetNumberOfTuples(); ++i)
    n += mask->GetValue(i);
  return n;
}

// Runs a configured shade on input; expects exactly one error and an empty image.
bool ShadeRejects(vtkDataObject* input, const std::string& what,
  const std::function<void(vtkScanlineShade*)>& configure = nullptr)
{
  vtkNew<vtkScanlineShade> shade;
  Configure(shade);
  if (configure)
    configure(shade);
  ErrorCounter counter(shade);
  shade->SetInputData(input);
  shade->Update();
  vtkImageData* out = shade->GetOutput();
  const bool rejected = counter.Errors >= 1 && out && out->GetNumberOfPoints() == 0;
  std::cout << what << ": " << counter.Errors << " error(s), "
            << (out ? out->GetNumberOfPoints() : -1) << " output points\n";
  if (!rejected)
  {
    std::cerr << "not rejected: " << what << "\n";
    ++coretest::Failures();
  }
  return rejected;
}

// ---------------------------------------------------------------------------------------------
void ShadeBadInput()
{
  // Normals of the wrong type (2 or 4 components) cannot reach the filter: vtkPointData refuses
  // them as the Normals attribute (a VTK warning), so the mesh has no normals and averaged ones
  // are used. Asserted here so that a change in VTK's behaviour shows.
  for (int components : { 2, 4 })
  {
    vtkSmartPointer<vtkPolyData> mesh = Sphere();
    vtkNew<vtkFloatArray> normals;
    normals->SetName("Normals");
    normals->SetNumberOfComponents(components);
    normals->SetNumberOfTuples(mesh->GetNumberOfPoints());
    normals->Fill(0.5);
    mesh->GetPointData()->SetNormals(nullptr);
    mesh->GetPointData()->SetNormals(normals);
    CHECK(mesh->GetPointData()->GetNormals() == nullptr);
    vtkNew<vtkScanlineShade> shade;
    Configure(shade);
    ErrorCounter counter(shade);
    shade->SetInputData(mesh);
    shade->Update();
    CHECK(counter.Errors == 0 && Covered(shade->GetOutput()) > 0);
    CHECK(ImageFinite(shade->GetOutput()));
  }
  {
    vtkSmartPointer<vtkPolyData> mesh = Sphere();
    mesh->GetPointData()->GetNormals()->InsertNextTuple3(0, 0, 1);
    ShadeRejects(mesh, "normals with one tuple too many");
  }
  // Normals as integers (a type VTK converts): accepted, finite.
  {
    vtkSmartPointer<vtkPolyData> mesh = Sphere();
    vtkNew<vtkIntArray> normals;
    normals->SetName("Normals");
    normals->SetNumberOfComponents(3);
    normals->SetNumberOfTuples(mesh->GetNumberOfPoints());
    for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
      normals->SetTuple3(i, 0, 0, 1);
    mesh->GetPointData()->SetNormals(normals);
    vtkNew<vtkScanlineShade> shade;
    Configure(shade);
    ErrorCounter counter(shade);
    shade->SetInputData(mesh);
    shade->Update();
    CHECK(counter.Errors == 0 && Covered(shade->GetOutput()) > 0);
    CHECK(ImageFinite(shade->GetOutput()));
  }
  // NaN and infinite normal values: not an error (normals are directions, a non-finite one is
  // treated as zero: the facet normal takes over); the image stays finite.
  {
    vtkSmartPointer<vtkPolyData> mesh = Sphere();
    vtkDataArray* normals = mesh->GetPointData()->GetNormals();
    for (vtkIdType i = 0; i < normals->GetNumberOfTuples(); i += 3)
      normals->SetTuple3(i, kNaN, i % 2 ? kInf : 0.0, 1.0);
    for (int mode : { VTK_GOURAUD, VTK_PHONG })
    {
      vtkNew<vtkScanlineShade> shade;
      Configure(shade);
      shade->SetShadingMode(mode);
      shade->SetInputData(mesh);
      shade->Update();
      CHECK(Covered(shade->GetOutput()) > 0);
      CHECK(ImageFinite(shade->GetOutput()));
    }
  }
  // Cells referencing missing points: negative ids, in a strip, in a polygon of five.
  auto square = []()
  {
    vtkNew<vtkPoints> points;
    points->InsertNextPoint(0, 0, 0);
    points->InsertNextPoint(1, 0, 0);
    points->InsertNextPoint(1, 1, 0);
    points->InsertNextPoint(0, 1, 0);
    vtkSmartPointer<vtkPolyData> mesh = vtkSmartPointer<vtkPolyData>::New();
    mesh->SetPoints(points);
    return mesh;
  };
  {
    vtkSmartPointer<vtkPolyData> mesh = square();
    vtkNew<vtkCellArray> polys;
    const vtkIdType ids[3] = { 0, -1, 2 };
    polys->InsertNextCell(3, ids);
    mesh->SetPolys(polys);
    ShadeRejects(mesh, "a negative point id");
  }
  {
    vtkSmartPointer<vtkPolyData> mesh = square();
    vtkNew<vtkCellArray> strips;
    const vtkIdType ids[5] = { 0, 1, 3, 2, 9 };
    strips->InsertNextCell(5, ids);
    mesh->SetStrips(strips);
    ShadeRejects(mesh, "a strip referencing a missing point");
  }
  {
    vtkSmartPointer<vtkPolyData> mesh = square();
    vtkNew<vtkCellArray> polys;
    const vtkIdType ids[5] = { 0, 1, 2, 3, 4 };
    polys->InsertNextCell(5, ids);
    mesh->SetPolys(polys);
    ShadeRejects(mesh, "a pentagon referencing a missing point");
  }
  // Infinite coordinate in a composite's second block.
  {
    vtkNew<vtkMultiBlockDataSet> blocks;
    blocks->SetBlock(0, Sphere());
    vtkSmartPointer<vtkPolyData> bad = Sphere();
    bad->GetPoints()->SetPoint(5, 0.0, 0.0, -kInf);
    blocks->SetBlock(1, bad);
    ShadeRejects(blocks, "an infinite coordinate in a composite's second block");
  }
}

// A non-polydata input: vtkImageData and vtkUnstructuredGrid directly, and inside a composite.
void ShadeNonPolyData()
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(4, 4, 1);
  image->AllocateScalars(VTK_FLOAT, 1);
  ShadeRejects(image, "a vtkImageData input");
  vtkNew<vtkUnstructuredGrid> grid;
  ShadeRejects(grid, "a vtkUnstructuredGrid input");

  // Inside a multiblock a non-polydata leaf is skipped (documented here: the polydata leaves are
  // rendered, no error).
  vtkNew<vtkMultiBlockDataSet> blocks;
  blocks->SetBlock(0, image);
  blocks->SetBlock(1, Sphere());
  vtkNew<vtkScanlineShade> shade;
  Configure(shade);
  ErrorCounter counter(shade);
  shade->SetInputData(blocks);
  shade->Update();
  Figure("ShadeNonPolyData.multiblock_with_image_leaf.errors", counter.Errors);
  Figure(
    "ShadeNonPolyData.multiblock_with_image_leaf.covered", double(Covered(shade->GetOutput())));
  CHECK(counter.Errors == 0 && Covered(shade->GetOutput()) > 0);
}

// Empty polydata: by design a background image without error (README: "Empty polydata renders
// as background"); likewise points without cells, and only lines and vertices.
void ShadeEmpty()
{
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkPolyData> pointsOnly;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  pointsOnly->SetPoints(points);
  vtkNew<vtkPolyData> lines;
  lines->SetPoints(points);
  vtkNew<vtkCellArray> cells;
  const vtkIdType ids[2] = { 0, 1 };
  cells->InsertNextCell(2, ids);
  lines->SetLines(cells);
  vtkNew<vtkMultiBlockDataSet> emptyBlocks;
  const std::pair<vtkDataObject*, const char*> inputs[] = { { empty, "empty" },
    { pointsOnly, "points_only" }, { lines, "lines_only" }, { emptyBlocks, "empty_multiblock" } };
  for (const auto& [input, name] : inputs)
  {
    vtkNew<vtkScanlineShade> shade;
    Configure(shade);
    shade->SetBackground(0.25);
    ErrorCounter counter(shade);
    shade->SetInputData(input);
    shade->Update();
    vtkImageData* out = shade->GetOutput();
    CHECK(counter.Errors == 0);
    CHECK(out->GetNumberOfPoints() == 48 * 40);
    CHECK(Covered(out) == 0);
    CHECK(ImageFinite(out));
    vtkDataArray* intensity = out->GetPointData()->GetArray("Intensity");
    CHECK(intensity && intensity->GetRange()[0] == 0.25f && intensity->GetRange()[1] == 0.25f);
    std::cout << name << ": background image, no error\n";
  }
}

// Image sizes, lights, materials and cameras that make no sense.
void ShadeBadParameters()
{
  vtkSmartPointer<vtkPolyData> mesh = Sphere();
  for (const auto& size : { std::pair<int, int>{ 10, 0 }, { -5, 10 }, { 16385, 16384 },
         { 1 << 30, 1 << 30 }, { std::numeric_limits<int>::max(), 2 } })
  {
    ShadeRejects(mesh,
      "an image of " + std::to_string(size.first) + " x " + std::to_string(size.second),
      [&](vtkScanlineShade* s) { s->SetImageSize(size.first, size.second); });
  }
  // Lights: NaN intensity, a negative colour, a NaN position, a negative attenuation value.
  const std::pair<std::function<void(vtkLight*)>, const char*> lights[] = {
    { [](vtkLight* l) { l->SetIntensity(kNaN); }, "a light of NaN intensity" },
    { [](vtkLight* l) { l->SetDiffuseColor(-1.0, -1.0, -1.0); }, "a light of negative colour" },
    { [](vtkLight* l) { l->SetPosition(kNaN, 0.0, 1.0); }, "a light at a NaN position" },
    { [](vtkLight* l)
      {
        l->PositionalOn();
        l->SetAttenuationValues(1.0, -0.5, 0.0);
      },
      "negative attenuation" },
  };
  for (const auto& [set, what] : lights)
  {
    ShadeRejects(mesh, what,
      [&](vtkScanlineShade* s)
      {
        vtkNew<vtkLight> light;
        light->SetPosition(1, 2, 3);
        set(light);
        s->AddLight(light);
      });
  }
  // NaN material and background values: vtkSetClampMacro lets NaN through (NaN compares false).
  // Whatever the filter does with them, no NaN may reach the image: rejected, or finite.
  const std::pair<std::function<void(vtkScanlineShade*)>, const char*> materials[] = {
    { [](vtkScanlineShade* s) { s->SetSpecularPower(kNaN); }, "SpecularPower_NaN" },
    { [](vtkScanlineShade* s) { s->SetAmbient(kNaN); }, "Ambient_NaN" },
    { [](vtkScanlineShade* s) { s->SetDiffuse(kNaN); }, "Diffuse_NaN" },
    { [](vtkScanlineShade* s) { s->SetSpecular(kNaN); }, "Specular_NaN" },
    { [](vtkScanlineShade* s) { s->SetAttenuationK(kNaN); }, "AttenuationK_NaN" },
    { [](vtkScanlineShade* s) { s->SetBackground(kNaN); }, "Background_NaN" },
    { [](vtkScanlineShade* s) { s->SetSpecularPower(kInf); }, "SpecularPower_Inf" },
    { [](vtkScanlineShade* s) { s->SetAmbient(kInf); }, "Ambient_Inf" },
  };
  for (const auto& [set, what] : materials)
  {
    vtkNew<vtkScanlineShade> shade;
    Configure(shade);
    vtkNew<vtkLight> light;
    light->PositionalOn();
    light->SetPosition(1, 2, 3);
    light->SetConeAngle(180);
    shade->AddLight(light);
    shade->SetAttenuationMode(vtkScanlineShade::ATTENUATION_LECTURE);
    set(shade);
    ErrorCounter counter(shade);
    shade->SetInputData(mesh);
    shade->Update();
    vtkImageData* out = shade->GetOutput();
    const bool rejected = counter.Errors >= 1 && out->GetNumberOfPoints() == 0;
    const bool finite = ImageFinite(out);
    Figure(std::string("ShadeBadParameters.") + what + ".rejected", rejected);
    Figure(std::string("ShadeBadParameters.") + what + ".image_finite", finite);
    CHECK(rejected || (counter.Errors == 0 && finite));
  }
  // Cameras: NaN position, position = focal point, view up along the view direction, a zero
  // view angle. No NaN may reach the image.
  const std::pair<std::function<void(vtkCamera*)>, const char*> cameras[] = {
    { [](vtkCamera* c) { c->SetPosition(kNaN, 0, 3); }, "camera_NaN_position" },
    { [](vtkCamera* c) { c->SetViewUp(0, 0, 1); }, "camera_view_up_along_view" },
    { [](vtkCamera* c) { c->SetViewAngle(0.0); }, "camera_zero_view_angle" },
    { [](vtkCamera* c) { c->SetClippingRange(0.0, 0.0); }, "camera_zero_clipping_range" },
    { [](vtkCamera* c) { c->SetClippingRange(5.0, 1.0); }, "camera_inverted_clipping_range" },
  };
  for (const auto& [set, what] : cameras)
  {
    vtkNew<vtkScanlineShade> shade;
    Configure(shade);
    vtkNew<vtkCamera> camera;
    camera->SetPosition(0, 0, 3);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetClippingRange(1, 10);
    set(camera);
    shade->SetCamera(camera);
    ErrorCounter counter(shade);
    shade->SetInputData(mesh);
    shade->Update();
    vtkImageData* out = shade->GetOutput();
    const bool rejected = counter.Errors >= 1 && out->GetNumberOfPoints() == 0;
    const bool finite = ImageFinite(out);
    Figure(std::string("ShadeBadParameters.") + what + ".rejected", rejected);
    Figure(std::string("ShadeBadParameters.") + what + ".image_finite", finite);
    Figure(std::string("ShadeBadParameters.") + what + ".covered", double(Covered(out)));
    CHECK(rejected || (counter.Errors == 0 && finite));
  }
}

// ---------------------------------------------------------------------------------------------
// The mapper's RenderImage: an error and an empty image for bad input, no crash without input.
void MapperBadInput()
{
  auto render =
    [](vtkDataObject* input, const std::function<void(vtkActor*, vtkRenderer*)>& set, int& errors)
  {
    vtkNew<vtkScanlinePolyDataMapper> mapper;
    mapper->SetImageSize(40, 30);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    vtkNew<vtkRenderer> renderer;
    renderer->AddActor(actor);
    renderer->ResetCamera(-1, 1, -1, 1, -1, 1);
    if (set)
      set(actor, renderer);
    if (input)
      mapper->SetInputDataObject(input);
    ErrorCounter counter(mapper);
    vtkImageData* image = mapper->RenderImage(renderer, actor);
    errors = counter.Errors;
    return vtkSmartPointer<vtkImageData>(image);
  };
  int errors = 0;
  {
    vtkSmartPointer<vtkPolyData> nan = Sphere();
    nan->GetPoints()->SetPoint(2, kNaN, 0, 0);
    auto image = render(nan, nullptr, errors);
    CHECK(errors >= 1 && (!image || image->GetNumberOfPoints() == 0));
  }
  {
    vtkSmartPointer<vtkPolyData> shortNormals = Sphere();
    shortNormals->GetPointData()->GetNormals()->SetNumberOfTuples(3);
    auto image = render(shortNormals, nullptr, errors);
    CHECK(errors >= 1 && (!image || image->GetNumberOfPoints() == 0));
  }
  {
    auto image = render(nullptr, nullptr, errors);
    CHECK(errors >= 1 && (!image || image->GetNumberOfPoints() == 0));
  }
  {
    auto image = render(
      Sphere(),
      [](vtkActor*, vtkRenderer* r)
      {
        vtkNew<vtkLight> light;
        light->SetIntensity(-2.0);
        r->AddLight(light);
      },
      errors);
    CHECK(errors >= 1 && (!image || image->GetNumberOfPoints() == 0));
  }
  {
    // An actor matrix with a NaN: no NaN may reach the image.
    auto image = render(
      Sphere(), [](vtkActor* a, vtkRenderer*) { a->SetPosition(kNaN, 0, 0); }, errors);
    const bool rejected = errors >= 1 && (!image || image->GetNumberOfPoints() == 0);
    Figure("MapperBadInput.nan_actor_position.rejected", rejected);
    CHECK(rejected || (errors == 0 && image && ImageFinite(image)));
  }
  {
    // A property with a NaN specular power (vtkProperty's clamp lets NaN through).
    auto image = render(
      Sphere(),
      [](vtkActor* a, vtkRenderer*)
      {
        a->GetProperty()->SetInterpolationToPhong();
        a->GetProperty()->SetSpecular(0.5);
        a->GetProperty()->SetSpecularPower(kNaN);
      },
      errors);
    const bool rejected = errors >= 1 && (!image || image->GetNumberOfPoints() == 0);
    Figure("MapperBadInput.nan_specular_power.rejected", rejected);
    CHECK(rejected || (errors == 0 && image && ImageFinite(image)));
  }
  // A non-finite BumpScale with a bump map: rejected in every mode, as vtkScanlineShade does
  // (flat and Phong shading once took it silently as 0).
  for (int mode : { VTK_FLAT, VTK_GOURAUD, VTK_PHONG })
  {
    vtkNew<vtkTexturedSphereSource> sphere;
    sphere->Update();
    vtkNew<vtkImageData> heights;
    heights->SetDimensions(8, 8, 1);
    heights->AllocateScalars(VTK_FLOAT, 1);
    for (int i = 0; i < 64; ++i)
      heights->GetPointData()->GetScalars()->SetComponent(i, 0, 0.1 * (i % 8));
    vtkNew<vtkScanlinePolyDataMapper> mapper;
    mapper->SetImageSize(40, 30);
    mapper->SetInputData(sphere->GetOutput());
    mapper->SetBumpMap(heights);
    mapper->SetBumpScale(kNaN);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetInterpolation(mode);
    vtkNew<vtkRenderer> renderer;
    renderer->AddActor(actor);
    renderer->ResetCamera(-1, 1, -1, 1, -1, 1);
    ErrorCounter counter(mapper);
    vtkImageData* image = mapper->RenderImage(renderer, actor);
    const bool rejected = counter.Errors >= 1 && (!image || image->GetNumberOfPoints() == 0);
    Figure("MapperBadInput.nan_bump_scale_mode_" + std::to_string(mode) + ".rejected", rejected);
    CHECK(rejected);
  }
  {
    vtkNew<vtkScanlinePolyDataMapper> mapper;
    mapper->SetImageSize(0, 30);
    mapper->SetInputData(Sphere());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    vtkNew<vtkRenderer> renderer;
    renderer->AddActor(actor);
    renderer->ResetCamera(-1, 1, -1, 1, -1, 1);
    ErrorCounter counter(mapper);
    vtkImageData* image = mapper->RenderImage(renderer, actor);
    CHECK(counter.Errors >= 1 && (!image || image->GetNumberOfPoints() == 0));
  }
}

// ---------------------------------------------------------------------------------------------
vtkSmartPointer<vtkPolyData> RunNormals(vtkDataObject* input, int& errors,
  const std::function<void(vtkBoundaryAwareNormals*)>& configure = nullptr)
{
  vtkNew<vtkBoundaryAwareNormals> filter;
  if (configure)
    configure(filter);
  ErrorCounter counter(filter);
  filter->SetInputData(input);
  filter->Update();
  errors = counter.Errors;
  vtkSmartPointer<vtkPolyData> out = vtkSmartPointer<vtkPolyData>::New();
  if (filter->GetOutput())
    out->ShallowCopy(filter->GetOutput());
  return out;
}

// Output normals finite and of unit length or exactly zero.
std::size_t BadNormals(vtkPolyData* out)
{
  vtkDataArray* n = out->GetPointData()->GetNormals();
  if (!n)
    n = out->GetPointData()->GetArray("Normals");
  if (!n)
    return out->GetNumberOfPoints() ? 1 : 0;
  std::size_t bad = 0;
  for (vtkIdType i = 0; i < n->GetNumberOfTuples(); ++i)
  {
    double v[3];
    n->GetTuple(i, v);
    const double length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    bad += !(std::isfinite(length) && (length == 0.0 || std::abs(length - 1.0) < 1e-5));
  }
  return bad;
}

void NormalsBadInput()
{
  int errors = 0;
  // A non-polydata input: the pipeline refuses it with an error; nothing crashes.
  {
    vtkNew<vtkImageData> image;
    image->SetDimensions(3, 3, 1);
    auto out = RunNormals(image, errors);
    std::cout << "vtkImageData into vtkBoundaryAwareNormals: " << errors << " error(s)\n";
    CHECK(errors >= 1 && out->GetNumberOfPoints() == 0);
  }
  // Input normals of the wrong length or type: they are not used (the filter computes its own);
  // a point array shorter than the points must not be read out of bounds (ASan checks).
  {
    vtkSmartPointer<vtkPolyData> mesh = Sphere();
    mesh->GetPointData()->GetNormals()->SetNumberOfTuples(4);
    auto out = RunNormals(mesh, errors);
    Figure("NormalsBadInput.short_input_normals.errors", errors);
    Figure("NormalsBadInput.short_input_normals.output_points", double(out->GetNumberOfPoints()));
    CHECK(errors >= 1 ? out->GetNumberOfPoints() == 0 : BadNormals(out) == 0);
  }
  {
    vtkSmartPointer<vtkPolyData> mesh = Sphere();
    vtkNew<vtkFloatArray> normals;
    normals->SetNumberOfComponents(2);
    normals->SetNumberOfTuples(mesh->GetNumberOfPoints());
    normals->Fill(1.0);
    normals->SetName("Normals");
    mesh->GetPointData()->SetNormals(normals);
    auto out = RunNormals(mesh, errors);
    Figure("NormalsBadInput.two_component_input_normals.errors", errors);
    CHECK(errors >= 1 ? out->GetNumberOfPoints() == 0 : BadNormals(out) == 0);
  }
  {
    vtkSmartPointer<vtkPolyData> mesh = Sphere();
    vtkNew<vtkDoubleArray> scalars;
    scalars->SetName("Short");
    scalars->SetNumberOfTuples(mesh->GetNumberOfPoints() / 2);
    scalars->Fill(1.0);
    mesh->GetPointData()->AddArray(scalars);
    auto out = RunNormals(mesh, errors);
    Figure("NormalsBadInput.short_point_array.errors", errors);
    Figure("NormalsBadInput.short_point_array.output_points", double(out->GetNumberOfPoints()));
    // A point array shorter than the points is corrupt input: an error and an empty output
    // (today the filter copies it and VTK's array reports "Source array too small").
    CHECK(errors >= 1 && out->GetNumberOfPoints() == 0);
  }
  {
    vtkSmartPointer<vtkPolyData> mesh = Sphere();
    vtkNew<vtkIntArray> labels;
    labels->SetName("Region");
    labels->SetNumberOfTuples(3); // far fewer than cells
    labels->Fill(1);
    mesh->GetCellData()->AddArray(labels);
    auto out =
      RunNormals(mesh, errors, [](vtkBoundaryAwareNormals* f) { f->SetRegionArrayName("Region"); });
    Figure("NormalsBadInput.short_region_array.errors", errors);
    Figure("NormalsBadInput.short_region_array.output_points", double(out->GetNumberOfPoints()));
    // Labels are read per cell: a short region array would be read out of bounds. Expected: an
    // error and an empty output.
    CHECK(errors >= 1 && out->GetNumberOfPoints() == 0);
  }
  // A region array with NaN labels (a float array): no crash, finite normals.
  {
    vtkSmartPointer<vtkPolyData> mesh = Sphere();
    vtkNew<vtkFloatArray> labels;
    labels->SetName("Region");
    labels->SetNumberOfTuples(mesh->GetNumberOfCells());
    for (vtkIdType i = 0; i < labels->GetNumberOfTuples(); ++i)
      labels->SetValue(i, i % 3 ? float(kNaN) : 1e30f);
    mesh->GetCellData()->AddArray(labels);
    auto out =
      RunNormals(mesh, errors, [](vtkBoundaryAwareNormals* f) { f->SetRegionArrayName("Region"); });
    Figure("NormalsBadInput.nan_region_labels.errors", errors);
    CHECK(errors >= 1 ? out->GetNumberOfPoints() == 0 : BadNormals(out) == 0);
  }
  // A strip referencing a missing point.
  {
    vtkSmartPointer<vtkPolyData> mesh = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> points;
    for (int k = 0; k < 4; ++k)
      points->InsertNextPoint(k % 2, k / 2, 0);
    mesh->SetPoints(points);
    vtkNew<vtkCellArray> strips;
    const vtkIdType ids[5] = { 0, 1, 2, 3, 4 };
    strips->InsertNextCell(5, ids);
    mesh->SetStrips(strips);
    auto out = RunNormals(mesh, errors);
    CHECK(errors >= 1 && out->GetNumberOfPoints() == 0);
  }
}

// Geometry at the edge of double: huge and tiny coordinates, slivers of aspect 1e12.
void NormalsExtremeGeometry()
{
  for (double scale : { 1e-300, 1e-160, 1e-30, 1e30, 1e160, 1e300 })
  {
    vtkSmartPointer<vtkPolyData> mesh = Sphere(12);
    vtkPoints* points = mesh->GetPoints();
    for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
    {
      double p[3];
      points->GetPoint(i, p);
      points->SetPoint(i, p[0] * scale, p[1] * scale, p[2] * scale);
    }
    mesh->GetPointData()->SetNormals(nullptr);
    for (int weighting : { 0, 1, 2 })
    {
      int errors = 0;
      auto out = RunNormals(mesh, errors,
        [&](vtkBoundaryAwareNormals* f)
        {
          f->SetWeighting(weighting);
          f->ComputeCellNormalsOn();
        });
      const std::size_t bad = BadNormals(out);
      char name[96];
      std::snprintf(name, sizeof name, "NormalsExtremeGeometry.scale=%g.weighting=%d.bad_normals",
        scale, weighting);
      Figure(name, double(bad));
      CHECK(errors == 0);
      CHECK(bad == 0);
      // Cell normals too.
      vtkDataArray* cn = out->GetCellData()->GetArray("Normals");
      std::size_t badCells = 0;
      for (vtkIdType i = 0; cn && i < cn->GetNumberOfTuples(); ++i)
      {
        double v[3];
        cn->GetTuple(i, v);
        badCells += !(std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]));
      }
      CHECK(badCells == 0);
    }
  }
  // Slivers of aspect 1e6 and 1e12 and a needle: finite, unit normals.
  for (double aspect : { 1e6, 1e12, 1e300 })
  {
    vtkNew<vtkPolyData> mesh;
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->InsertNextPoint(0, 0, 0);
    points->InsertNextPoint(1, 0, 0);
    points->InsertNextPoint(0.5, 1.0 / aspect, 0);
    points->InsertNextPoint(0.5, -1.0 / aspect, 1.0 / aspect);
    mesh->SetPoints(points);
    vtkNew<vtkCellArray> polys;
    const vtkIdType a[3] = { 0, 1, 2 }, b[3] = { 1, 0, 3 };
    polys->InsertNextCell(3, a);
    polys->InsertNextCell(3, b);
    mesh->SetPolys(polys);
    for (int weighting : { 0, 1, 2 })
    {
      int errors = 0;
      auto out =
        RunNormals(mesh, errors, [&](vtkBoundaryAwareNormals* f) { f->SetWeighting(weighting); });
      CHECK(errors == 0);
      CHECK(BadNormals(out) == 0);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Far from the origin through the VTK classes.
vtkSmartPointer<vtkImageData> ShadeAt(const double shift[3], bool doublePoints, int mode)
{
  vtkSmartPointer<vtkPolyData> mesh = Sphere(48, 1.0);
  vtkNew<vtkPoints> points;
  points->SetDataType(doublePoints ? VTK_DOUBLE : VTK_FLOAT);
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    points->InsertNextPoint(p[0] + shift[0], p[1] + shift[1], p[2] + shift[2]);
  }
  mesh->SetPoints(points);
  vtkNew<vtkScanlineShade> shade;
  Configure(shade);
  shade->SetImageSize(192, 192);
  shade->SetShadingMode(mode);
  vtkNew<vtkCamera> camera;
  camera->SetPosition(0.3 + shift[0], 0.5 + shift[1], 4.0 + shift[2]);
  camera->SetFocalPoint(shift[0], shift[1], shift[2]);
  camera->SetClippingRange(1.0, 10.0);
  shade->SetCamera(camera);
  vtkNew<vtkLight> light;
  light->PositionalOn();
  light->SetConeAngle(180);
  light->SetPosition(2.0 + shift[0], 3.0 + shift[1], 4.0 + shift[2]);
  light->SetAttenuationValues(1.0, 1.0, 0.0);
  shade->AddLight(light);
  shade->SetInputData(mesh);
  shade->Update();
  vtkSmartPointer<vtkImageData> out = vtkSmartPointer<vtkImageData>::New();
  out->DeepCopy(shade->GetOutput());
  return out;
}

struct Difference
{
  double Intensity = 0.0;
  double Depth = 0.0;
  vtkIdType Coverage = 0;
  vtkIdType Covered = 0;
};

Difference Compare(vtkImageData* a, vtkImageData* b)
{
  Difference d;
  vtkDataArray* ia = a->GetPointData()->GetArray("Intensity");
  vtkDataArray* ib = b->GetPointData()->GetArray("Intensity");
  vtkDataArray* da = a->GetPointData()->GetArray("Depth");
  vtkDataArray* db = b->GetPointData()->GetArray("Depth");
  vtkDataArray* ma = a->GetPointData()->GetArray("Mask");
  vtkDataArray* mb = b->GetPointData()->GetArray("Mask");
  if (!ia || !ib || ia->GetNumberOfTuples() != ib->GetNumberOfTuples())
  {
    d.Coverage = -1;
    return d;
  }
  for (vtkIdType i = 0; i < ia->GetNumberOfTuples(); ++i)
  {
    const bool ca = ma->GetTuple1(i) != 0, cb = mb->GetTuple1(i) != 0;
    d.Covered += ca;
    if (ca != cb)
      ++d.Coverage;
    else if (ca)
    {
      d.Intensity = std::max(d.Intensity, std::abs(ia->GetTuple1(i) - ib->GetTuple1(i)));
      d.Depth = std::max(d.Depth, std::abs(da->GetTuple1(i) - db->GetTuple1(i)) / da->GetTuple1(i));
    }
  }
  return d;
}

// Double-precision points 1e6 and 1e9 away (object, camera and light together): stated bound
// per pixel: intensity within 1e-3, depth within 1e-4 relative, coverage changes at most 0.05%.
void FarFromOriginDouble()
{
  const double origin[3] = { 0, 0, 0 };
  for (int mode : { VTK_FLAT, VTK_GOURAUD, VTK_PHONG })
  {
    auto reference = ShadeAt(origin, true, mode);
    CHECK(ImageFinite(reference));
    for (double distance : { 1e6, 1e9 })
    {
      const double shift[3] = { distance, -0.7 * distance, 0.3 * distance };
      auto image = ShadeAt(shift, true, mode);
      CHECK(ImageFinite(image));
      const Difference d = Compare(reference, image);
      const std::string name = "FarFromOriginDouble.mode=" + std::to_string(mode) + ".d=1e" +
        std::to_string(int(std::log10(distance)));
      Figure(name + ".max_intensity_difference", d.Intensity);
      Figure(name + ".max_relative_depth_difference", d.Depth);
      Figure(name + ".coverage_changes", double(d.Coverage));
      CHECK(d.Coverage >= 0 && d.Coverage <= 5e-4 * d.Covered);
      CHECK(d.Intensity <= 1e-3);
      CHECK(d.Depth <= 1e-4);
    }
  }
}

// Float points near the origin, the actor 1e6 away (vtkActor::SetPosition), camera and light
// with it: the mapper's double model matrix keeps the image. Same bounds.
void ActorFarFromOrigin()
{
  auto render = [](double distance, int interpolation)
  {
    vtkNew<vtkSphereSource> sphere; // float points
    sphere->SetThetaResolution(48);
    sphere->SetPhiResolution(48);
    sphere->SetRadius(1.0);
    vtkNew<vtkScanlinePolyDataMapper> mapper;
    mapper->SetInputConnection(sphere->GetOutputPort());
    mapper->SetImageSize(192, 192);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    const double shift[3] = { distance, -0.7 * distance, 0.3 * distance };
    actor->SetPosition(shift[0], shift[1], shift[2]);
    actor->GetProperty()->SetInterpolation(interpolation);
    actor->GetProperty()->SetSpecular(0.3);
    actor->GetProperty()->SetSpecularPower(30);
    vtkNew<vtkRenderer> renderer;
    renderer->AddActor(actor);
    renderer->GetActiveCamera()->SetPosition(0.3 + shift[0], 0.5 + shift[1], 4.0 + shift[2]);
    renderer->GetActiveCamera()->SetFocalPoint(shift);
    renderer->GetActiveCamera()->SetClippingRange(1.0, 10.0);
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    light->PositionalOn();
    light->SetConeAngle(180);
    light->SetPosition(2.0 + shift[0], 3.0 + shift[1], 4.0 + shift[2]);
    light->SetFocalPoint(shift);
    renderer->AddLight(light);
    vtkSmartPointer<vtkImageData> out = vtkSmartPointer<vtkImageData>::New();
    vtkImageData* image = mapper->RenderImage(renderer, actor);
    if (image)
      out->DeepCopy(image);
    return out;
  };
  for (int interpolation : { VTK_FLAT, VTK_GOURAUD, VTK_PHONG })
  {
    auto reference = render(0.0, interpolation);
    CHECK(reference->GetNumberOfPoints() == 192 * 192 && ImageFinite(reference));
    for (double distance : { 1e6, 1e9 })
    {
      auto image = render(distance, interpolation);
      CHECK(ImageFinite(image));
      const Difference d = Compare(reference, image);
      const std::string name = "ActorFarFromOrigin.mode=" + std::to_string(interpolation) +
        ".d=1e" + std::to_string(int(std::log10(distance)));
      Figure(name + ".max_intensity_difference", d.Intensity);
      Figure(name + ".max_relative_depth_difference", d.Depth);
      Figure(name + ".coverage_changes", double(d.Coverage));
      CHECK(d.Coverage >= 0 && d.Coverage <= 5e-4 * d.Covered);
      CHECK(d.Intensity <= 1e-3);
      CHECK(d.Depth <= 1e-4);
    }
  }
}

// Float points themselves 1e6 away: the input is quantized to 1/16 (ulp of 1e6 in float), so the
// image changes -- by the input's rounding, not the renderer's. Measured, finite, not bounded.
void FloatPointsFarFromOrigin()
{
  const double origin[3] = { 0, 0, 0 };
  auto reference = ShadeAt(origin, false, VTK_PHONG);
  for (double distance : { 1e4, 1e6 })
  {
    const double shift[3] = { distance, -0.7 * distance, 0.3 * distance };
    auto image = ShadeAt(shift, false, VTK_PHONG);
    CHECK(ImageFinite(image));
    const Difference d = Compare(reference, image);
    const std::string name =
      "FloatPointsFarFromOrigin.d=1e" + std::to_string(int(std::log10(distance)));
    Figure(name + ".max_intensity_difference", d.Intensity);
    Figure(name + ".coverage_changes", double(d.Coverage));
    if (distance <= 1e4)
      CHECK(d.Intensity <= 0.05 && d.Coverage <= 0.01 * d.Covered);
  }
}

} // namespace

int main(int argc, char** argv)
{
  vtkOutputWindow::GetInstance()->PromptUserOff();
  const std::map<std::string, std::function<void()>> cases = { { "ShadeBadInput", ShadeBadInput },
    { "ShadeNonPolyData", ShadeNonPolyData }, { "ShadeEmpty", ShadeEmpty },
    { "ShadeBadParameters", ShadeBadParameters }, { "MapperBadInput", MapperBadInput },
    { "NormalsBadInput", NormalsBadInput }, { "NormalsExtremeGeometry", NormalsExtremeGeometry },
    { "FarFromOriginDouble", FarFromOriginDouble }, { "ActorFarFromOrigin", ActorFarFromOrigin },
    { "FloatPointsFarFromOrigin", FloatPointsFarFromOrigin } };
  if (argc != 2 || !cases.count(argv[1]))
  {
    std::cerr << "usage: TestExtremeFilters CASE\n";
    return 2;
  }
  cases.at(argv[1])();
  return coretest::Finish();
}
