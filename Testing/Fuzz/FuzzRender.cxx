// libFuzzer target (issue 7): bytes -> a mesh, a camera, lights, a material and render settings;
// runs the core renderer (three times: opposite band schedules, and every back face drawn
// instead of the hidden ones skipped) and, when built with the VTK
// module, vtkBoundaryAwareNormals on the same mesh. Crashes, sanitizer reports and these
// oracles fail the run:
//  - Render accepts every size 1..48 and the frame has that size;
//  - Mask is 0 or 1; uncovered pixels hold the background and Depth +inf;
//  - when the scene is finite (and within float range once eye-relative), no NaN or Inf in
//    Intensity and no NaN in Depth; clamped intensities lie in [0,1];
//  - the two band schedules, and drawing every back face, give bit-identical frames;
//  - normals from vtkBoundaryAwareNormals are finite, of unit length or zero, for finite input.
// Byte layout: see Reader below; every read past the end yields zeros, so any input is valid.
#include "Renderer.h"

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#ifdef SCANSHADE_FUZZ_NORMALS
#include "vtkBoundaryAwareNormals.h"
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObject.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#endif

namespace
{
using namespace scanshade;

#define FUZZ_ASSERT(condition)                                                                     \
  do                                                                                               \
  {                                                                                                \
    if (!(condition))                                                                              \
    {                                                                                              \
      std::fprintf(stderr, "%s:%d: oracle failed: %s\n", __FILE__, __LINE__, #condition);          \
      std::abort();                                                                                \
    }                                                                                              \
  } while (0)

struct Reader
{
  const std::uint8_t* Data;
  std::size_t Size;
  std::size_t At = 0;
  bool Finite = true; // every number read so far is finite

  std::uint8_t Byte() { return this->At < this->Size ? this->Data[this->At++] : 0; }
  std::int16_t Short() { return std::int16_t(this->Byte() | (this->Byte() << 8)); }
  /// A number: mostly moderate, sometimes tiny, huge or special, rarely raw bits (NaN, Inf).
  double Number()
  {
    const std::uint8_t kind = this->Byte();
    double value;
    if (kind < 176)
      value = this->Short() / 64.0;
    else if (kind < 216)
      value = this->Short() / 1024.0 * std::pow(10.0, int(this->Byte() % 61) - 30);
    else if (kind < 248)
    {
      static const double specials[] = { 0.0, -0.0, 1.0, -1.0, 0.5, 1e-7, 1e-38, 1e-300, 1e6, -1e6,
        1e9, 1e15, 1e30, -1e30, 3.5e38, 1e300 };
      value = specials[this->Byte() % 16];
    }
    else
    {
      std::uint64_t bits = 0;
      for (int k = 0; k < 8; ++k)
        bits |= std::uint64_t(this->Byte()) << (8 * k);
      std::memcpy(&value, &bits, sizeof value);
    }
    // "Finite" for the oracle: finite and small enough that eye-relative floats stay finite.
    this->Finite = this->Finite && std::isfinite(value) && std::abs(value) < 1e15;
    return value;
  }
  glm::dvec3 Vector() { return { this->Number(), this->Number(), this->Number() }; }
  double Positive(double fallback)
  {
    const double v = std::abs(this->Number());
    return v > 0.0 ? v : fallback;
  }
};

struct Input
{
  TriangleMesh Mesh;
  Scene View;
  RenderSettings Settings;
  bool Finite = true;
  int Weighting = 0;
  double FeatureAngle = 30.0;
  bool Consistency = true, AutoOrient = false, Splitting = true, Labels = false;
};

Input Decode(const std::uint8_t* data, std::size_t size)
{
  Reader r{ data, size };
  Input in;
  const std::uint8_t flags = r.Byte();
  RenderSettings& s = in.Settings;
  s.Mode = ShadingMode(flags % 3);
  s.Interpolate = flags & 4 ? Interpolation::ScreenSpace : Interpolation::PerspectiveCorrect;
  s.ClampIntensity = !(flags & 8);
  s.TwoSidedLighting = !(flags & 16);
  s.BackfaceCulling = flags & 32;
  const bool parallel = flags & 64;
  const bool normals = flags & 128;
  s.Width = 1 + r.Byte() % 48;
  s.Height = 1 + r.Byte() % 48;
  s.Background = float(std::fmod(std::abs(r.Number()), 1.0));

  const glm::dvec3 eye = r.Vector();
  const glm::dvec3 target = r.Vector();
  const double fovy = 1.0 + std::fmod(std::abs(r.Number()), 178.0);
  const double nearPlane = r.Positive(0.1);
  const double farPlane = nearPlane + r.Positive(100.0);
  const double scale = r.Positive(1.0);
  const double aspect = double(s.Width) / s.Height;
  Camera& camera = in.View.View;
  const glm::dvec3 up = glm::length(glm::cross(target - eye, glm::dvec3(0, 1, 0))) > 0.0
    ? glm::dvec3(0, 1, 0)
    : glm::dvec3(1, 0, 0);
  const glm::dmat4 view = glm::lookAt(eye, target, up);
  const glm::dmat4 projection = parallel
    ? glm::ortho(-scale * aspect, scale * aspect, -scale, scale, nearPlane, farPlane)
    : glm::perspective(glm::radians(fovy), aspect, nearPlane, farPlane);
  camera.WorldToClip = projection * view;
  camera.Position = eye;
  const glm::dvec3 direction = target - eye;
  const double length = glm::length(direction);
  camera.ViewDirection = length > 0.0 ? direction / length : glm::dvec3(0, 0, -1);
  camera.Parallel = parallel;
  bool cameraFinite = length > 0.0 && std::isfinite(length);
  for (int c = 0; c < 4; ++c)
    for (int k = 0; k < 4; ++k)
      cameraFinite = cameraFinite && std::isfinite(camera.WorldToClip[c][k]);

  Material& m = in.View.Surface;
  m.ambient = std::fmod(std::abs(r.Number()), 4.0);
  m.diffuse = std::fmod(std::abs(r.Number()), 4.0);
  m.specular = std::fmod(std::abs(r.Number()), 4.0);
  m.shininess = std::abs(r.Number());
  if (!std::isfinite(m.shininess))
    m.shininess = 1e6;

  const int lights = r.Byte() % 4;
  for (int k = 0; k < lights; ++k)
  {
    Light light;
    const std::uint8_t kind = r.Byte();
    light.positional = kind & 1;
    light.position = r.Vector();
    light.direction = r.Vector();
    light.intensity = std::fmod(std::abs(r.Number()), 8.0);
    light.attenuation = { std::abs(r.Number()), std::abs(r.Number()), std::abs(r.Number()) };
    light.coneAngleDegrees = kind & 2 ? std::fmod(std::abs(r.Number()), 180.0) : 180.0;
    light.spotExponent = std::fmod(std::abs(r.Number()), 128.0);
    in.View.Lights.push_back(light);
  }

  const int points = r.Byte() % 65;
  for (int k = 0; k < points; ++k)
    in.Mesh.Points.push_back(r.Vector());
  if (normals)
    for (int k = 0; k < points; ++k)
    {
      const glm::dvec3 n = r.Vector();
      in.Mesh.Normals.emplace_back(float(n.x), float(n.y), float(n.z));
    }
  const int triangles = points ? r.Byte() % 97 : 0;
  for (int k = 0; k < triangles; ++k)
    in.Mesh.Triangles.emplace_back(r.Byte() % points, r.Byte() % points, r.Byte() % points);

  const std::uint8_t options = r.Byte();
  in.Weighting = options % 3;
  in.Consistency = !(options & 4);
  in.AutoOrient = options & 8;
  in.Splitting = !(options & 16);
  in.Labels = options & 32;
  in.FeatureAngle = std::fmod(std::abs(r.Number()), 180.0);
  if (!std::isfinite(in.FeatureAngle))
    in.FeatureAngle = 30.0;
  in.Finite = r.Finite && cameraFinite;
  return in;
}

void CheckFrame(const FrameBuffer& f, const Input& in)
{
  const RenderSettings& s = in.Settings;
  FUZZ_ASSERT(f.Width == s.Width && f.Height == s.Height);
  const std::size_t pixels = std::size_t(s.Width) * s.Height;
  FUZZ_ASSERT(f.Intensity.size() >= pixels && f.Depth.size() >= pixels && f.Mask.size() >= pixels);
  for (std::size_t p = 0; p < pixels; ++p)
  {
    FUZZ_ASSERT(f.Mask[p] <= 1);
    if (!f.Mask[p])
    {
      FUZZ_ASSERT(std::isinf(f.Depth[p]) && f.Depth[p] > 0);
      FUZZ_ASSERT(std::memcmp(&f.Intensity[p], &s.Background, sizeof(float)) == 0);
      continue;
    }
    if (in.Finite)
    {
      FUZZ_ASSERT(std::isfinite(f.Intensity[p]));
      FUZZ_ASSERT(!std::isnan(f.Depth[p]));
      if (s.ClampIntensity)
        FUZZ_ASSERT(f.Intensity[p] >= 0.0f && f.Intensity[p] <= 1.0f);
    }
  }
}

bool SameBits(const FrameBuffer& a, const FrameBuffer& b, std::size_t pixels)
{
  return std::memcmp(a.Intensity.data(), b.Intensity.data(), pixels * sizeof(float)) == 0 &&
    std::memcmp(a.Depth.data(), b.Depth.data(), pixels * sizeof(float)) == 0 &&
    std::memcmp(a.Mask.data(), b.Mask.data(), pixels) == 0;
}

#ifdef SCANSHADE_FUZZ_NORMALS
void RunNormals(const Input& in)
{
  vtkObject::GlobalWarningDisplayOff(); // bad input is reported; that is not a failure here
  vtkNew<vtkPolyData> poly;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const auto& p : in.Mesh.Points)
    points->InsertNextPoint(p.x, p.y, p.z);
  poly->SetPoints(points);
  vtkNew<vtkCellArray> polys;
  for (const auto& t : in.Mesh.Triangles)
  {
    const vtkIdType ids[3] = { vtkIdType(t[0]), vtkIdType(t[1]), vtkIdType(t[2]) };
    polys->InsertNextCell(3, ids);
  }
  poly->SetPolys(polys);
  if (in.Labels)
  {
    vtkNew<vtkIntArray> labels;
    labels->SetName("Region");
    labels->SetNumberOfTuples(polys->GetNumberOfCells());
    for (vtkIdType c = 0; c < labels->GetNumberOfTuples(); ++c)
      labels->SetValue(c, int(in.Mesh.Triangles[c][0] % 3));
    poly->GetCellData()->AddArray(labels);
  }
  vtkNew<vtkBoundaryAwareNormals> filter;
  filter->SetInputData(poly);
  filter->SetWeighting(in.Weighting);
  filter->SetFeatureAngle(in.FeatureAngle);
  filter->SetConsistency(in.Consistency);
  filter->SetAutoOrient(in.AutoOrient);
  filter->SetSplitting(in.Splitting);
  filter->SetComputeCellNormals(true);
  if (in.Labels)
    filter->SetRegionArrayName("Region");
  filter->Update();
  bool inputFinite = true;
  for (const auto& p : in.Mesh.Points)
    inputFinite = inputFinite && std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
  vtkPolyData* out = filter->GetOutput();
  vtkDataArray* normals = out->GetPointData()->GetArray("Normals");
  if (!inputFinite || !normals)
    return;
  for (vtkIdType i = 0; i < normals->GetNumberOfTuples(); ++i)
  {
    double n[3];
    normals->GetTuple(i, n);
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    FUZZ_ASSERT(std::isfinite(length));
    FUZZ_ASSERT(length == 0.0 || std::abs(length - 1.0) < 1e-4);
  }
}
#endif

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const Input in = Decode(data, size);
  Scene scene = in.View;
  scene.Mesh = &in.Mesh;

  Renderer forward;
  FrameBuffer a;
  FUZZ_ASSERT(forward.Render(scene, in.Settings, a));
  CheckFrame(a, in);

  // The same frame with the work handed out in reverse order, one item at a time.
  Renderer backward;
  backward.SetParallelFor(
    [](std::size_t count, const std::function<void(std::size_t, std::size_t)>& body)
    {
      for (std::size_t k = count; k-- > 0;)
        body(k, k + 1);
    },
    2);
  FrameBuffer b;
  FUZZ_ASSERT(backward.Render(scene, in.Settings, b));
  FUZZ_ASSERT(SameBits(a, b, std::size_t(in.Settings.Width) * in.Settings.Height));

  // Every back face drawn, in input order, instead of the hidden ones skipped: the same bits.
  RenderSettings everyBackFace = in.Settings;
  everyBackFace.DrawHiddenBackFaces = true;
  FrameBuffer c;
  FUZZ_ASSERT(forward.Render(scene, everyBackFace, c));
  FUZZ_ASSERT(SameBits(a, c, std::size_t(in.Settings.Width) * in.Settings.Height));

#ifdef SCANSHADE_FUZZ_NORMALS
  RunNormals(in);
#endif
  return 0;
}
