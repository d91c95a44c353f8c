#include "vtkScanlineShade.h"

#include "vtkScanlineRenderBridge.h"

#include <vtkBoundingBox.h>
#include <vtkCamera.h>
#include <vtkCompositeDataSet.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkLight.h>
#include <vtkLightCollection.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStreamingDemandDrivenPipeline.h>

#include <algorithm>

vtkStandardNewMacro(vtkScanlineShade);
vtkCxxSetObjectMacro(vtkScanlineShade, Camera, vtkCamera);

vtkScanlineShade::vtkScanlineShade()
  : Lights(vtkLightCollection::New())
  , Bridge(new scanshade::RenderBridge)
{
  this->SetNumberOfInputPorts(2); // 0: the surface; 1 (optional): a bump height image
}

void vtkScanlineShade::SetBumpMapData(vtkImageData* image)
{
  this->SetInputData(1, image);
}

vtkScanlineShade::~vtkScanlineShade()
{
  this->SetCamera(nullptr);
  this->SetRegionArrayName(nullptr);
  this->SetBumpArrayName(nullptr);
  this->Lights->Delete();
}

void vtkScanlineShade::AddLight(vtkLight* light)
{
  this->Lights->AddItem(light);
  this->Modified();
}

void vtkScanlineShade::RemoveAllLights()
{
  this->Lights->RemoveAllItems();
  this->Modified();
}

vtkMTimeType vtkScanlineShade::GetMTime()
{
  vtkMTimeType time = std::max(this->Superclass::GetMTime(), this->Lights->GetMTime());
  if (this->Camera)
  {
    time = std::max(time, this->Camera->GetMTime());
  }
  vtkCollectionSimpleIterator it;
  this->Lights->InitTraversal(it);
  while (vtkLight* light = this->Lights->GetNextLight(it))
  {
    time = std::max(time, light->GetMTime());
  }
  return time;
}

int vtkScanlineShade::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCompositeDataSet");
  return 1;
}

int vtkScanlineShade::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int extent[6] = { 0, this->ImageSize[0] - 1, 0, this->ImageSize[1] - 1, 0, 0 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  const double spacing[3] = { 1.0, 1.0, 1.0 };
  const double origin[3] = { 0.0, 0.0, 0.0 };
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, 1);
  return 1;
}

int vtkScanlineShade::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // The bump map is sampled anywhere: ask for all of it (as vtkProbeFilter asks for its source),
  // not for the output's extent nor for the piece the surface is asked for.
  if (vtkInformation* bumpInfo = inputVector[1]->GetInformationObject(0))
  {
    bumpInfo->Remove(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT());
    if (bumpInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
    {
      bumpInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
        bumpInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
    }
    bumpInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
    bumpInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
    bumpInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
  }
  return 1;
}

bool vtkScanlineShade::InputPointBounds(vtkDataObject* input, double bounds[6])
{
  vtkBoundingBox box;
  scanshade::ForEachVisibleLeaf(input, nullptr,
    [&box](vtkPolyData* leaf, unsigned int)
    {
      if (leaf->GetPoints() && leaf->GetNumberOfPoints() > 0)
      {
        double leafBounds[6];
        leaf->GetPoints()->GetBounds(leafBounds);
        box.AddBounds(leafBounds);
      }
      return true;
    });
  if (!box.IsValid())
  {
    return false;
  }
  box.GetBounds(bounds);
  return true;
}

int vtkScanlineShade::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  vtkImageData* bumpMap = vtkImageData::GetData(inputVector[1], 0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  if (!this->Render(input, bumpMap, output))
  {
    output->Initialize(); // bad input: an empty image, never a partial one
  }
  return 1;
}

bool vtkScanlineShade::Render(vtkDataObject* input, vtkImageData* bumpMap, vtkImageData* output)
{
  std::string error;
  const scanshade::ShadingMode mode = scanshade::ShadingModeFromVTK(this->ShadingMode);
  const scanshade::MeshRequest request =
    scanshade::MakeMeshRequest(mode, this->NormalsSource, this->FeatureAngle, this->Splitting,
      this->RegionArrayName, bumpMap, this->BumpPerPixel, this->BumpArrayName, this->BumpScale);
  if (!this->Bridge->UpdateMesh(input, request, error))
  {
    vtkErrorMacro(<< error);
    return false;
  }

  const double aspect =
    this->ImageSize[1] > 0 ? double(this->ImageSize[0]) / this->ImageSize[1] : 1.0;
  vtkSmartPointer<vtkCamera> camera = this->Camera;
  if (!camera)
  {
    camera = vtkSmartPointer<vtkCamera>::New();
    double bounds[6];
    if (vtkScanlineShade::InputPointBounds(input, bounds))
    {
      scanshade::ResetCamera(camera, bounds, aspect);
    }
  }

  scanshade::Scene scene;
  scene.View = scanshade::ConvertCamera(camera, aspect);
  const scanshade::AttenuationOverride attenuation = scanshade::MakeAttenuationOverride(
    static_cast<scanshade::AttenuationLaw>(this->AttenuationMode), this->AttenuationK);
  if (!scanshade::ConvertLights(this->Lights, camera, true, attenuation, scene.Lights, error))
  {
    vtkErrorMacro(<< error);
    return false;
  }
  scene.Surface.ambient = this->Ambient;
  scene.Surface.diffuse = this->Diffuse;
  scene.Surface.specular = this->Specular;
  scene.Surface.shininess = this->SpecularPower;
  scene.Bump = this->Bridge->GetHeightMap();
  scene.BumpScale = static_cast<float>(this->BumpScale);

  scanshade::RenderSettings settings;
  settings.Width = this->ImageSize[0];
  settings.Height = this->ImageSize[1];
  settings.Mode = mode;
  settings.Interpolate = this->PerspectiveCorrect ? scanshade::Interpolation::PerspectiveCorrect
                                                  : scanshade::Interpolation::ScreenSpace;
  settings.ClampIntensity = this->ClampIntensity;
  settings.Background = static_cast<float>(this->Background);
  settings.TwoSidedLighting = this->TwoSidedLighting;
  // Mesh extraction (and normals) take the first tenth; ParaView's progress bar follows.
  this->UpdateProgress(0.1);
  settings.Progress = [this](double fraction) { this->UpdateProgress(0.1 + 0.9 * fraction); };
  if (!this->Bridge->Render(scene, settings, this->NumberOfThreads, output, error))
  {
    vtkErrorMacro(<< error);
    return false;
  }
  return true;
}

double vtkScanlineShade::GetLastRenderMilliseconds() const
{
  return this->Bridge->GetStats().TotalMs;
}

vtkIdType vtkScanlineShade::GetLastNumberOfTriangles() const
{
  return static_cast<vtkIdType>(this->Bridge->GetStats().Triangles);
}

vtkIdType vtkScanlineShade::GetLastNumberOfShadedPixels() const
{
  return static_cast<vtkIdType>(this->Bridge->GetStats().PixelsShaded);
}

vtkIdType vtkScanlineShade::GetLastNumberOfSkippedBackFaces() const
{
  return static_cast<vtkIdType>(this->Bridge->GetStats().BackFacesSkipped);
}

int vtkScanlineShade::GetLastNumberOfThreads() const
{
  return this->Bridge->GetStats().Threads;
}

std::string vtkScanlineShade::GetLastTerms() const
{
  std::string joined;
  for (const std::string& term : this->Bridge->GetStats().Terms)
  {
    joined += (joined.empty() ? "" : ",") + term;
  }
  return joined;
}

void vtkScanlineShade::GetLastStageMilliseconds(double milliseconds[4]) const
{
  scanshade::GetStageMilliseconds(this->Bridge->GetStats(), milliseconds);
}

std::string vtkScanlineShade::GetLastKernel() const
{
  return this->Bridge->GetStats().Kernel;
}

void vtkScanlineShade::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ImageSize: " << this->ImageSize[0] << " x " << this->ImageSize[1] << "\n";
  os << indent << "Camera: " << (this->Camera ? "set" : "(reset on the bounds)") << "\n";
  os << indent << "Lights: " << this->Lights->GetNumberOfItems() << "\n";
  os << indent << "Ambient: " << this->Ambient << "\n";
  os << indent << "Diffuse: " << this->Diffuse << "\n";
  os << indent << "Specular: " << this->Specular << "\n";
  os << indent << "SpecularPower: " << this->SpecularPower << "\n";
  os << indent << "ShadingMode: " << this->ShadingMode << "\n";
  os << indent << "PerspectiveCorrect: " << this->PerspectiveCorrect << "\n";
  os << indent << "AttenuationMode: " << this->AttenuationMode << "\n";
  os << indent << "AttenuationK: " << this->AttenuationK << "\n";
  os << indent << "NormalsSource: " << this->NormalsSource << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "Splitting: " << this->Splitting << "\n";
  os << indent << "RegionArrayName: " << (this->RegionArrayName ? this->RegionArrayName : "(none)")
     << "\n";
  os << indent << "BumpMap: " << (this->GetNumberOfInputConnections(1) ? "connected" : "(none)")
     << "\n";
  os << indent << "BumpScale: " << this->BumpScale << "\n";
  os << indent << "BumpPerPixel: " << this->BumpPerPixel << "\n";
  os << indent << "BumpArrayName: " << (this->BumpArrayName ? this->BumpArrayName : "(none)")
     << "\n";
  os << indent << "Background: " << this->Background << "\n";
  os << indent << "ClampIntensity: " << this->ClampIntensity << "\n";
  os << indent << "TwoSidedLighting: " << this->TwoSidedLighting << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}
