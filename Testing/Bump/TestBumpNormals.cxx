// Tests of vtkBumpNormals. One executable, one CTest test per case:
//   TestBumpNormals <Case> [output directory]
// Every check compares computed numbers with known values and fails the test when they differ.

#include "vtkBumpNormals.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPNGWriter.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRTAnalyticSource.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkTexturedSphereSource.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <map>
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

const double kPi = 3.14159265358979323846;

// The displaced plane of every convergence test: z = 0 over [0, 1]^2, (u, v) = (x, y),
// h = a sin(k x) with two periods and slopes up to a k = 0.5. Exact normal (-a k cos(k x), 0, 1).
const int kPeriods = 2;
const double kK = 2 * kPi * kPeriods;
const double kA = 0.5 / kK;

// Counts the errors (and warnings) an algorithm reports.
struct ErrorCounter
{
  int Errors = 0;
  int Warnings = 0;
  vtkNew<vtkCallbackCommand> Callback;
  explicit ErrorCounter(vtkObject* object)
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback(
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
    object->AddObserver(vtkCommand::ErrorEvent, this->Callback);
    object->AddObserver(vtkCommand::WarningEvent, this->Callback);
  }
};

vtkSmartPointer<vtkPolyData> Plane(int resolution, bool heightArray)
{
  vtkNew<vtkPlaneSource> source;
  source->SetOrigin(0, 0, 0);
  source->SetPoint1(1, 0, 0);
  source->SetPoint2(0, 1, 0);
  source->SetResolution(resolution, resolution);
  source->Update();
  auto plane = vtkSmartPointer<vtkPolyData>::New();
  plane->DeepCopy(source->GetOutput());
  if (heightArray)
  {
    vtkNew<vtkDoubleArray> h;
    h->SetName("h");
    h->SetNumberOfTuples(plane->GetNumberOfPoints());
    for (vtkIdType i = 0; i < plane->GetNumberOfPoints(); ++i)
    {
      h->SetValue(i, kA * std::sin(kK * plane->GetPoint(i)[0]));
    }
    plane->GetPointData()->AddArray(h);
  }
  return plane;
}

// A width x height float image of sin(k u) (or sin(k v)) at the texel centres (unit amplitude).
vtkSmartPointer<vtkImageData> SineImage(int width, int height, bool alongV = false)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(width, height, 1);
  vtkNew<vtkFloatArray> s;
  s->SetName("height");
  s->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);
  for (int j = 0; j < height; ++j)
  {
    for (int i = 0; i < width; ++i)
    {
      const double t = alongV ? (j + 0.5) / height : (i + 0.5) / width;
      s->SetValue(j * width + i, static_cast<float>(std::sin(kK * t)));
    }
  }
  image->GetPointData()->SetScalars(s);
  return image;
}

vtkSmartPointer<vtkImageData> ConstantImage(int width, int height, float value)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(width, height, 1);
  vtkNew<vtkFloatArray> s;
  s->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);
  s->Fill(value);
  image->GetPointData()->SetScalars(s);
  return image;
}

// Angle in radians between the output normal of point i and the displaced plane's exact one.
double AngleError(vtkPolyData* pd, vtkIdType i)
{
  double n[3];
  pd->GetPointData()->GetNormals()->GetTuple(i, n);
  const double x = pd->GetPoint(i)[0];
  double e[3] = { -kA * kK * std::cos(kK * x), 0.0, 1.0 };
  const double c[3] = { n[1] * e[2] - n[2] * e[1], n[2] * e[0] - n[0] * e[2],
    n[0] * e[1] - n[1] * e[0] };
  return std::atan2(
    std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]), n[0] * e[0] + n[1] * e[1] + n[2] * e[2]);
}

bool IsInterior(vtkPolyData* pd, vtkIdType i)
{
  const double* p = pd->GetPoint(i);
  const double eps = 1e-9;
  return p[0] > eps && p[0] < 1 - eps && p[1] > eps && p[1] < 1 - eps;
}

bool SameArrays(vtkDataArray* a, vtkDataArray* b)
{
  if (!a || !b || a->GetDataType() != b->GetDataType() ||
    a->GetNumberOfTuples() != b->GetNumberOfTuples() ||
    a->GetNumberOfComponents() != b->GetNumberOfComponents())
  {
    return false;
  }
  const std::size_t bytes = static_cast<std::size_t>(a->GetNumberOfValues()) * a->GetDataTypeSize();
  return std::memcmp(a->GetVoidPointer(0), b->GetVoidPointer(0), bytes) == 0;
}

void CheckUnit(vtkPolyData* pd, const char* what)
{
  vtkDataArray* n = pd->GetPointData()->GetNormals();
  double worst = 0;
  for (vtkIdType i = 0; i < n->GetNumberOfTuples(); ++i)
  {
    double v[3];
    n->GetTuple(i, v);
    const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    worst = std::isfinite(len) ? std::max(worst, std::abs(len - 1)) : 1e300;
  }
  CHECK(worst < 1e-6, "%s: normals off unit length by %g", what, worst);
}

// Prints the errors and rates of a convergence series and checks the finest rates.
void CheckRates(const std::vector<int>& resolution, const std::vector<double>& error,
  double finestTolerance, const char* what)
{
  for (std::size_t i = 0; i < error.size(); ++i)
  {
    std::printf("  %-8s %5d  max angle error %.3e rad", what, resolution[i], error[i]);
    if (i > 0)
    {
      const double rate = std::log2(error[i - 1] / error[i]);
      std::printf("  rate %.2f", rate);
      if (i + 3 >= error.size()) // the three finest pairs: asymptotic
      {
        CHECK(rate > 1.8 && rate < 2.2, "rate %.2f at %d, expected 2", rate, resolution[i]);
      }
    }
    std::printf("\n");
  }
  CHECK(
    error.back() < finestTolerance, "finest error %.3e above %.1e", error.back(), finestTolerance);
}

// (b) The height image through the texture coordinates: a fixed 50 x 50 mesh, texture width
// 16 .. 512 texels (4 rows). The mesh plays no part on a plane (each vertex samples the
// derivative at its own (u, v)): the error is the texture's, central differences and their
// linear interpolation, O(texel^2).
int ImageConvergence()
{
  std::printf("vtkBumpNormals, height image sin(k u) (Repeat), BumpScale a, a k = 0.5, "
              "50 x 50 quads, all %d points:\n",
    51 * 51);
  std::vector<int> widths;
  std::vector<double> errors;
  for (int width = 16; width <= 512; width *= 2)
  {
    vtkNew<vtkBumpNormals> bump;
    bump->SetInputData(Plane(50, false));
    bump->SetHeightImageData(SineImage(width, 4));
    bump->SetBumpScale(kA);
    bump->Update();
    vtkPolyData* out = bump->GetOutput();
    CHECK(!bump->GetNormalsComputed(), "the plane has normals");
    CheckUnit(out, "image");
    double worst = 0;
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      worst = std::max(worst, AngleError(out, i));
    }
    widths.push_back(width);
    errors.push_back(worst);
  }
  CheckRates(widths, errors, 1e-4, "texels");
  return 0;
}

// (a) The point array: h = a sin(k x) at the points of an M x M plane, M = 16 .. 256. Each
// triangle's linear interpolant has the exact gradient of the interpolated h; angle-weighted
// averaging at a vertex of the regular grid gives the central difference, O(h^2). Interior points
// (at the mesh boundary in x the average is one-sided, O(h)).
int ArrayConvergence()
{
  std::printf("vtkBumpNormals, point array h = a sin(k x), a k = 0.5, M x M quads, interior "
              "points:\n");
  std::vector<int> meshes;
  std::vector<double> errors;
  for (int m = 16; m <= 256; m *= 2)
  {
    vtkNew<vtkBumpNormals> bump;
    bump->SetInputData(Plane(m, true));
    bump->SetHeightArrayName("h");
    bump->Update();
    vtkPolyData* out = bump->GetOutput();
    CheckUnit(out, "array");
    double worst = 0;
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      if (IsInterior(out, i))
      {
        worst = std::max(worst, AngleError(out, i));
      }
    }
    meshes.push_back(m);
    errors.push_back(worst);
  }
  CheckRates(meshes, errors, 2e-4, "mesh");
  return 0;
}

// Without input normals, they are computed by vtkBoundaryAwareNormals: on the plane the same
// normals, hence bit-identical bumped normals. Without polygons either, the input passes.
int ComputedNormals()
{
  for (bool image : { false, true })
  {
    vtkSmartPointer<vtkPolyData> with = Plane(20, true);
    vtkNew<vtkPolyData> without;
    without->DeepCopy(with);
    without->GetPointData()->RemoveArray("Normals");
    CHECK(!without->GetPointData()->GetNormals(), "normals removed");
    vtkNew<vtkBumpNormals> a, b;
    a->SetInputData(with);
    b->SetInputData(without);
    for (vtkBumpNormals* f : { a.Get(), b.Get() })
    {
      if (image)
      {
        f->SetHeightImageData(SineImage(64, 8));
        f->SetBumpScale(kA);
      }
      else
      {
        f->SetHeightArrayName("h");
      }
      f->Update();
    }
    CHECK(!a->GetNormalsComputed() && b->GetNormalsComputed(), "NormalsComputed");
    CHECK(b->GetOutput()->GetNumberOfPoints() == with->GetNumberOfPoints(), "no point split");
    CHECK(SameArrays(a->GetOutput()->GetPointData()->GetNormals(),
            b->GetOutput()->GetPointData()->GetNormals()),
      "computed normals give the same result (%s)", image ? "image" : "array");
    CHECK(
      b->GetOutput()->GetPointData()->GetNormals()->GetDataType() == VTK_FLOAT, "float32 output");
  }
  // No normals and no polygons to compute them from (points and a polyline): nothing to bump,
  // the input passes unchanged, without an error.
  {
    vtkSmartPointer<vtkPolyData> line = Plane(4, true);
    line->GetPointData()->RemoveArray("Normals");
    line->SetPolys(vtkNew<vtkCellArray>());
    vtkNew<vtkCellArray> lines;
    const vtkIdType ids[3] = { 0, 1, 2 };
    lines->InsertNextCell(3, ids);
    line->SetLines(lines);
    vtkNew<vtkBumpNormals> bump;
    ErrorCounter errors(bump);
    bump->SetInputData(line);
    bump->SetHeightArrayName("h");
    bump->Update();
    vtkPolyData* out = bump->GetOutput();
    CHECK(errors.Errors == 0, "no polygons: %d errors", errors.Errors);
    CHECK(out->GetNumberOfPoints() == line->GetNumberOfPoints() && out->GetNumberOfLines() == 1,
      "no polygons: %lld points, %lld lines", static_cast<long long>(out->GetNumberOfPoints()),
      static_cast<long long>(out->GetNumberOfLines()));
    CHECK(out->GetPointData()->GetArray("h") == line->GetPointData()->GetArray("h") &&
        !out->GetPointData()->GetNormals(),
      "no polygons: point data changed");
    // Nor does it need what bumping would read: texture coordinates for a height image, the
    // height array (vtkScanlineShade's Gouraud path with a bump map reaches here).
    line->GetPointData()->SetTCoords(nullptr);
    line->GetPointData()->RemoveArray("h");
    vtkNew<vtkImageData> heights;
    heights->SetDimensions(4, 4, 1);
    heights->AllocateScalars(VTK_FLOAT, 1);
    for (bool imageMode : { true, false })
    {
      vtkNew<vtkBumpNormals> lineBump;
      ErrorCounter lineErrors(lineBump);
      lineBump->SetInputData(line);
      if (imageMode)
        lineBump->SetHeightImageData(heights);
      else
        lineBump->SetHeightArrayName("h");
      lineBump->Update();
      CHECK(lineErrors.Errors == 0 && lineBump->GetOutput()->GetNumberOfLines() == 1,
        "no polygons, no %s: %d errors, %lld lines", imageMode ? "texture coordinates" : "heights",
        lineErrors.Errors, static_cast<long long>(lineBump->GetOutput()->GetNumberOfLines()));
    }
  }
  return 0;
}

// A constant height image leaves the normals unchanged, bit for bit: on the plane and on a
// textured sphere (whose normals are not constant), with Repeat and Clamp.
int ConstantHeight()
{
  vtkNew<vtkTexturedSphereSource> sphere;
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(12);
  sphere->Update();
  const vtkSmartPointer<vtkPolyData> inputs[] = { Plane(10, false), sphere->GetOutput() };
  for (vtkPolyData* input : inputs)
  {
    for (int wrap : { vtkBumpNormals::REPEAT, vtkBumpNormals::CLAMP })
    {
      vtkNew<vtkBumpNormals> bump;
      bump->SetInputData(input);
      bump->SetHeightImageData(ConstantImage(16, 16, 0.7f));
      bump->SetWrap(wrap);
      bump->SetBumpScale(3.0);
      bump->Update();
      vtkDataArray* out = bump->GetOutput()->GetPointData()->GetNormals();
      CHECK(out && std::strcmp(out->GetName(), "Normals") == 0, "named Normals");
      CHECK(SameArrays(out, input->GetPointData()->GetNormals()),
        "constant height changed the normals (%s, %s)", input->GetClassName(),
        bump->GetWrapAsString());
    }
  }
  return 0;
}

// BumpScale 0: the input normals bit for bit, in both modes, float or double normals, named
// otherwise or not.
int ScaleZero()
{
  for (bool image : { false, true })
  {
    for (bool doubleNormals : { false, true })
    {
      vtkSmartPointer<vtkPolyData> plane = Plane(12, true);
      vtkDataArray* n = plane->GetPointData()->GetNormals();
      // Non-unit, varied normals: nothing may touch them.
      vtkSmartPointer<vtkDataArray> m;
      if (doubleNormals)
      {
        m = vtkSmartPointer<vtkDoubleArray>::New();
      }
      else
      {
        m = vtkSmartPointer<vtkFloatArray>::New();
      }
      m->SetName(doubleNormals ? "N" : "Normals");
      m->SetNumberOfComponents(3);
      m->SetNumberOfTuples(n->GetNumberOfTuples());
      for (vtkIdType i = 0; i < m->GetNumberOfTuples(); ++i)
      {
        m->SetTuple3(i, 0.1 * std::sin(0.3 * i), 0.2 * std::cos(0.7 * i), 1.3 + 0.01 * i);
      }
      plane->GetPointData()->SetNormals(m);
      vtkNew<vtkBumpNormals> bump;
      bump->SetInputData(plane);
      if (image)
      {
        bump->SetHeightImageData(SineImage(32, 32));
      }
      else
      {
        bump->SetHeightArrayName("h");
      }
      bump->SetBumpScale(0.0);
      bump->Update();
      vtkDataArray* out = bump->GetOutput()->GetPointData()->GetNormals();
      CHECK(SameArrays(out, m), "scale 0 changed the normals (%s, %s)", image ? "image" : "array",
        doubleNormals ? "double" : "float");
      CHECK(out && std::strcmp(out->GetName(), "Normals") == 0, "named Normals");
      CHECK(bump->GetOutput()->GetPointData()->GetArray("N") == nullptr, "old array removed");
      CHECK(std::strcmp(m->GetName(), doubleNormals ? "N" : "Normals") == 0, "input untouched");
    }
  }
  return 0;
}

// The height image read from a PNG (8-bit gray) through SetHeightImageConnection gives the same
// normals, bit for bit, as the same samples in memory; and RGB is read as luminance.
int Png(const std::string& dir)
{
  const int w = 64, h = 8;
  vtkNew<vtkImageData> gray;
  gray->SetDimensions(w, h, 1);
  gray->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  vtkNew<vtkImageData> rgb;
  rgb->SetDimensions(w, h, 1);
  rgb->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  vtkSmartPointer<vtkImageData> values = ConstantImage(w, h, 0.0f);
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      const double s = std::sin(kK * (i + 0.5) / w);
      const unsigned char c = static_cast<unsigned char>(std::lround(127.5 + 127.5 * s));
      gray->SetScalarComponentFromDouble(i, j, 0, 0, c);
      for (int k = 0; k < 3; ++k)
      {
        rgb->SetScalarComponentFromDouble(i, j, 0, k, c);
      }
      values->GetPointData()->GetScalars()->SetComponent(j * w + i, 0, c);
    }
  }
  const std::string grayFile = dir + "/bump-gray.png";
  const std::string rgbFile = dir + "/bump-rgb.png";
  for (auto item : { std::make_pair(gray.Get(), grayFile), std::make_pair(rgb.Get(), rgbFile) })
  {
    vtkNew<vtkPNGWriter> writer;
    writer->SetInputData(item.first);
    writer->SetFileName(item.second.c_str());
    writer->Write();
  }
  vtkNew<vtkBumpNormals> reference;
  reference->SetInputData(Plane(30, false));
  reference->SetHeightImageData(values);
  reference->SetBumpScale(2 * kA / 255);
  reference->Update();
  for (const std::string& file : { grayFile, rgbFile })
  {
    vtkNew<vtkPNGReader> reader;
    reader->SetFileName(file.c_str());
    vtkNew<vtkBumpNormals> bump;
    bump->SetInputData(Plane(30, false));
    bump->SetHeightImageConnection(reader->GetOutputPort());
    bump->SetBumpScale(2 * kA / 255);
    bump->Update();
    vtkDataArray* a = bump->GetOutput()->GetPointData()->GetNormals();
    vtkDataArray* b = reference->GetOutput()->GetPointData()->GetNormals();
    double worst = 0;
    for (vtkIdType i = 0; a && i < a->GetNumberOfTuples(); ++i)
    {
      for (int k = 0; k < 3; ++k)
      {
        worst = std::max(worst, std::abs(a->GetComponent(i, k) - b->GetComponent(i, k)));
      }
    }
    // Gray: the same samples, bit for bit. RGB: Rec. 709 weights sum to 1 up to rounding.
    CHECK(a && (file == grayFile ? SameArrays(a, b) : worst < 1e-5), "%s differs by %g",
      file.c_str(), worst);
    double err = 0;
    for (vtkIdType i = 0; i < bump->GetOutput()->GetNumberOfPoints(); ++i)
    {
      err = std::max(err, AngleError(bump->GetOutput(), i));
    }
    std::printf("  %s: max angle error %.3e rad (8-bit, 64 texels)\n", file.c_str(), err);
    CHECK(err < 0.03, "8-bit PNG error %g", err);
  }
  return 0;
}

// Bad input: an error, an empty output.
int BadInput()
{
  struct Case
  {
    const char* name;
    std::function<void(vtkBumpNormals*, vtkPolyData*)> setup;
  };
  const std::vector<Case> cases = {
    { "no height source", [](vtkBumpNormals*, vtkPolyData*) {} },
    { "empty array name", [](vtkBumpNormals* f, vtkPolyData*) { f->SetHeightArrayName(""); } },
    { "missing array", [](vtkBumpNormals* f, vtkPolyData*) { f->SetHeightArrayName("nope"); } },
    { "3-component array",
      [](vtkBumpNormals* f, vtkPolyData*) { f->SetHeightArrayName("Normals"); } },
    { "no texture coordinates",
      [](vtkBumpNormals* f, vtkPolyData* pd)
      {
        pd->GetPointData()->SetTCoords(nullptr);
        pd->GetPointData()->RemoveArray("TextureCoordinates");
        f->SetHeightImageData(SineImage(8, 8));
      } },
    { "3D image",
      [](vtkBumpNormals* f, vtkPolyData*)
      {
        vtkNew<vtkImageData> image;
        image->SetDimensions(4, 4, 2);
        image->AllocateScalars(VTK_FLOAT, 1);
        f->SetHeightImageData(image);
      } },
    { "empty image",
      [](vtkBumpNormals* f, vtkPolyData*)
      {
        vtkNew<vtkImageData> image;
        f->SetHeightImageData(image);
      } },
    { "image without scalars",
      [](vtkBumpNormals* f, vtkPolyData*)
      {
        vtkNew<vtkImageData> image;
        image->SetDimensions(4, 4, 1);
        f->SetHeightImageData(image);
      } },
    { "NaN scale",
      [](vtkBumpNormals* f, vtkPolyData*)
      {
        f->SetHeightArrayName("h");
        f->SetBumpScale(std::nan(""));
      } },
    { "short normals",
      [](vtkBumpNormals* f, vtkPolyData* pd)
      {
        f->SetHeightArrayName("h");
        pd->GetPointData()->GetNormals()->SetNumberOfTuples(3);
      } },
    // The input has normals, so nothing but vtkBumpNormals itself validates these.
    { "cell id out of range",
      [](vtkBumpNormals* f, vtkPolyData* pd)
      {
        f->SetHeightArrayName("h");
        const vtkIdType tri[3] = { 0, 1, 100000000 };
        pd->GetPolys()->InsertNextCell(3, tri);
      } },
    { "negative id in a strip",
      [](vtkBumpNormals* f, vtkPolyData* pd)
      {
        f->SetHeightArrayName("h");
        const vtkIdType strip[4] = { 0, 1, 5, -7 };
        vtkNew<vtkCellArray> strips;
        strips->InsertNextCell(4, strip);
        pd->SetStrips(strips);
      } },
    { "short height array",
      [](vtkBumpNormals* f, vtkPolyData* pd)
      {
        f->SetHeightArrayName("h");
        pd->GetPointData()->GetArray("h")->SetNumberOfTuples(1);
      } },
    { "short texture coordinates",
      [](vtkBumpNormals* f, vtkPolyData* pd)
      {
        f->SetHeightImageData(SineImage(8, 8));
        pd->GetPointData()->GetTCoords()->SetNumberOfTuples(1);
      } },
    { "NaN point",
      [](vtkBumpNormals* f, vtkPolyData* pd)
      {
        f->SetHeightArrayName("h");
        pd->GetPoints()->SetPoint(7, std::nan(""), 0.5, 0.0);
      } },
  };
  for (const Case& c : cases)
  {
    vtkSmartPointer<vtkPolyData> plane = Plane(4, true);
    vtkNew<vtkBumpNormals> bump;
    ErrorCounter errors(bump);
    c.setup(bump, plane);
    bump->SetInputData(plane);
    bump->Update();
    std::printf("  %-24s errors %d, output points %lld\n", c.name, errors.Errors,
      static_cast<long long>(bump->GetOutput()->GetNumberOfPoints()));
    CHECK(errors.Errors >= 1, "%s: no error", c.name);
    CHECK(bump->GetOutput()->GetNumberOfPoints() == 0, "%s: output not empty", c.name);
  }
  // Both sources: a warning, and the image wins.
  {
    vtkNew<vtkBumpNormals> bump;
    ErrorCounter errors(bump);
    bump->SetInputData(Plane(4, true));
    bump->SetHeightArrayName("h");
    bump->SetHeightImageData(ConstantImage(4, 4, 1.0f));
    bump->Update();
    CHECK(errors.Errors == 0 && errors.Warnings == 1, "both sources: %d errors %d warnings",
      errors.Errors, errors.Warnings);
    CHECK(bump->GetOutput()->GetNumberOfPoints() == 25, "both sources: output");
  }
  // No points: empty output, no error.
  {
    vtkNew<vtkBumpNormals> bump;
    ErrorCounter errors(bump);
    vtkNew<vtkPolyData> empty;
    bump->SetInputData(empty);
    bump->SetHeightArrayName("h");
    bump->Update();
    CHECK(errors.Errors == 0 && bump->GetOutput()->GetNumberOfPoints() == 0, "empty input");
  }
  return 0;
}

// Degenerate (u, v): triangles with all their texture coordinates equal contribute nothing; a
// vertex with no other triangle keeps its normal; no NaN anywhere.
int Degenerate()
{
  vtkSmartPointer<vtkPolyData> plane = Plane(8, false);
  vtkDataArray* tc = plane->GetPointData()->GetTCoords();
  for (vtkIdType i = 0; i < tc->GetNumberOfTuples(); ++i)
  {
    if (plane->GetPoint(i)[0] < 0.3)
    {
      tc->SetTuple2(i, 0.25, 0.5); // collapses the left part of the plane in (u, v)
    }
  }
  tc->SetTuple2(40, std::nan(""), 0.5);
  vtkNew<vtkBumpNormals> bump;
  bump->SetInputData(plane);
  bump->SetHeightImageData(SineImage(32, 4));
  bump->SetBumpScale(kA);
  bump->Update();
  vtkPolyData* out = bump->GetOutput();
  CHECK(out->GetNumberOfPoints() == plane->GetNumberOfPoints(), "output");
  CheckUnit(out, "degenerate");
  vtkDataArray* n = out->GetPointData()->GetNormals();
  int unchanged = 0;
  for (vtkIdType i = 0; i < n->GetNumberOfTuples(); ++i)
  {
    double v[3];
    n->GetTuple(i, v);
    if (plane->GetPoint(i)[0] < 0.2)
    {
      CHECK(v[0] == 0 && v[1] == 0 && v[2] == 1, "point %lld perturbed", static_cast<long long>(i));
      ++unchanged;
    }
  }
  CHECK(unchanged == 2 * 9, "%d points checked", unchanged);
  return 0;
}

// Curved surfaces: a textured sphere under a height image varying with latitude (v; a height
// varying in u would have unbounded slopes at the poles, where P_u vanishes), and
// vtkSphereSource (which has no texture coordinates in VTK 9.2) under a point array. Unit,
// finite normals, really perturbed, by about the expected slope.
int Sphere()
{
  vtkNew<vtkTexturedSphereSource> textured;
  textured->SetThetaResolution(48);
  textured->SetPhiResolution(24);
  vtkNew<vtkBumpNormals> image;
  image->SetInputConnection(textured->GetOutputPort());
  image->SetHeightImageData(SineImage(16, 128, true));
  image->SetBumpScale(0.02);
  image->Update();

  vtkNew<vtkSphereSource> plain;
  plain->SetThetaResolution(48);
  plain->SetPhiResolution(24);
  plain->Update();
  vtkNew<vtkPolyData> withHeight;
  withHeight->ShallowCopy(plain->GetOutput());
  vtkNew<vtkDoubleArray> h;
  h->SetName("h");
  h->SetNumberOfTuples(withHeight->GetNumberOfPoints());
  for (vtkIdType i = 0; i < h->GetNumberOfTuples(); ++i)
  {
    h->SetValue(i, 0.02 * std::sin(20 * withHeight->GetPoint(i)[2]));
  }
  withHeight->GetPointData()->AddArray(h);
  vtkNew<vtkBumpNormals> array;
  array->SetInputData(withHeight);
  array->SetHeightArrayName("h");
  array->Update();

  for (vtkBumpNormals* f : { image.Get(), array.Get() })
  {
    vtkPolyData* out = f->GetOutput();
    vtkPolyData* in = vtkPolyData::SafeDownCast(f->GetInput());
    CHECK(out->GetNumberOfPoints() == in->GetNumberOfPoints(), "points");
    CheckUnit(out, "sphere");
    double maxAngle = 0;
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      double a[3], b[3];
      out->GetPointData()->GetNormals()->GetTuple(i, a);
      in->GetPointData()->GetNormals()->GetTuple(i, b);
      const double c = (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) /
        std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
      maxAngle = std::max(maxAngle, std::acos(std::min(1.0, c)));
    }
    std::printf("  %s: largest perturbation %.3f rad\n",
      f == image.Get() ? "textured sphere, image" : "sphere, array", maxAngle);
    CHECK(maxAngle > 0.05 && maxAngle < 0.6, "perturbation %g", maxAngle);
  }
  return 0;
}

// The input's field data reaches the output, whether the normals are the input's or computed.
int FieldData()
{
  for (bool computed : { false, true })
  {
    vtkSmartPointer<vtkPolyData> plane = Plane(4, true);
    if (computed)
    {
      plane->GetPointData()->RemoveArray("Normals");
    }
    vtkNew<vtkIntArray> meta;
    meta->SetName("meta");
    meta->InsertNextValue(42);
    plane->GetFieldData()->AddArray(meta);
    vtkNew<vtkBumpNormals> bump;
    bump->SetInputData(plane);
    bump->SetHeightArrayName("h");
    bump->Update();
    CHECK(bump->GetNormalsComputed() == computed, "NormalsComputed");
    vtkDataArray* out = bump->GetOutput()->GetFieldData()->GetArray("meta");
    CHECK(out && out->GetNumberOfTuples() == 1 && out->GetComponent(0, 0) == 42,
      "field data lost (%s normals)", computed ? "computed" : "input");
  }
  return 0;
}

// The surface asked for in pieces: the height image still arrives whole (64 x 64, not the rows of
// one piece), so every piece's normals equal, bit for bit, those of the whole surface.
int Pieces()
{
  vtkNew<vtkRTAnalyticSource> image;
  image->SetWholeExtent(0, 63, 0, 63, 0, 0);
  vtkSmartPointer<vtkPolyData> plane = Plane(16, false);
  vtkNew<vtkBumpNormals> whole;
  whole->SetInputData(plane);
  whole->SetHeightImageConnection(image->GetOutputPort());
  whole->SetBumpScale(0.01);
  whole->Update();
  vtkDataArray* reference = whole->GetOutput()->GetPointData()->GetNormals();
  CHECK(reference && reference->GetNumberOfTuples() == plane->GetNumberOfPoints(), "whole");
  for (int piece = 0; piece < 2; ++piece)
  {
    vtkNew<vtkBumpNormals> bump;
    bump->SetInputData(plane);
    bump->SetHeightImageConnection(image->GetOutputPort());
    bump->SetBumpScale(0.01);
    bump->UpdatePiece(piece, 2, 0);
    int dims[3];
    image->GetOutput()->GetDimensions(dims);
    std::printf("  piece %d of 2: height image %d x %d x %d\n", piece, dims[0], dims[1], dims[2]);
    CHECK(dims[0] == 64 && dims[1] == 64 && dims[2] == 1, "piece %d: image %d x %d x %d", piece,
      dims[0], dims[1], dims[2]);
    CHECK(SameArrays(bump->GetOutput()->GetPointData()->GetNormals(), reference),
      "piece %d: normals differ from the whole surface's", piece);
  }
  return 0;
}

int PrintSelf()
{
  vtkNew<vtkBumpNormals> bump;
  bump->SetHeightArrayName("h");
  bump->SetBumpScale(0.25);
  bump->SetWrapToClamp();
  std::ostringstream os;
  bump->Print(os);
  const std::string s = os.str();
  CHECK(s.find("HeightArrayName: h") != std::string::npos, "%s", s.c_str());
  CHECK(s.find("BumpScale: 0.25") != std::string::npos, "%s", s.c_str());
  CHECK(s.find("Wrap: Clamp") != std::string::npos, "%s", s.c_str());
  CHECK(bump->GetWrap() == vtkBumpNormals::CLAMP, "wrap");
  bump->SetWrap(7);
  CHECK(bump->GetWrap() == vtkBumpNormals::CLAMP, "clamped setter");
  return 0;
}
} // namespace

int main(int argc, char* argv[])
{
  const std::string which = argc > 1 ? argv[1] : "";
  const std::string dir = argc > 2 ? argv[2] : ".";
  const std::map<std::string, std::function<int()>> cases = {
    { "ImageConvergence", ImageConvergence },
    { "ArrayConvergence", ArrayConvergence },
    { "ComputedNormals", ComputedNormals },
    { "ConstantHeight", ConstantHeight },
    { "ScaleZero", ScaleZero },
    { "Png", [&] { return Png(dir); } },
    { "BadInput", BadInput },
    { "Degenerate", Degenerate },
    { "Sphere", Sphere },
    { "Pieces", Pieces },
    { "FieldData", FieldData },
    { "PrintSelf", PrintSelf },
  };
  auto it = cases.find(which);
  if (it == cases.end())
  {
    std::printf("usage: TestBumpNormals <case> [dir]; cases:");
    for (const auto& c : cases)
    {
      std::printf(" %s", c.first.c_str());
    }
    std::printf("\n");
    return 2;
  }
  it->second();
  if (Failures)
  {
    std::printf("%d check(s) failed\n", Failures);
    return 1;
  }
  std::printf("all checks passed\n");
  return 0;
}
