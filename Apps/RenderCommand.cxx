// scanshade render: one scene rendered by vtkScanlineShade into a PNG or VTI file.
// scanshade demo:   the lecture's comparison, flat / Gouraud / Phong on a coarse and a fine sphere.
#include "CommandLine.h"
#include "Commands.h"
#include "ImageIO.h"
#include "MeshIO.h"
#include "VtkErrors.h"

#include "vtkScanlineShade.h"

#include <vtkCamera.h>
#include <vtkCubeSource.h>
#include <vtkImageData.h>
#include <vtkLight.h>
#include <vtkNew.h>
#include <vtkParametricFunctionSource.h>
#include <vtkParametricTorus.h>
#include <vtkPlaneSource.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkTexturedSphereSource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <sys/stat.h>
#include <vector>

namespace scanshade::app
{
namespace
{

// 4096 x 4096 facets, about 33 million triangles: several GB in VTK's arrays and the renderer's.
// VTK aborts the process when a source cannot allocate its cells, so the cap is the guard.
constexpr int kMaxResolution = 4096;

struct LightOption
{
  bool Positional;
  std::array<double, 3> Vector; // position, or the direction the light travels
  double Intensity;
};

struct RenderOptions
{
  std::string Input;
  std::string Source = "sphere";
  int Resolution = 64;
  std::array<int, 2> Size = { 512, 512 };
  std::string Mode = "phong";
  std::string Interpolation = "perspective";
  std::optional<std::array<double, 3>> CameraPosition, FocalPoint, ViewUp;
  std::optional<double> ViewAngle;
  std::vector<LightOption> Lights;
  double Ambient = 0.1;
  double Kd = 0.7;
  double Ks = 0.3;
  double Shininess = 30.0;
  std::string AttenuationLaw = "none";
  double AttenuationK = 1.0;
  std::string Normals = "input";
  double FeatureAngle = 30.0;
  std::string RegionArray;
  std::string BumpMap;
  double BumpScale = 1.0;
  std::string BumpArray;
  bool BumpPerPixel = true;
  double Background = 0.0;
  bool Clamp = true;
  int Threads = 0;
  int Repeat = 1;
  bool Stats = false;
  std::string Output;
};

std::array<double, 3> Vector3(const std::string& text, const std::string& option)
{
  std::array<double, 4> values{};
  ParseNumberList(text, option, false, values);
  return { values[0], values[1], values[2] };
}

LightOption ParseLight(const std::string& text, const std::string& option, bool positional)
{
  std::array<double, 4> values{ 0.0, 0.0, 0.0, 1.0 };
  ParseNumberList(text, option, true, values);
  if (values[3] < 0.0)
  {
    throw UsageError(option + " intensity must not be negative, got " + text);
  }
  if (!positional && values[0] == 0.0 && values[1] == 0.0 && values[2] == 0.0)
  {
    throw UsageError(option + " needs a non-zero direction");
  }
  return { positional, { values[0], values[1], values[2] }, values[3] };
}

RenderOptions ParseRenderOptions(int argc, char** argv, int first, bool needOutput)
{
  RenderOptions o;
  ArgumentCursor args(argc, argv, first);
  bool sourceGiven = false;
  while (!args.Done())
  {
    const std::string option = args.Next();
    if (option == "--input")
      o.Input = args.Value(option);
    else if (option == "--source")
    {
      o.Source = ParseChoice(args.Value(option), option, { "sphere", "torus", "cube", "plane" });
      sourceGiven = true;
    }
    else if (option == "--resolution")
      o.Resolution = ParseInteger(args.Value(option), option, 3, kMaxResolution);
    else if (option == "--size")
      o.Size = ParseImageSize(args.Value(option), option);
    else if (option == "--mode")
      o.Mode = ParseChoice(args.Value(option), option, { "flat", "gouraud", "phong" });
    else if (option == "--interpolation")
      o.Interpolation = ParseChoice(args.Value(option), option, { "perspective", "screen" });
    else if (option == "--camera-position")
      o.CameraPosition = Vector3(args.Value(option), option);
    else if (option == "--focal-point")
      o.FocalPoint = Vector3(args.Value(option), option);
    else if (option == "--view-up")
      o.ViewUp = Vector3(args.Value(option), option);
    else if (option == "--view-angle")
    {
      o.ViewAngle = ParseNumber(args.Value(option), option);
      if (!(*o.ViewAngle > 0.0 && *o.ViewAngle < 180.0))
        throw UsageError("--view-angle must lie strictly between 0 and 180 degrees");
    }
    else if (option == "--light")
      o.Lights.push_back(ParseLight(args.Value(option), option, true));
    else if (option == "--directional-light")
      o.Lights.push_back(ParseLight(args.Value(option), option, false));
    else if (option == "--ambient")
      o.Ambient = ParseNumber(args.Value(option), option);
    else if (option == "--kd")
      o.Kd = ParseNumber(args.Value(option), option);
    else if (option == "--ks")
      o.Ks = ParseNumber(args.Value(option), option);
    else if (option == "--shininess")
      o.Shininess = ParseNumber(args.Value(option), option);
    else if (option == "--attenuation")
      o.AttenuationLaw =
        ParseChoice(args.Value(option), option, { "none", "lecture", "inverse-square" });
    else if (option == "--attenuation-k")
      o.AttenuationK = ParseNumber(args.Value(option), option);
    else if (option == "--normals")
      o.Normals = ParseChoice(args.Value(option), option, { "input", "averaged", "face" });
    else if (option == "--feature-angle")
    {
      o.FeatureAngle = ParseNumber(args.Value(option), option);
      if (o.FeatureAngle < 0.0 || o.FeatureAngle > 180.0)
        throw UsageError("--feature-angle must lie between 0 and 180 degrees");
    }
    else if (option == "--region-array")
      o.RegionArray = args.Value(option);
    else if (option == "--bump-map")
      o.BumpMap = args.Value(option);
    else if (option == "--bump-scale")
      o.BumpScale = ParseNumber(args.Value(option), option);
    else if (option == "--bump-array")
      o.BumpArray = args.Value(option);
    else if (option == "--bump-per-vertex")
      o.BumpPerPixel = false;
    else if (option == "--background")
      o.Background = ParseNumber(args.Value(option), option);
    else if (option == "--no-clamp")
      o.Clamp = false;
    else if (option == "--threads")
      o.Threads = ParseInteger(args.Value(option), option, 0, 1024);
    else if (option == "--repeat")
      o.Repeat = ParseInteger(args.Value(option), option, 1, 100000);
    else if (option == "--stats")
      o.Stats = true;
    else if (option == "-o" || option == "--output")
      o.Output = args.Value(option);
    else
      throw UsageError("unknown option '" + option + "' (see scanshade render --help)");
  }
  for (const auto& [name, value] :
    { std::pair<const char*, double>{ "--ambient", o.Ambient }, { "--kd", o.Kd }, { "--ks", o.Ks },
      { "--shininess", o.Shininess }, { "--attenuation-k", o.AttenuationK } })
  {
    if (value < 0.0)
      throw UsageError(std::string(name) + " must not be negative");
  }
  if (!o.BumpMap.empty() && !o.BumpArray.empty())
    throw UsageError("give --bump-map or --bump-array, not both");
  if (!o.BumpMap.empty() && !HasExtension(o.BumpMap, ".png") && !HasExtension(o.BumpMap, ".vti"))
    throw UsageError("--bump-map must be a .png or .vti image: '" + o.BumpMap + "'");
  if (!o.Input.empty() && sourceGiven)
    throw UsageError("give --input or --source, not both");
  if (needOutput && o.Output.empty())
    throw UsageError("no output file: add -o OUT.png or -o OUT.vti");
  if (!o.Output.empty() && !HasExtension(o.Output, ".png") && !HasExtension(o.Output, ".vti"))
    throw UsageError("the output must end in .png or .vti: '" + o.Output + "'");
  return o;
}

vtkSmartPointer<vtkPolyData> BuiltInSource(const std::string& source, int resolution, bool textured)
{
  vtkSmartPointer<vtkPolyData> mesh;
  if (source == "sphere" && textured)
  {
    // For a bump map: VTK's textured sphere (same radius, (u,v) = longitude, latitude, a seam
    // of duplicated points at u = 0 and 1). vtkSphereSource has no texture coordinates.
    vtkNew<vtkTexturedSphereSource> sphere;
    sphere->SetRadius(0.5);
    sphere->SetThetaResolution(resolution);
    sphere->SetPhiResolution(resolution);
    sphere->Update();
    mesh = sphere->GetOutput();
  }
  else if (source == "sphere")
  {
    vtkNew<vtkSphereSource> sphere; // VTK's defaults: centre 0, radius 0.5, analytic normals
    sphere->SetThetaResolution(resolution);
    sphere->SetPhiResolution(resolution);
    sphere->Update();
    mesh = sphere->GetOutput();
  }
  else if (source == "torus")
  {
    vtkNew<vtkParametricTorus> torus; // ring radius 1, cross-section radius 0.5
    vtkNew<vtkParametricFunctionSource> surface;
    surface->SetParametricFunction(torus);
    surface->SetUResolution(resolution);
    surface->SetVResolution(resolution);
    surface->GenerateTextureCoordinatesOn();
    surface->Update();
    mesh = surface->GetOutput();
  }
  else if (source == "cube")
  {
    vtkNew<vtkCubeSource> cube; // unit cube at the origin, one normal per face
    cube->Update();
    mesh = cube->GetOutput();
  }
  else
  {
    vtkNew<vtkPlaneSource> plane; // unit square in z = 0, normal +z
    plane->SetResolution(resolution, resolution);
    plane->Update();
    mesh = plane->GetOutput();
  }
  return mesh;
}

// v scaled to a largest component of 1 (NaN components if it has an infinite one): lengths and
// cross products of huge or tiny coordinates then neither overflow nor underflow.
std::array<double, 3> Scaled(const std::array<double, 3>& v)
{
  const double largest = std::max({ std::abs(v[0]), std::abs(v[1]), std::abs(v[2]) });
  return { v[0] / largest, v[1] / largest, v[2] / largest };
}

// Whether two scaled, non-zero vectors are within 1e-9 radians of parallel:
// |a x b| = |a| |b| sin(angle).
bool Parallel(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  std::array<double, 3> cross;
  for (int k = 0; k < 3; ++k)
    cross[k] = a[(k + 1) % 3] * b[(k + 2) % 3] - a[(k + 2) % 3] * b[(k + 1) % 3];
  return std::hypot(cross[0], cross[1], cross[2]) <=
    1e-9 * std::hypot(a[0], a[1], a[2]) * std::hypot(b[0], b[1], b[2]);
}

// A camera built from the options, starting from VTK's reset camera on the bounds.
vtkSmartPointer<vtkCamera> MakeCamera(const RenderOptions& o, vtkPolyData* mesh)
{
  if (!o.CameraPosition && !o.FocalPoint && !o.ViewUp && !o.ViewAngle)
    return nullptr; // vtkScanlineShade resets its own camera on the bounds
  auto camera = vtkSmartPointer<vtkCamera>::New();
  vtkNew<vtkRenderer> renderer;
  renderer->SetAspect(double(o.Size[0]) / o.Size[1], 1.0);
  renderer->SetActiveCamera(camera);
  double bounds[6];
  mesh->GetBounds(bounds);
  if (o.ViewAngle)
    camera->SetViewAngle(*o.ViewAngle);
  renderer->ResetCamera(bounds);
  // Checked before vtkCamera sees them: it moves a focal point that coincides with the
  // position by 1e-20 instead of refusing it.
  std::array<double, 3> position, focal, up;
  camera->GetPosition(position.data());
  camera->GetFocalPoint(focal.data());
  camera->GetViewUp(up.data());
  position = o.CameraPosition.value_or(position);
  focal = o.FocalPoint.value_or(focal);
  up = o.ViewUp.value_or(up);
  if (position == focal)
    throw UsageError("the camera position and the focal point coincide");
  const std::array<double, 3> direction =
    Scaled({ focal[0] - position[0], focal[1] - position[1], focal[2] - position[2] });
  if (!std::isfinite(direction[0] + direction[1] + direction[2])) // NaN from an infinite one
    throw UsageError("the camera position and focal point are too far apart");
  if (up == std::array<double, 3>{ 0.0, 0.0, 0.0 })
    throw UsageError("--view-up must not be zero");
  if (Parallel(direction, Scaled(up)))
  {
    if (o.ViewUp)
      throw UsageError("--view-up must not be parallel to the view direction");
    // The reset camera's up (0,1,0) along a view from above or below: the axis the view is
    // least along instead, as a user looking straight down would expect some up.
    int least = 0;
    for (int k = 1; k < 3; ++k)
      least = std::abs(direction[k]) < std::abs(direction[least]) ? k : least;
    up = { 0.0, 0.0, 0.0 };
    up[least] = 1.0;
  }
  camera->SetFocalPoint(focal.data());
  camera->SetPosition(position.data());
  camera->SetViewUp(up.data());
  camera->OrthogonalizeViewUp();
  renderer->ResetCameraClippingRange(bounds);
  return camera;
}

void Configure(vtkScanlineShade* shade, const RenderOptions& o)
{
  shade->SetImageSize(o.Size[0], o.Size[1]);
  shade->SetShadingMode(o.Mode == "flat" ? VTK_FLAT
      : o.Mode == "gouraud"              ? VTK_GOURAUD
                                         : VTK_PHONG);
  shade->SetPerspectiveCorrect(o.Interpolation == "perspective");
  shade->SetAmbient(o.Ambient);
  shade->SetDiffuse(o.Kd);
  shade->SetSpecular(o.Ks);
  shade->SetSpecularPower(o.Shininess);
  shade->SetAttenuationMode(o.AttenuationLaw == "lecture" ? vtkScanlineShade::ATTENUATION_LECTURE
      : o.AttenuationLaw == "inverse-square" ? vtkScanlineShade::ATTENUATION_INVERSE_SQUARE
                                             : vtkScanlineShade::ATTENUATION_NONE);
  shade->SetAttenuationK(o.AttenuationK);
  shade->SetNormalsSource(o.Normals == "averaged" ? vtkScanlineShade::NORMALS_AVERAGED
      : o.Normals == "face"                       ? vtkScanlineShade::NORMALS_FACE
                                                  : vtkScanlineShade::NORMALS_INPUT);
  shade->SetFeatureAngle(o.FeatureAngle);
  shade->SetRegionArrayName(o.RegionArray.empty() ? nullptr : o.RegionArray.c_str());
  if (!o.BumpMap.empty())
    shade->SetBumpMapData(ReadImage(o.BumpMap));
  shade->SetBumpScale(o.BumpScale);
  shade->SetBumpPerPixel(o.BumpPerPixel);
  shade->SetBumpArrayName(o.BumpArray.empty() ? nullptr : o.BumpArray.c_str());
  shade->SetBackground(o.Background);
  shade->SetClampIntensity(o.Clamp);
  shade->SetNumberOfThreads(o.Threads);
  for (const LightOption& l : o.Lights)
  {
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    light->SetIntensity(l.Intensity);
    if (l.Positional)
    {
      light->PositionalOn();
      light->SetConeAngle(180.0); // a point light, not VTK's default 30-degree spot
      light->SetPosition(l.Vector.data());
      light->SetFocalPoint(0.0, 0.0, 0.0);
    }
    else
    {
      // vtkLight's direction is focal point minus position.
      light->PositionalOff();
      light->SetPosition(-l.Vector[0], -l.Vector[1], -l.Vector[2]);
      light->SetFocalPoint(0.0, 0.0, 0.0);
    }
    shade->AddLight(light);
  }
}

double Median(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

struct RenderResult
{
  std::vector<double> Milliseconds;
  std::array<std::vector<double>, 4> StageMilliseconds;
};

vtkSmartPointer<vtkPolyData> LoadMesh(const RenderOptions& o)
{
  vtkSmartPointer<vtkPolyData> mesh =
    o.Input.empty() ? BuiltInSource(o.Source, o.Resolution, !o.BumpMap.empty()) : ReadMesh(o.Input);
  if (!mesh || mesh->GetNumberOfPolys() + mesh->GetNumberOfStrips() == 0)
    throw RunError("the mesh has no polygons or strips to render");
  return mesh;
}

// Renders o.Repeat times; the image stays in shade's output.
RenderResult Render(
  vtkScanlineShade* shade, vtkPolyData* mesh, const RenderOptions& o, CapturingOutputWindow* errors)
{
  Configure(shade, o);
  shade->SetCamera(MakeCamera(o, mesh));
  shade->SetInputData(mesh);
  RenderResult result;
  for (int r = 0; r < o.Repeat; ++r)
  {
    shade->Modified();
    errors->Clear();
    const auto start = std::chrono::steady_clock::now();
    shade->Update();
    const auto end = std::chrono::steady_clock::now();
    vtkImageData* image = shade->GetOutput();
    if (!errors->GetLastError().empty() || image->GetNumberOfPoints() == 0)
      throw RunError(errors->GetLastError().empty() ? "rendering failed" : errors->GetLastError());
    result.Milliseconds.push_back(std::chrono::duration<double, std::milli>(end - start).count());
    double stages[4];
    shade->GetLastStageMilliseconds(stages);
    for (int k = 0; k < 4; ++k)
      result.StageMilliseconds[k].push_back(stages[k]);
  }
  return result;
}

std::string StatsJson(vtkScanlineShade* shade, const RenderOptions& o, const RenderResult& r)
{
  std::ostringstream json;
  json << std::fixed << std::setprecision(3);
  json << "{\"render_ms_median\": " << Median(r.Milliseconds)
       << ", \"render_ms_min\": " << *std::min_element(r.Milliseconds.begin(), r.Milliseconds.end())
       << ", \"repeat\": " << o.Repeat;
  const char* stageNames[4] = { "setup_ms", "binning_ms", "raster_ms", "shading_ms" };
  for (int k = 0; k < 4; ++k)
    json << ", \"" << stageNames[k] << "\": " << Median(r.StageMilliseconds[k]);
  json << ", \"triangles\": " << shade->GetLastNumberOfTriangles()
       << ", \"pixels_shaded\": " << shade->GetLastNumberOfShadedPixels()
       << ", \"back_faces_skipped\": " << shade->GetLastNumberOfSkippedBackFaces()
       << ", \"threads\": " << shade->GetLastNumberOfThreads() << ", \"width\": " << o.Size[0]
       << ", \"height\": " << o.Size[1] << ", \"mode\": \"" << o.Mode << "\", \"interpolation\": \""
       << o.Interpolation << "\", \"terms\": [";
  std::istringstream terms(shade->GetLastTerms());
  std::string term;
  for (bool first = true; std::getline(terms, term, ','); first = false)
    json << (first ? "" : ", ") << "\"" << term << "\"";
  json << "], \"kernel\": \"" << shade->GetLastKernel() << "\"}";
  return json.str();
}

} // namespace

void PrintRenderHelp()
{
  std::cout <<
    R"(usage: scanshade render [options] -o OUT.(png|vti)

Renders a mesh on the CPU with the lecture's flat, Gouraud or Phong shading.

Scene
  --input FILE              a mesh: .vtp .vtk .stl .ply .obj
  --source NAME             sphere (default) | torus | cube | plane, with VTK's defaults
  --resolution N            tessellation of the source (default 64, at most 4096; sphere:
                            theta and phi)
Image and camera
  --size WxH                image size in pixels (default 512x512; cap 16384x16384)
  --camera-position x,y,z   --focal-point x,y,z   --view-up x,y,z   --view-angle DEG
                            (default: VTK's reset camera on the bounds, looking down -z)
Shading
  --mode flat|gouraud|phong            (default phong)
  --interpolation perspective|screen   perspective-correct or the lecture's 2D shortcut
  --normals input|averaged|face        vertex normals for Gouraud/Phong (default input: the
                                       input's, or averaged where it has none)
  --feature-angle DEG       averaged normals: edges sharper than DEG separate surfaces (default 30)
  --region-array NAME       averaged normals: an integer cell array of surface labels
Bump mapping (Blinn)
  --bump-map FILE.(png|vti) a height image through the texture coordinates: per pixel in phong
                            mode, per facet in flat, per vertex in gouraud (--source sphere
                            then is VTK's textured sphere); heights are the image's values
  --bump-scale S            heights times S (default 1; an 8-bit PNG holds 0..255)
  --bump-per-vertex         apply --bump-map per vertex in every mode (vtkBumpNormals)
  --bump-array NAME         a point-data height array, applied per vertex
Lights (with none, a headlight)
  --light x,y,z[,I]              positional light at x,y,z of intensity I (default 1)
  --directional-light dx,dy,dz[,I]  a light travelling along dx,dy,dz
  --attenuation none|lecture|inverse-square   positional lights: 1, 1/(K+d), 1/d^2 (default none)
  --attenuation-k K              the lecture's K (default 1)
Material (I = ambient + sum Ii [kd n.s + ks (v.r)^t] att)
  --ambient A   the product Ia*ka (default 0.1)      --kd KD      (default 0.7)
  --ks KS       (default 0.3)                        --shininess T (default 30)
Output
  --background B    background intensity (default 0)
  --no-clamp        keep intensities above 1 (VTI output; PNG always clamps)
  --threads N       rendering threads (default: vtkSMPTools' default, VTK_SMP_MAX_THREADS)
  --repeat N        render N times (for timing)
  --stats           print one JSON line of figures as the last line of stdout
  -o OUT            .png (8-bit grey) or .vti (Intensity, Depth, Mask as float/uint8)
)";
}

int RunRender(int argc, char** argv)
{
  const RenderOptions o = ParseRenderOptions(argc, argv, 2, true);
  CapturingOutputWindow* errors = CapturingOutputWindow::Install();
  vtkSmartPointer<vtkPolyData> mesh = LoadMesh(o);
  vtkNew<vtkScanlineShade> shade;
  const RenderResult result = Render(shade, mesh, o, errors);
  WriteImage(shade->GetOutput(), o.Output);
  std::cout << "wrote " << o.Output << " (" << o.Size[0] << "x" << o.Size[1] << ", " << o.Mode
            << ", " << shade->GetLastNumberOfTriangles() << " triangles, " << std::fixed
            << std::setprecision(2) << Median(result.Milliseconds) << " ms median of " << o.Repeat
            << ")\n";
  if (o.Stats)
    std::cout << StatsJson(shade, o, result) << std::endl;
  return 0;
}

int RunDemo(int argc, char** argv)
{
  std::string directory = "scanshade-demo";
  std::array<int, 2> size = { 800, 800 };
  ArgumentCursor args(argc, argv, 2);
  while (!args.Done())
  {
    const std::string option = args.Next();
    if (option == "--output-dir")
      directory = args.Value(option);
    else if (option == "--size")
      size = ParseImageSize(args.Value(option), option);
    else
      throw UsageError("unknown option '" + option + "' (demo takes --output-dir DIR, --size WxH)");
  }
  ::mkdir(directory.c_str(), 0755);
  struct stat info;
  if (::stat(directory.c_str(), &info) != 0 || !S_ISDIR(info.st_mode))
    throw RunError("cannot create the directory '" + directory + "'");
  CapturingOutputWindow* errors = CapturingOutputWindow::Install();
  std::cout << "The lecture's comparison: a sphere lit by a positional light above left, "
               "ambient 0.1, kd 0.7, ks 0.3, t 30, "
            << size[0] << "x" << size[1] << " pixels\n";
  for (int resolution : { 12, 96 })
  {
    for (const char* mode : { "flat", "gouraud", "phong" })
    {
      RenderOptions o;
      o.Source = "sphere";
      o.Resolution = resolution;
      o.Size = size;
      o.Mode = mode;
      o.Repeat = 5;
      // From the side, so the coarse sphere's latitude bands show their Mach bands.
      o.CameraPosition = std::array<double, 3>{ 1.2, -2.2, 1.0 };
      o.FocalPoint = std::array<double, 3>{ 0.0, 0.0, 0.0 };
      o.ViewUp = std::array<double, 3>{ 0.0, 0.0, 1.0 };
      o.Lights.push_back({ true, { -1.5, -2.0, 3.0 }, 1.0 });
      o.Output = directory + "/sphere-" + std::to_string(resolution) + "-" + mode + ".png";
      vtkNew<vtkScanlineShade> shade;
      const RenderResult result = Render(shade, LoadMesh(o), o, errors);
      WriteImage(shade->GetOutput(), o.Output);
      std::cout << "  " << std::left << std::setw(40) << o.Output << std::right << std::setw(7)
                << shade->GetLastNumberOfTriangles() << " triangles  " << std::fixed
                << std::setprecision(2) << std::setw(8) << Median(result.Milliseconds)
                << " ms (median of 5)\n";
    }
  }
  return 0;
}

} // namespace scanshade::app
