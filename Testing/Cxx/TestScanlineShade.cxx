// vtkScanlineShade in a VTK pipeline: output arrays and conventions, bad input reported with an
// error and an empty image, composite input, bump maps under piece requests, and bit-identical
// images for any thread count.
#include "vtkScanlineShade.h"

#include "CoreTest.h"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataSetAttributes.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkLight.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkRTAnalyticSource.h>
#include <vtkSMPTools.h>
#include <vtkSphereSource.h>
#include <vtkTexturedSphereSource.h>
#include <vtkUnsignedCharArray.h>

#include <array>
#include <cmath>
#include <cstring>
#include <functional>
#include <iostream>
#include <limits>
#include <string>
#include <thread>
#include <utility>

namespace
{

// Counts vtkErrorMacro reports of an object instead of printing them.
struct ErrorCounter
{
  int Errors = 0;
  vtkNew<vtkCallbackCommand> Command;
  explicit ErrorCounter(vtkObject* object)
  {
    this->Command->SetClientData(this);
    this->Command->SetCallback([](vtkObject*, unsigned long, void* self, void*)
      { ++static_cast<ErrorCounter*>(self)->Errors; });
    object->AddObserver(vtkCommand::ErrorEvent, this->Command);
  }
};

vtkSmartPointer<vtkPolyData> Sphere(double x, int resolution = 32)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(x, 0.0, 0.0);
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution);
  sphere->Update();
  return sphere->GetOutput();
}

void Configure(vtkScanlineShade* shade)
{
  shade->SetImageSize(96, 64);
  shade->SetAmbient(0.1);
  shade->SetDiffuse(0.7);
  shade->SetSpecular(0.3);
  shade->SetSpecularPower(30.0);
  vtkNew<vtkLight> light;
  light->SetPosition(1.0, 2.0, 3.0);
  light->PositionalOn();
  light->SetConeAngle(180.0);
  light->SetAttenuationValues(1.0, 0.2, 0.0);
  shade->AddLight(light);
}

// The two images' arrays of that name hold the same bytes.
bool SameArray(vtkImageData* a, vtkImageData* b, const char* name)
{
  vtkDataArray* x = a->GetPointData()->GetArray(name);
  vtkDataArray* y = b->GetPointData()->GetArray(name);
  return x && y && x->GetDataSize() == y->GetDataSize() &&
    std::memcmp(
      x->GetVoidPointer(0), y->GetVoidPointer(0), x->GetDataSize() * x->GetDataTypeSize()) == 0;
}

bool SameArrays(vtkImageData* a, vtkImageData* b)
{
  for (const char* name : { "Intensity", "Depth", "Mask" })
  {
    if (!SameArray(a, b, name))
      return false;
  }
  return true;
}

int CountMask(vtkImageData* image)
{
  auto* mask = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetArray("Mask"));
  int covered = 0;
  for (vtkIdType i = 0; mask && i < mask->GetNumberOfTuples(); ++i)
    covered += mask->GetValue(i);
  return covered;
}

vtkSmartPointer<vtkPolyData> TexturedSphere()
{
  vtkNew<vtkTexturedSphereSource> sphere;
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(24);
  sphere->Update();
  return sphere->GetOutput();
}

// A small height image: a ramp in x.
vtkSmartPointer<vtkImageData> Heights()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(8, 8, 1);
  image->AllocateScalars(VTK_FLOAT, 1);
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 8; ++i)
      image->SetScalarComponentFromFloat(i, j, 0, 0, 0.1f * i);
  return image;
}

// Runs shade on input and expects an error and an empty output.
void ExpectRejected(vtkDataObject* input, const char* what, int width = 32, int height = 32,
  const std::function<void(vtkScanlineShade*)>& configure = nullptr)
{
  vtkNew<vtkScanlineShade> shade;
  Configure(shade);
  shade->SetImageSize(width, height);
  if (configure)
    configure(shade);
  ErrorCounter counter(shade);
  shade->SetInputData(input);
  shade->Update();
  const bool rejected = counter.Errors == 1 && shade->GetOutput()->GetNumberOfPoints() == 0;
  if (!rejected)
  {
    std::cerr << "not rejected: " << what << "\n";
    ++coretest::Failures();
  }
}

} // namespace

int main()
{
  // Output arrays, types, sizes and conventions.
  {
    vtkNew<vtkScanlineShade> shade;
    Configure(shade);
    shade->SetInputData(Sphere(0.0));
    shade->Update();
    vtkImageData* image = shade->GetOutput();
    int* dims = image->GetDimensions();
    CHECK(dims[0] == 96 && dims[1] == 64 && dims[2] == 1);
    auto* intensity = vtkFloatArray::SafeDownCast(image->GetPointData()->GetArray("Intensity"));
    auto* depth = vtkFloatArray::SafeDownCast(image->GetPointData()->GetArray("Depth"));
    auto* mask = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetArray("Mask"));
    CHECK(intensity && depth && mask);
    CHECK(image->GetPointData()->GetScalars() == intensity);
    bool consistent = true;
    float low = 1.0f, high = 0.0f;
    for (vtkIdType i = 0; intensity && depth && mask && i < intensity->GetNumberOfTuples(); ++i)
    {
      const bool covered = mask->GetValue(i) == 1;
      consistent = consistent &&
        (covered ? std::isfinite(depth->GetValue(i)) : std::isinf(depth->GetValue(i)));
      if (covered)
      {
        low = std::min(low, intensity->GetValue(i));
        high = std::max(high, intensity->GetValue(i));
      }
    }
    CHECK(consistent);
    CHECK(low >= 0.0f && high <= 1.0f && high > low);
    // The reset camera frames the whole sphere: no covered pixel on the image border.
    int borderCovered = 0;
    for (int i = 0; mask && i < 96; ++i)
      borderCovered += mask->GetValue(i) + mask->GetValue(63 * 96 + i);
    CHECK(borderCovered == 0);
    CHECK(CountMask(image) > 500);
    CHECK(shade->GetLastNumberOfShadedPixels() == CountMask(image));
    CHECK(shade->GetLastTerms() == "ambient,diffuse,specular,attenuation");
  }

  // Threads: 1, 2 and 3 give bit-identical images in all three modes.
  for (int mode : { VTK_FLAT, VTK_GOURAUD, VTK_PHONG })
  {
    vtkSmartPointer<vtkImageData> images[3];
    for (int threads = 1; threads <= 3; ++threads)
    {
      vtkNew<vtkScanlineShade> shade;
      Configure(shade);
      shade->SetImageSize(320, 240);
      shade->SetShadingMode(mode);
      shade->SetNumberOfThreads(threads);
      shade->SetInputData(Sphere(0.0, 80));
      shade->Update();
      // The filter renders with STDThread where the backend is Sequential (ParaView's VTK), and
      // STDThread uses at most one thread per hardware thread; TBB and OpenMP (Debian's VTK 9.1
      // defaults to TBB) give the count asked for.
      const std::string backend = vtkSMPTools::GetBackend();
      const int hardware = static_cast<int>(std::thread::hardware_concurrency());
      const int expected = backend == "Sequential" || backend == "STDThread"
        ? std::min(threads, std::max(hardware, 1))
        : threads;
      CHECK(shade->GetLastNumberOfThreads() == expected);
      images[threads - 1] = shade->GetOutput();
    }
    CHECK(SameArrays(images[0], images[1]));
    CHECK(SameArrays(images[0], images[2]));
  }

  // Frames render in place into the output's arrays: the next frame at the same size reuses
  // them (no allocation, no copy), unless a caller still holds one, which is then left as it was.
  {
    vtkNew<vtkScanlineShade> shade;
    Configure(shade);
    shade->SetInputData(Sphere(0.0));
    shade->Update();
    vtkDataArray* first = shade->GetOutput()->GetPointData()->GetArray("Intensity");
    shade->SetSpecularPower(5.0);
    shade->Update();
    vtkDataArray* second = shade->GetOutput()->GetPointData()->GetArray("Intensity");
    CHECK(second == first); // reused, not reallocated
    vtkSmartPointer<vtkDataArray> held = second;
    vtkNew<vtkFloatArray> before;
    before->DeepCopy(held);
    shade->SetSpecularPower(60.0);
    shade->Update();
    vtkDataArray* third = shade->GetOutput()->GetPointData()->GetArray("Intensity");
    CHECK(third != held.Get());
    bool unchanged = true, changed = false;
    for (vtkIdType i = 0; i < held->GetNumberOfTuples(); ++i)
    {
      unchanged = unchanged && held->GetComponent(i, 0) == before->GetComponent(i, 0);
      changed = changed || third->GetComponent(i, 0) != held->GetComponent(i, 0);
    }
    CHECK(unchanged && changed);
  }

  // Composite input: two spheres in a multiblock cover what each covers alone.
  {
    vtkNew<vtkMultiBlockDataSet> blocks;
    blocks->SetBlock(0, Sphere(-0.8));
    blocks->SetBlock(1, Sphere(0.8));
    vtkNew<vtkCamera> camera;
    camera->SetPosition(0.0, 0.0, 6.0);
    camera->SetClippingRange(1.0, 20.0);
    int alone = 0;
    for (double x : { -0.8, 0.8 })
    {
      vtkNew<vtkScanlineShade> shade;
      Configure(shade);
      shade->SetCamera(camera);
      shade->SetInputData(Sphere(x));
      shade->Update();
      alone += CountMask(shade->GetOutput());
    }
    vtkNew<vtkScanlineShade> shade;
    Configure(shade);
    shade->SetCamera(camera);
    shade->SetInputData(blocks);
    shade->Update();
    CHECK(alone > 0 && CountMask(shade->GetOutput()) == alone);
  }

  // Ghost cells (vtkGhostType): cells another piece owns (DUPLICATECELL) are not drawn, but
  // shape the averaged normals of the points they share with this piece's cells. A sphere whose
  // cells right of x = 0.2 are ghosts draws what the sphere without them draws (flat: the same
  // image); in Gouraud with averaged normals each pixel of the remaining surface has the whole
  // sphere's intensity, where without the ghosts the normals along the cut are not the sphere's.
  {
    vtkSmartPointer<vtkPolyData> whole = Sphere(0.0);
    whole->GetPointData()->SetNormals(nullptr);
    vtkNew<vtkPolyData> ghosted, owned;
    ghosted->DeepCopy(whole);
    owned->SetPoints(whole->GetPoints());
    vtkNew<vtkCellArray> ownedPolys;
    vtkNew<vtkUnsignedCharArray> ghosts;
    ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
    ghosts->SetNumberOfTuples(whole->GetNumberOfCells());
    int ghostCells = 0;
    for (vtkIdType c = 0; c < whole->GetNumberOfCells(); ++c)
    {
      double centre[3] = { 0, 0, 0 }, p[3];
      vtkIdType size;
      const vtkIdType* ids;
      whole->GetCellPoints(c, size, ids);
      for (vtkIdType k = 0; k < size; ++k)
      {
        whole->GetPoint(ids[k], p);
        centre[0] += p[0] / size;
      }
      const bool ghost = centre[0] > 0.2;
      ghosts->SetValue(c, ghost ? vtkDataSetAttributes::DUPLICATECELL : 0);
      ghostCells += ghost;
      if (!ghost)
        ownedPolys->InsertNextCell(size, ids);
    }
    ghosted->GetCellData()->AddArray(ghosts);
    owned->SetPolys(ownedPolys);
    CHECK(ghostCells > 100 && ghostCells < whole->GetNumberOfCells() / 2);
    vtkNew<vtkCamera> camera;
    camera->SetPosition(0.0, 0.0, 4.0);
    camera->SetClippingRange(1.0, 20.0);
    auto render = [&](vtkPolyData* input, int mode)
    {
      vtkNew<vtkScanlineShade> shade;
      Configure(shade);
      shade->SetCamera(camera);
      shade->SetShadingMode(mode);
      shade->SetNormalsSource(vtkScanlineShade::NORMALS_AVERAGED);
      shade->SetInputData(input);
      shade->Update();
      vtkSmartPointer<vtkImageData> image = vtkSmartPointer<vtkImageData>::New();
      image->DeepCopy(shade->GetOutput());
      return image;
    };
    CHECK(SameArrays(render(ghosted, VTK_FLAT), render(owned, VTK_FLAT)));
    vtkSmartPointer<vtkImageData> withGhosts = render(ghosted, VTK_GOURAUD);
    vtkSmartPointer<vtkImageData> withoutGhosts = render(owned, VTK_GOURAUD);
    vtkSmartPointer<vtkImageData> sphere = render(whole, VTK_GOURAUD);
    CHECK(CountMask(withGhosts) == CountMask(withoutGhosts));
    auto value = [](vtkImageData* image, const char* name, vtkIdType i)
    { return image->GetPointData()->GetArray(name)->GetComponent(i, 0); };
    int same = 0, different = 0, seams = 0;
    for (vtkIdType i = 0; i < withGhosts->GetNumberOfPoints(); ++i)
    {
      if (value(withGhosts, "Mask", i) == 0 ||
        value(withGhosts, "Depth", i) != value(sphere, "Depth", i))
        continue; // background, or the inside seen where the ghosts are not drawn
      const double intensity = value(withGhosts, "Intensity", i);
      ++(intensity == value(sphere, "Intensity", i) ? same : different);
      seams += intensity != value(withoutGhosts, "Intensity", i);
    }
    std::cout << "ghost cells: " << same << " pixels as the whole sphere's, " << different
              << " not; " << seams << " differ without the ghosts\n";
    CHECK(same > 300 && different == 0 && seams > 20);
  }

  // Bad input: each one error and an empty image.
  {
    vtkSmartPointer<vtkPolyData> nan = Sphere(0.0, 8);
    nan->GetPoints()->SetPoint(3, std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0);
    ExpectRejected(nan, "NaN coordinate");

    vtkSmartPointer<vtkPolyData> infinite = Sphere(0.0, 8);
    infinite->GetPoints()->SetPoint(0, 0.0, std::numeric_limits<double>::infinity(), 0.0);
    ExpectRejected(infinite, "infinite coordinate");

    vtkNew<vtkPolyData> missing;
    vtkNew<vtkPoints> points;
    points->InsertNextPoint(0, 0, 0);
    points->InsertNextPoint(1, 0, 0);
    points->InsertNextPoint(0, 1, 0);
    missing->SetPoints(points);
    vtkNew<vtkCellArray> cells;
    const vtkIdType ids[3] = { 0, 1, 7 };
    cells->InsertNextCell(3, ids);
    missing->SetPolys(cells);
    ExpectRejected(missing, "cell referencing a missing point");

    vtkSmartPointer<vtkPolyData> shortNormals = Sphere(0.0, 8);
    shortNormals->GetPointData()->GetNormals()->SetNumberOfTuples(5);
    ExpectRejected(shortNormals, "normals of the wrong length");

    // A ghost array decides which cells are drawn: one flag short, or of another type, is
    // refused (it was read past its end, or ignored).
    for (bool wrongType : { false, true })
    {
      vtkSmartPointer<vtkPolyData> ghosted = Sphere(0.0, 8);
      vtkSmartPointer<vtkDataArray> ghosts = wrongType
        ? vtkSmartPointer<vtkDataArray>(vtkSmartPointer<vtkFloatArray>::New())
        : vtkSmartPointer<vtkDataArray>(vtkSmartPointer<vtkUnsignedCharArray>::New());
      ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
      ghosts->SetNumberOfTuples(ghosted->GetNumberOfCells() - (wrongType ? 0 : 1));
      ghosts->Fill(0.0);
      ghosted->GetCellData()->AddArray(ghosts);
      ExpectRejected(ghosted, wrongType ? "a float ghost array" : "a ghost array one short");
    }

    ExpectRejected(Sphere(0.0, 8), "an image of 0 x 10", 0, 10);
    ExpectRejected(Sphere(0.0, 8), "an image beyond the cap", 20000, 20000);

    vtkNew<vtkScanlineShade> shade;
    Configure(shade);
    vtkNew<vtkLight> negative;
    negative->SetIntensity(-1.0);
    shade->AddLight(negative);
    ErrorCounter counter(shade);
    shade->SetInputData(Sphere(0.0, 8));
    shade->Update();
    CHECK(counter.Errors == 1 && shade->GetOutput()->GetNumberOfPoints() == 0);
  }

  // Empty polydata is not an error: an image of background only, with a bump map too (an empty
  // piece has no texture coordinates), in every mode.
  for (bool bump : { false, true })
  {
    for (int mode : { VTK_FLAT, VTK_GOURAUD, VTK_PHONG })
    {
      vtkNew<vtkPolyData> empty;
      vtkNew<vtkScanlineShade> shade;
      Configure(shade);
      shade->SetShadingMode(mode);
      if (bump)
        shade->SetBumpMapData(Heights());
      ErrorCounter counter(shade);
      shade->SetInputData(empty);
      shade->Update();
      CHECK(counter.Errors == 0);
      CHECK(shade->GetOutput()->GetNumberOfPoints() == 96 * 64);
      CHECK(CountMask(shade->GetOutput()) == 0);
    }
  }

  // The bump map is read whole whatever piece of the surface is asked for: the piece renders as
  // the same piece given with the whole height image as data. (vtkTexturedSphereSource makes
  // the whole sphere as piece 0 and nothing for the others.)
  {
    vtkNew<vtkRTAnalyticSource> heights;
    heights->SetWholeExtent(0, 63, 0, 63, 0, 0);
    vtkNew<vtkTexturedSphereSource> sphere;
    sphere->SetThetaResolution(24);
    sphere->SetPhiResolution(24);
    vtkNew<vtkCamera> camera;
    camera->SetPosition(0.0, 0.0, 3.0);
    camera->SetClippingRange(0.5, 10.0);
    vtkNew<vtkScanlineShade> shade;
    Configure(shade);
    shade->SetCamera(camera);
    shade->SetBumpScale(0.002);
    shade->SetInputConnection(sphere->GetOutputPort());
    shade->SetBumpMapConnection(heights->GetOutputPort());
    shade->UpdatePiece(0, 2, 0);
    const int* dims = heights->GetOutput()->GetDimensions();
    CHECK(dims[0] == 64 && dims[1] == 64);

    vtkNew<vtkPolyData> piece;
    piece->DeepCopy(sphere->GetOutput());
    vtkNew<vtkRTAnalyticSource> wholeSource;
    wholeSource->SetWholeExtent(0, 63, 0, 63, 0, 0);
    wholeSource->Update();
    vtkNew<vtkScanlineShade> reference;
    Configure(reference);
    reference->SetCamera(camera);
    reference->SetBumpScale(0.002);
    reference->SetInputData(piece);
    reference->SetBumpMapData(wholeSource->GetOutput());
    reference->Update();
    CHECK(CountMask(reference->GetOutput()) > 500);
    CHECK(SameArrays(shade->GetOutput(), reference->GetOutput()));
  }

  // A composite's leaf modified in place (its points, not the composite) is rendered anew.
  {
    vtkSmartPointer<vtkPolyData> leaf = Sphere(0.0);
    vtkNew<vtkMultiBlockDataSet> blocks;
    blocks->SetBlock(0, leaf);
    vtkNew<vtkCamera> camera;
    camera->SetPosition(0.0, 0.0, 6.0);
    camera->SetClippingRange(1.0, 20.0);
    vtkNew<vtkScanlineShade> shade;
    Configure(shade);
    shade->SetCamera(camera);
    shade->SetInputData(blocks);
    shade->Update();
    const int before = CountMask(shade->GetOutput());
    vtkPoints* points = leaf->GetPoints();
    for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
    {
      double p[3];
      points->GetPoint(i, p);
      points->SetPoint(i, 2.0 * p[0], 2.0 * p[1], 2.0 * p[2]);
    }
    points->Modified();
    shade->SetAmbient(0.2);
    shade->Update();
    vtkNew<vtkScanlineShade> fresh;
    Configure(fresh);
    fresh->SetAmbient(0.2);
    fresh->SetCamera(camera);
    fresh->SetInputData(blocks);
    fresh->Update();
    CHECK(before > 0 && CountMask(fresh->GetOutput()) > 3 * before);
    CHECK(SameArrays(shade->GetOutput(), fresh->GetOutput()));
  }

  // A non-finite BumpScale is rejected in every mode, with a height image or a height array.
  {
    vtkSmartPointer<vtkPolyData> textured = TexturedSphere();
    vtkNew<vtkFloatArray> h;
    h->SetName("h");
    h->SetNumberOfTuples(textured->GetNumberOfPoints());
    h->Fill(0.5);
    textured->GetPointData()->AddArray(h);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    const std::pair<double, const char*> scales[] = { { nan, "NaN" }, { inf, "inf" },
      { 1e39, "1e39 (inf as a float)" } };
    for (int mode : { VTK_FLAT, VTK_GOURAUD, VTK_PHONG })
    {
      for (const auto& [scale, name] : scales)
      {
        const std::string what =
          std::string("BumpScale ") + name + " in mode " + std::to_string(mode);
        ExpectRejected(textured, (what + " (image)").c_str(), 32, 32,
          [&](vtkScanlineShade* s)
          {
            s->SetShadingMode(mode);
            s->SetBumpMapData(Heights());
            s->SetBumpScale(scale);
          });
        ExpectRejected(textured, (what + " (array)").c_str(), 32, 32,
          [&](vtkScanlineShade* s)
          {
            s->SetShadingMode(mode);
            s->SetBumpArrayName("h");
            s->SetBumpScale(scale);
          });
      }
    }
  }

  // Bad input vtkBumpNormals would read is rejected before it runs: a cell referencing a missing
  // point, texture coordinates or a height array shorter than the points. The input's own
  // normals skip vtkBoundaryAwareNormals (which checks all that itself).
  {
    vtkNew<vtkPolyData> square;
    vtkNew<vtkPoints> points;
    for (int i = 0; i < 5; ++i)
      points->InsertNextPoint(i % 2, i / 2, 0.0);
    square->SetPoints(points);
    vtkNew<vtkCellArray> cells;
    const vtkIdType good[3] = { 0, 1, 2 }, bad[3] = { 0, 1, 100000000 };
    cells->InsertNextCell(3, good);
    cells->InsertNextCell(3, bad);
    square->SetPolys(cells);
    vtkNew<vtkFloatArray> normals;
    normals->SetNumberOfComponents(3);
    normals->SetNumberOfTuples(5);
    for (vtkIdType i = 0; i < 5; ++i)
      normals->SetTuple3(i, 0.0, 0.0, 1.0);
    square->GetPointData()->SetNormals(normals);
    vtkNew<vtkFloatArray> squareHeights;
    squareHeights->SetName("h");
    for (int i = 0; i < 5; ++i)
      squareHeights->InsertNextValue(0.3f * i);
    square->GetPointData()->AddArray(squareHeights);
    ExpectRejected(square, "a bad cell id with a bump array", 32, 32,
      [](vtkScanlineShade* s) { s->SetBumpArrayName("h"); });

    vtkSmartPointer<vtkPolyData> shortTCoords = TexturedSphere();
    shortTCoords->GetPointData()->GetTCoords()->SetNumberOfTuples(3);
    ExpectRejected(shortTCoords, "short texture coordinates, per-vertex bumps", 32, 32,
      [](vtkScanlineShade* s)
      {
        s->SetBumpMapData(Heights());
        s->SetBumpPerPixel(false);
      });
    vtkSmartPointer<vtkPolyData> shortArray = TexturedSphere();
    vtkNew<vtkFloatArray> shortH;
    shortH->SetName("h");
    shortH->SetNumberOfTuples(3);
    shortH->Fill(0.5);
    shortArray->GetPointData()->AddArray(shortH);
    ExpectRejected(shortArray, "a short height array", 32, 32,
      [](vtkScanlineShade* s) { s->SetBumpArrayName("h"); });
  }

  // The automatic camera frames every input point, those no cell uses too (as vtkPolyData's
  // bounds count them), whatever the mode keeps: face normals build their own points, and
  // framed only the quad. All three modes and normal sources then cover the same pixels.
  {
    vtkNew<vtkPolyData> quad;
    vtkNew<vtkPoints> points;
    for (const auto& p : { std::array<double, 3>{ 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 },
           { 0.5, 0.5, 0.5 } })
      points->InsertNextPoint(p.data());
    vtkNew<vtkCellArray> polys;
    const vtkIdType corners[4] = { 0, 1, 2, 3 };
    polys->InsertNextCell(4, corners);
    quad->SetPoints(points);
    quad->SetPolys(polys);
    vtkSmartPointer<vtkImageData> first;
    for (int mode : { VTK_FLAT, VTK_GOURAUD, VTK_PHONG })
      for (int source : { vtkScanlineShade::NORMALS_INPUT, vtkScanlineShade::NORMALS_AVERAGED,
             vtkScanlineShade::NORMALS_FACE })
      {
        vtkNew<vtkScanlineShade> shade;
        Configure(shade);
        shade->SetShadingMode(mode);
        shade->SetNormalsSource(source);
        shade->SetInputData(quad);
        shade->Update();
        vtkImageData* image = shade->GetOutput();
        std::cerr << "mode " << mode << ", normals " << source << ": " << CountMask(image)
                  << " pixels covered\n";
        CHECK(CountMask(image) > 500);
        if (!first)
        {
          first = image;
          continue;
        }
        CHECK(SameArray(image, first, "Depth"));
      }
  }

  return coretest::Finish();
}
