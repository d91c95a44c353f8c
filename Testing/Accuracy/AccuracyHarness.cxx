#include "AccuracyHarness.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkLight.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSMPTools.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>

namespace scanshade
{
namespace accuracy
{

using Clock = std::chrono::steady_clock;

void ConfigureVtkCamera(vtkCamera* camera, const CameraSpec& spec)
{
  camera->SetPosition(spec.Position.x, spec.Position.y, spec.Position.z);
  camera->SetFocalPoint(spec.FocalPoint.x, spec.FocalPoint.y, spec.FocalPoint.z);
  camera->SetViewUp(spec.ViewUp.x, spec.ViewUp.y, spec.ViewUp.z);
  camera->SetViewAngle(spec.ViewAngle);
  camera->SetClippingRange(spec.Near, spec.Far);
  camera->OrthogonalizeViewUp();
}

Camera MakeCamera(const CameraSpec& spec, int width, int height)
{
  vtkNew<vtkCamera> vtkcamera;
  ConfigureVtkCamera(vtkcamera, spec);
  Camera camera;
  vtkMatrix4x4* m =
    vtkcamera->GetCompositeProjectionTransformMatrix(double(width) / height, -1.0, 1.0);
  for (int row = 0; row < 4; ++row)
  {
    for (int column = 0; column < 4; ++column)
    {
      camera.WorldToClip[column][row] = m->GetElement(row, column); // glm is column-major
    }
  }
  const double* position = vtkcamera->GetPosition();
  const double* direction = vtkcamera->GetDirectionOfProjection();
  camera.Position = glm::dvec3(position[0], position[1], position[2]);
  camera.ViewDirection = glm::dvec3(direction[0], direction[1], direction[2]);
  camera.Parallel = false;
  return camera;
}

bool WritePng(const std::string& path, const std::vector<float>& intensity, int width, int height)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(width, height, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* data = static_cast<unsigned char*>(image->GetScalarPointer());
  for (std::size_t p = 0; p < intensity.size(); ++p)
  {
    data[p] = static_cast<unsigned char>(
      std::lround(255.0f * std::min(std::max(intensity[p], 0.0f), 1.0f)));
  }
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(image);
  writer->Write();
  return writer->GetErrorCode() == 0;
}

double Median(std::vector<double> values)
{
  if (values.empty())
  {
    return 0.0;
  }
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

CoreHarness::CoreHarness(int threads)
  : Threads(std::max(1, threads))
{
  // ParaView's VTK defaults to the Sequential backend: choose the threaded one explicitly.
  vtkSMPTools::SetBackend("STDThread");
  vtkSMPTools::Initialize(this->Threads);
  this->Core.SetParallelFor(
    [](std::size_t count, const std::function<void(std::size_t, std::size_t)>& body)
    {
      vtkSMPTools::For(0, static_cast<vtkIdType>(count),
        [&body](vtkIdType begin, vtkIdType end) { body(std::size_t(begin), std::size_t(end)); });
    },
    this->Threads);
}

Timing CoreHarness::Render(const Scene& scene, const RenderSettings& settings, int repeats)
{
  Timing timing;
  timing.Repeats = std::max(1, repeats);
  this->Core.Render(scene, settings, this->Frame); // warm-up: buffers sized, threads started
  std::vector<double> ms;
  for (int k = 0; k < timing.Repeats; ++k)
  {
    const Clock::time_point start = Clock::now();
    this->Core.Render(scene, settings, this->Frame);
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
  }
  timing.MedianMs = Median(ms);
  timing.MinMs = *std::min_element(ms.begin(), ms.end());
  return timing;
}

struct VtkOpenGLHarness::Internals
{
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkActor> Actor;
  vtkNew<vtkPolyDataMapper> Mapper;
  vtkNew<vtkPolyData> Data;
  int Width = 640, Height = 480;
};

VtkOpenGLHarness::VtkOpenGLHarness()
  : D(new Internals)
{
  D->Window->SetOffScreenRendering(1);
  D->Window->SetMultiSamples(0);
  D->Window->SetSize(D->Width, D->Height);
  D->Window->AddRenderer(D->Renderer);
  D->Renderer->SetBackground(0.0, 0.0, 0.0);
  D->Renderer->SetAmbient(1.0, 1.0, 1.0);
  D->Renderer->SetTwoSidedLighting(true);
  D->Renderer->AutomaticLightCreationOff();
  D->Renderer->SetUseFXAA(false);
  D->Mapper->SetInputData(D->Data);
  D->Mapper->ScalarVisibilityOff();
  D->Actor->SetMapper(D->Mapper);
  D->Renderer->AddActor(D->Actor);
}

VtkOpenGLHarness::~VtkOpenGLHarness() = default;

bool VtkOpenGLHarness::Available()
{
  const char* display = std::getenv("DISPLAY");
  return display && *display;
}

void VtkOpenGLHarness::SetSize(int width, int height)
{
  D->Width = width;
  D->Height = height;
  D->Window->SetSize(width, height);
}

void VtkOpenGLHarness::SetMesh(const TriangleMesh& mesh)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(vtkIdType(mesh.Points.size()));
  for (std::size_t i = 0; i < mesh.Points.size(); ++i)
  {
    points->SetPoint(vtkIdType(i), mesh.Points[i].x, mesh.Points[i].y, mesh.Points[i].z);
  }
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(vtkIdType(mesh.Normals.size()));
  for (std::size_t i = 0; i < mesh.Normals.size(); ++i)
  {
    normals->SetTypedTuple(vtkIdType(i), &mesh.Normals[i].x);
  }
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(vtkIdType(mesh.Triangles.size()), 3 * vtkIdType(mesh.Triangles.size()));
  for (const glm::u32vec3& t : mesh.Triangles)
  {
    const vtkIdType ids[3] = { vtkIdType(t[0]), vtkIdType(t[1]), vtkIdType(t[2]) };
    polys->InsertNextCell(3, ids);
  }
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetPolys(polys);
  data->GetPointData()->SetNormals(normals);
  D->Data->ShallowCopy(data);
  D->Data->Modified();
}

void VtkOpenGLHarness::SetScene(const CameraSpec& camera, const std::vector<Light>& lights,
  const Material& material, ShadingMode mode)
{
  ConfigureVtkCamera(D->Renderer->GetActiveCamera(), camera);
  D->Renderer->RemoveAllLights();
  for (const Light& light : lights)
  {
    vtkNew<vtkLight> l;
    l->SetLightTypeToSceneLight();
    l->SetPositional(light.positional);
    l->SetPosition(light.position.x, light.position.y, light.position.z);
    const glm::dvec3 focal = light.position + light.direction;
    l->SetFocalPoint(focal.x, focal.y, focal.z);
    l->SetConeAngle(light.coneAngleDegrees);
    l->SetAttenuationValues(
      light.attenuation.constant, light.attenuation.linear, light.attenuation.quadratic);
    l->SetColor(1.0, 1.0, 1.0);
    l->SetIntensity(light.intensity);
    D->Renderer->AddLight(l);
  }
  vtkProperty* property = D->Actor->GetProperty();
  property->SetColor(1.0, 1.0, 1.0);
  property->SetAmbient(material.ambient);
  property->SetDiffuse(material.diffuse);
  property->SetSpecular(material.specular);
  property->SetSpecularColor(1.0, 1.0, 1.0);
  property->SetSpecularPower(material.shininess);
  switch (mode)
  {
    case ShadingMode::Flat:
      property->SetInterpolationToFlat();
      break;
    case ShadingMode::Gouraud:
      property->SetInterpolationToGouraud();
      break;
    case ShadingMode::Phong:
      property->SetInterpolationToPhong();
      break;
  }
}

Timing VtkOpenGLHarness::Render(
  int repeats, std::vector<float>& intensity, std::vector<std::uint8_t>& mask)
{
  Timing timing;
  timing.Repeats = std::max(1, repeats);
  D->Window->Render(); // warm-up: shaders compiled, buffers uploaded
  D->Window->WaitForCompletion();
  std::vector<double> ms;
  for (int k = 0; k < timing.Repeats; ++k)
  {
    const Clock::time_point start = Clock::now();
    D->Window->Render();
    D->Window->WaitForCompletion();
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
  }
  timing.MedianMs = Median(ms);
  timing.MinMs = *std::min_element(ms.begin(), ms.end());

  const int w = D->Width, h = D->Height;
  vtkNew<vtkFloatArray> rgba;
  D->Window->GetRGBAPixelData(0, 0, w - 1, h - 1, 0, rgba, 0);
  std::vector<float> depth(std::size_t(w) * h);
  D->Window->GetZbufferData(0, 0, w - 1, h - 1, depth.data());
  intensity.assign(std::size_t(w) * h, 0.0f);
  mask.assign(std::size_t(w) * h, 0);
  if (rgba->GetNumberOfTuples() != vtkIdType(w) * h || rgba->GetNumberOfComponents() != 4)
  {
    return timing; // the read-back failed: an empty image
  }
  const float* c = rgba->GetPointer(0);
  for (std::size_t p = 0; p < intensity.size(); ++p)
  {
    intensity[p] = 0.2126f * c[4 * p] + 0.7152f * c[4 * p + 1] + 0.0722f * c[4 * p + 2];
    mask[p] = depth[p] < 1.0f ? 1 : 0;
  }
  return timing;
}

std::string VtkOpenGLHarness::Describe() const
{
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(D->Window);
  if (!window)
  {
    return "unknown";
  }
  D->Window->Render();
  return window->ReportCapabilities();
}

} // namespace accuracy
} // namespace scanshade
