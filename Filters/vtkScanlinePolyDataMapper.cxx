#include "vtkScanlinePolyDataMapper.h"

#include "vtkScanlineDepthCompositor.h"
#include "vtkScanlineRenderBridge.h"

#include <vtkActor.h>
#include <vtkAlgorithm.h>
#include <vtkBoundingBox.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkCompositeDataDisplayAttributes.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkMath.h>
#include <vtkMatrix4x4.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

vtkStandardNewMacro(vtkScanlinePolyDataMapper);

vtkScanlinePolyDataMapper::vtkScanlinePolyDataMapper()
  : Bridge(new scanshade::RenderBridge)
  , Image(vtkImageData::New())
  , Compositor(vtkSmartPointer<vtkScanlineDepthCompositor>::New())
{
}

vtkScanlinePolyDataMapper::~vtkScanlinePolyDataMapper()
{
  this->SetRegionArrayName(nullptr);
  this->SetBumpArrayName(nullptr);
  this->Image->Delete();
}

void vtkScanlinePolyDataMapper::SetBumpMap(vtkImageData* heights)
{
  if (this->BumpMap != heights)
  {
    this->BumpMap = heights;
    this->Modified();
  }
}

vtkImageData* vtkScanlinePolyDataMapper::GetBumpMap()
{
  return this->BumpMap;
}

int vtkScanlinePolyDataMapper::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCompositeDataSet");
  return 1;
}

void vtkScanlinePolyDataMapper::SetCompositeDataDisplayAttributes(
  vtkCompositeDataDisplayAttributes* attributes)
{
  if (this->CompositeAttributes != attributes)
  {
    this->CompositeAttributes = attributes;
    this->Modified();
  }
}

vtkCompositeDataDisplayAttributes* vtkScanlinePolyDataMapper::GetCompositeDataDisplayAttributes()
{
  return this->CompositeAttributes;
}

void vtkScanlinePolyDataMapper::ComputeBounds()
{
  // vtkPolyDataMapper only knows vtkPolyData; composite input is bounded by its visible leaves.
  vtkMath::UninitializeBounds(this->Bounds);
  vtkBoundingBox box;
  scanshade::ForEachVisibleLeaf(this->GetInputDataObject(0, 0), this->CompositeAttributes,
    [&box](vtkPolyData* leaf, unsigned int)
    {
      if (leaf->GetNumberOfPoints() > 0)
      {
        double bounds[6];
        leaf->GetCellsBounds(bounds);
        box.AddBounds(bounds);
      }
      return true;
    });
  if (box.IsValid())
  {
    box.GetBounds(this->Bounds);
  }
}

vtkImageData* vtkScanlinePolyDataMapper::RenderImage(vtkRenderer* renderer, vtkActor* actor)
{
  if (!this->GetInputDataObject(0, 0))
  {
    vtkErrorMacro(<< "No input!"); // as RenderPiece says; not a background image
    this->Image->Initialize();
    return this->Image;
  }
  if (!this->Static && this->GetInputAlgorithm())
  {
    this->GetInputAlgorithm()->Update();
  }
  // In a window the image has the renderer's tiled size: the pixels the viewport covers.
  int size[2] = { this->ImageSize[0], this->ImageSize[1] };
  if (renderer->GetRenderWindow())
  {
    int width, height, x, y;
    renderer->GetTiledSizeAndOrigin(&width, &height, &x, &y);
    if (width > 0 && height > 0)
    {
      size[0] = width;
      size[1] = height;
    }
  }
  if (!this->Render(renderer, actor, size))
  {
    this->Image->Initialize();
  }
  return this->Image;
}

bool vtkScanlinePolyDataMapper::Render(vtkRenderer* renderer, vtkActor* actor, const int size[2])
{
  std::string error;
  vtkProperty* property = actor->GetProperty();
  const scanshade::ShadingMode mode = scanshade::ShadingModeFromVTK(property->GetInterpolation());
  const scanshade::MeshRequest request =
    scanshade::MakeMeshRequest(mode, this->NormalsSource, this->FeatureAngle, this->Splitting,
      this->RegionArrayName, this->BumpMap, true, this->BumpArrayName, this->BumpScale);
  if (!this->Bridge->UpdateMesh(
        this->GetInputDataObject(0, 0), request, error, this->CompositeAttributes))
  {
    vtkErrorMacro(<< error);
    return false;
  }

  scanshade::Scene scene;
  scanshade::RenderSettings settings;
  if (!scanshade::ConvertActor(renderer, actor,
        scanshade::MakeAttenuationOverride(
          static_cast<scanshade::AttenuationLaw>(this->AttenuationMode), this->AttenuationK),
        size, scene, settings, error))
  {
    vtkErrorMacro(<< error);
    return false;
  }
  scene.Bump = this->Bridge->GetHeightMap();
  scene.BumpScale = static_cast<float>(this->BumpScale);
  settings.Interpolate = this->PerspectiveCorrect ? scanshade::Interpolation::PerspectiveCorrect
                                                  : scanshade::Interpolation::ScreenSpace;
  settings.ClampIntensity = this->ClampIntensity;
  if (!this->Bridge->Render(scene, settings, this->NumberOfThreads, this->Image, error))
  {
    vtkErrorMacro(<< error);
    return false;
  }
  return true;
}

void vtkScanlinePolyDataMapper::RenderPiece(vtkRenderer* renderer, vtkActor* actor)
{
  if (!this->GetInputDataObject(0, 0))
  {
    vtkErrorMacro(<< "No input!");
    return;
  }
  this->InvokeEvent(vtkCommand::StartEvent, nullptr);
  vtkImageData* image = this->RenderImage(renderer, actor);
  this->InvokeEvent(vtkCommand::EndEvent, nullptr);
  // Hardware selection draws ids, not colours: the grey image would overwrite them.
  const bool live = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow()) != nullptr;
  if (this->DrawInWindow && live && !renderer->GetSelector() && image->GetNumberOfPoints() > 0)
  {
    int* dimensions = image->GetDimensions();
    vtkMatrix4x4* projection = renderer->GetActiveCamera()->GetProjectionTransformMatrix(
      double(dimensions[0]) / dimensions[1], -1.0, 1.0);
    double coefficients[4] = { projection->GetElement(2, 2), projection->GetElement(2, 3),
      projection->GetElement(3, 2), projection->GetElement(3, 3) };
    this->Compositor->Draw(renderer, image, coefficients);
  }
}

double vtkScanlinePolyDataMapper::GetLastRenderMilliseconds() const
{
  return this->Bridge->GetStats().TotalMs;
}

void vtkScanlinePolyDataMapper::GetLastStageMilliseconds(double milliseconds[4]) const
{
  scanshade::GetStageMilliseconds(this->Bridge->GetStats(), milliseconds);
}

vtkIdType vtkScanlinePolyDataMapper::GetLastNumberOfShadedPixels() const
{
  return static_cast<vtkIdType>(this->Bridge->GetStats().PixelsShaded);
}

std::string vtkScanlinePolyDataMapper::GetLastKernel() const
{
  return this->Bridge->GetStats().Kernel;
}

void vtkScanlinePolyDataMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Compositor->ReleaseGraphicsResources(window);
  this->Superclass::ReleaseGraphicsResources(window);
}

void vtkScanlinePolyDataMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ImageSize: " << this->ImageSize[0] << " x " << this->ImageSize[1] << "\n";
  os << indent << "PerspectiveCorrect: " << this->PerspectiveCorrect << "\n";
  os << indent << "AttenuationMode: " << this->AttenuationMode << "\n";
  os << indent << "AttenuationK: " << this->AttenuationK << "\n";
  os << indent << "NormalsSource: " << this->NormalsSource << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "Splitting: " << this->Splitting << "\n";
  os << indent << "RegionArrayName: " << (this->RegionArrayName ? this->RegionArrayName : "(none)")
     << "\n";
  os << indent << "ClampIntensity: " << this->ClampIntensity << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "DrawInWindow: " << this->DrawInWindow << "\n";
  os << indent
     << "CompositeDataDisplayAttributes: " << (this->CompositeAttributes ? "set" : "(none)")
     << "\n";
  os << indent << "BumpMap: " << (this->BumpMap ? "set" : "(none)") << "\n";
  os << indent << "BumpScale: " << this->BumpScale << "\n";
  os << indent << "BumpArrayName: " << (this->BumpArrayName ? this->BumpArrayName : "(none)")
     << "\n";
}
