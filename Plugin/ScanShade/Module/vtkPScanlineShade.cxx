#include "vtkPScanlineShade.h"

#include <vtkCamera.h>
#include <vtkCommunicator.h>
#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkLight.h>
#include <vtkMultiProcessController.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkUnsignedCharArray.h>

#include <vector>

vtkStandardNewMacro(vtkPScanlineShade);
vtkCxxSetObjectMacro(vtkPScanlineShade, Controller, vtkMultiProcessController);

vtkPScanlineShade::vtkPScanlineShade()
{
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

vtkPScanlineShade::~vtkPScanlineShade()
{
  this->SetController(nullptr);
}

void vtkPScanlineShade::AddLightSource(double x, double y, double z, double intensity, double type)
{
  vtkNew<vtkLight> light;
  light->SetIntensity(intensity);
  switch (static_cast<int>(type))
  {
    case LIGHT_DIRECTIONAL:
      light->SetLightTypeToSceneLight();
      light->SetPositional(false);
      light->SetPosition(x, y, z);
      light->SetFocalPoint(0.0, 0.0, 0.0);
      break;
    case LIGHT_HEADLIGHT:
      light->SetLightTypeToHeadlight();
      break;
    default: // LIGHT_POSITIONAL
      light->SetLightTypeToSceneLight();
      light->SetPositional(true);
      light->SetConeAngle(180.0); // a point light, not a spot
      light->SetPosition(x, y, z);
      light->SetFocalPoint(0.0, 0.0, 0.0);
      break;
  }
  this->AddLight(light);
}

int vtkPScanlineShade::RequestUpdateExtent(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // The serial filter's request for the bump map: all of it, piece 0 of 1, on every rank.
  this->Superclass::RequestUpdateExtent(request, inputVector, outputVector);
  // One piece per rank, whatever extent of the image was asked for: every rank renders the
  // whole image of its own piece.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  const int ranks = this->Controller ? this->Controller->GetNumberOfProcesses() : 1;
  const int rank = this->Controller ? this->Controller->GetLocalProcessId() : 0;
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), rank);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), ranks);
  // Averaged vertex normals need every triangle around each point of the piece: one level of
  // ghost cells, where the pipeline can make them (a reader that stores them, the Ghost Cells
  // Generator). They shape the normals only; the extraction leaves them undrawn.
  const bool averages = ranks > 1 && this->GetShadingMode() != VTK_FLAT &&
    this->GetNormalsSource() != vtkScanlineShade::NORMALS_FACE;
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), averages ? 1 : 0);
  return 1;
}

bool vtkPScanlineShade::GlobalBounds(vtkDataObject* input, double bounds[6])
{
  // The serial filter's bounds (every point of the polydata leaves, see InputPointBounds),
  // reduced over the ranks with min/max (exact in double). A rank without points sends the
  // empty box, lows above highs, which min and max leave out.
  double local[6];
  if (!vtkScanlineShade::InputPointBounds(input, local))
  {
    local[0] = local[2] = local[4] = VTK_DOUBLE_MAX;
    local[1] = local[3] = local[5] = -VTK_DOUBLE_MAX;
  }
  double lows[3] = { local[0], local[2], local[4] };
  double highs[3] = { local[1], local[3], local[5] };
  double globalLows[3] = { lows[0], lows[1], lows[2] };
  double globalHighs[3] = { highs[0], highs[1], highs[2] };
  if (this->Controller && this->Controller->GetNumberOfProcesses() > 1)
  {
    this->Controller->AllReduce(lows, globalLows, 3, vtkCommunicator::MIN_OP);
    this->Controller->AllReduce(highs, globalHighs, 3, vtkCommunicator::MAX_OP);
  }
  for (int k = 0; k < 3; ++k)
  {
    bounds[2 * k] = globalLows[k];
    bounds[2 * k + 1] = globalHighs[k];
  }
  return globalLows[0] <= globalHighs[0];
}

int vtkPScanlineShade::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->UpdateProgress(0.0);
  const int ranks = this->Controller ? this->Controller->GetNumberOfProcesses() : 1;
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);

  // The camera for this execution only: swapped in without Modified(), so that it does not make
  // the filter out of date again.
  vtkSmartPointer<vtkCamera> camera;
  const double aspect =
    this->ImageSize[1] > 0 ? double(this->ImageSize[0]) / this->ImageSize[1] : 1.0;
  if (this->UseCustomCamera)
  {
    camera = vtkSmartPointer<vtkCamera>::New();
    camera->SetPosition(this->CameraPosition);
    camera->SetFocalPoint(this->CameraFocalPoint);
    camera->SetViewUp(this->CameraViewUp);
    camera->SetViewAngle(this->CameraViewAngle);
    camera->SetParallelProjection(this->CameraParallelProjection);
    camera->SetParallelScale(this->CameraParallelScale);
    // Clipping range as vtkRenderer::ResetCameraClippingRange would set it for the whole data.
    double bounds[6];
    if (this->GlobalBounds(input, bounds))
    {
      vtkNew<vtkRenderer> renderer;
      renderer->SetAspect(aspect, 1.0);
      renderer->SetActiveCamera(camera);
      renderer->ResetCameraClippingRange(bounds);
    }
  }
  else if (!this->Camera && ranks > 1)
  {
    // The serial filter resets the camera on its input; here that is all ranks' pieces.
    camera = vtkSmartPointer<vtkCamera>::New();
    double bounds[6];
    if (this->GlobalBounds(input, bounds))
    {
      vtkNew<vtkRenderer> renderer;
      renderer->SetAspect(aspect, 1.0);
      renderer->SetActiveCamera(camera);
      renderer->ResetCamera(bounds);
    }
  }
  vtkCamera* saved = this->Camera;
  if (camera)
  {
    this->Camera = camera;
  }
  const int result = this->Superclass::RequestData(request, inputVector, outputVector);
  this->Camera = saved;
  this->UpdateProgress(0.8);

  if (ranks > 1)
  {
    this->Composite(vtkImageData::GetData(outputVector, 0));
  }
  this->UpdateProgress(1.0);
  return result;
}

void vtkPScanlineShade::Composite(vtkImageData* image)
{
  const int ranks = this->Controller->GetNumberOfProcesses();
  const int rank = this->Controller->GetLocalProcessId();
  const vtkIdType pixels = vtkIdType(this->ImageSize[0]) * this->ImageSize[1];

  // A rank whose render failed (bad input) takes part with an empty frame; if any rank failed,
  // all output an empty image, as the serial filter does on bad input.
  int failed = image->GetNumberOfPoints() == pixels ? 0 : 1;
  int anyFailed = 0;
  this->Controller->AllReduce(&failed, &anyFailed, 1, vtkCommunicator::MAX_OP);
  if (anyFailed)
  {
    image->Initialize();
    return;
  }
  auto* intensity = vtkFloatArray::SafeDownCast(image->GetPointData()->GetArray("Intensity"));
  auto* depth = vtkFloatArray::SafeDownCast(image->GetPointData()->GetArray("Depth"));
  auto* mask = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetArray("Mask"));
  if (!intensity || !depth || !mask)
  {
    vtkErrorMacro(<< "the local image lacks Intensity, Depth or Mask");
    return;
  }

  std::vector<float> allIntensity, allDepth;
  std::vector<unsigned char> allMask;
  if (rank == 0)
  {
    allIntensity.resize(std::size_t(pixels) * ranks);
    allDepth.resize(std::size_t(pixels) * ranks);
    allMask.resize(std::size_t(pixels) * ranks);
  }
  this->Controller->Gather(intensity->GetPointer(0), allIntensity.data(), pixels, 0);
  this->Controller->Gather(depth->GetPointer(0), allDepth.data(), pixels, 0);
  this->Controller->Gather(mask->GetPointer(0), allMask.data(), pixels, 0);
  if (rank != 0)
  {
    image->Initialize(); // rank 0 holds the whole image
    return;
  }
  float* outIntensity = intensity->GetPointer(0);
  float* outDepth = depth->GetPointer(0);
  unsigned char* outMask = mask->GetPointer(0);
  for (int r = 1; r < ranks; ++r)
  {
    const std::size_t offset = std::size_t(pixels) * r;
    for (vtkIdType p = 0; p < pixels; ++p)
    {
      // Strictly nearer wins: on equal depth the lower rank (the earlier cells) keeps the pixel.
      if (allMask[offset + p] && (!outMask[p] || allDepth[offset + p] < outDepth[p]))
      {
        outIntensity[p] = allIntensity[offset + p];
        outDepth[p] = allDepth[offset + p];
        outMask[p] = 1;
      }
    }
  }
  intensity->Modified();
  depth->Modified();
  mask->Modified();
}

void vtkPScanlineShade::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Controller: " << this->Controller << "\n";
  os << indent << "UseCustomCamera: " << this->UseCustomCamera << "\n";
  os << indent << "CameraPosition: " << this->CameraPosition[0] << " " << this->CameraPosition[1]
     << " " << this->CameraPosition[2] << "\n";
  os << indent << "CameraFocalPoint: " << this->CameraFocalPoint[0] << " "
     << this->CameraFocalPoint[1] << " " << this->CameraFocalPoint[2] << "\n";
  os << indent << "CameraViewUp: " << this->CameraViewUp[0] << " " << this->CameraViewUp[1] << " "
     << this->CameraViewUp[2] << "\n";
  os << indent << "CameraViewAngle: " << this->CameraViewAngle << "\n";
  os << indent << "CameraParallelProjection: " << this->CameraParallelProjection << "\n";
  os << indent << "CameraParallelScale: " << this->CameraParallelScale << "\n";
}
