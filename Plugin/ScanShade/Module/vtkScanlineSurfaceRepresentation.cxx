#include "vtkScanlineSurfaceRepresentation.h"

#include "vtkScanlinePolyDataMapper.h"

#include <vtkDataObject.h>
#include <vtkInformation.h>
#include <vtkObjectFactory.h>
#include <vtkPVRenderView.h>
#include <vtkPVView.h>
#include <vtkProperty.h>

vtkStandardNewMacro(vtkScanlineSurfaceRepresentation);

namespace
{
vtkScanlinePolyDataMapper* Scanline(vtkMapper* mapper)
{
  return vtkScanlinePolyDataMapper::SafeDownCast(mapper);
}
}

vtkScanlineSurfaceRepresentation::vtkScanlineSurfaceRepresentation()
  : ShadingMode(VTK_PHONG)
{
  // Replace the mappers created by the superclass, then set the pipeline up again.
  this->Mapper->Delete();
  this->LODMapper->Delete();
  this->Mapper = vtkScanlinePolyDataMapper::New();
  this->LODMapper = vtkScanlinePolyDataMapper::New();
  // The arrays the superclass names on its own mapper, so that a selection needs no conversion.
  for (vtkMapper* mapper : { this->Mapper, this->LODMapper })
  {
    Scanline(mapper)->SetProcessIdArrayName("vtkProcessId");
    Scanline(mapper)->SetCompositeIdArrayName("vtkCompositeIndex");
  }
  this->SetArrayIdNames(nullptr, nullptr);
  this->SetupDefaults();
  this->Property->SetInterpolation(this->ShadingMode);
  Scanline(this->Mapper)->SetCompositeDataDisplayAttributes(this->Blocks);
  Scanline(this->LODMapper)->SetCompositeDataDisplayAttributes(this->BlocksLOD);
}

int vtkScanlineSurfaceRepresentation::ProcessViewRequest(
  vtkInformationRequestKey* request_type, vtkInformation* inInfo, vtkInformation* outInfo)
{
  // Read before the superclass clears it in REQUEST_RENDER.
  const bool selectorsChanged = this->BlockAttrChanged;
  if (!this->Superclass::ProcessViewRequest(request_type, inInfo, outInfo))
  {
    return 0;
  }
  if (request_type != vtkPVView::REQUEST_RENDER())
  {
    return 1;
  }
  // As the superclass fills a composite mapper's attributes: the blocks are keyed by data
  // object, so the delivered data's are mapped again whenever it changes.
  vtkDataObject* data = vtkPVView::GetDeliveredPiece(inInfo, this);
  if (data && (selectorsChanged || this->BlocksTime < data->GetMTime()))
  {
    this->PopulateBlockAttributes(this->Blocks, data);
    this->BlocksTime.Modified();
    this->BlocksLODStale = true;
  }
  vtkDataObject* dataLOD = vtkPVView::GetDeliveredPieceLOD(inInfo, this);
  if (dataLOD && inInfo->Has(vtkPVRenderView::USE_LOD()) &&
    (this->BlocksLODStale || this->BlocksLODTime < dataLOD->GetMTime()))
  {
    this->PopulateBlockAttributes(this->BlocksLOD, dataLOD);
    this->BlocksLODTime.Modified();
    this->BlocksLODStale = false;
  }
  return 1;
}

void vtkScanlineSurfaceRepresentation::SetArrayIdNames(
  const char* pointArray, const char* cellArray)
{
  for (vtkMapper* mapper : { this->Mapper, this->LODMapper })
  {
    if (vtkScanlinePolyDataMapper* scanline = Scanline(mapper))
    {
      scanline->SetPointIdArrayName(pointArray ? pointArray : "vtkOriginalPointIds");
      scanline->SetCellIdArrayName(cellArray ? cellArray : "vtkOriginalCellIds");
    }
  }
}

void vtkScanlineSurfaceRepresentation::SetShadingMode(int mode)
{
  mode = mode < VTK_FLAT ? VTK_FLAT : (mode > VTK_PHONG ? VTK_PHONG : mode);
  if (mode != this->ShadingMode)
  {
    this->ShadingMode = mode;
    this->Modified();
  }
  // The mapper reads the mode from the actor's property, as vtkPolyDataMapper users expect.
  this->Property->SetInterpolation(mode);
}

#define SCANSHADE_FORWARD(Name, Type)                                                              \
  void vtkScanlineSurfaceRepresentation::Set##Name(Type value)                                     \
  {                                                                                                \
    Scanline(this->Mapper)->Set##Name(value);                                                      \
    Scanline(this->LODMapper)->Set##Name(value);                                                   \
    this->Modified();                                                                              \
  }
SCANSHADE_FORWARD(PerspectiveCorrect, bool)
SCANSHADE_FORWARD(AttenuationMode, int)
SCANSHADE_FORWARD(AttenuationK, double)
SCANSHADE_FORWARD(NormalsSource, int)
SCANSHADE_FORWARD(ClampIntensity, bool)
SCANSHADE_FORWARD(NumberOfThreads, int)
#undef SCANSHADE_FORWARD

double vtkScanlineSurfaceRepresentation::GetLastRenderMilliseconds()
{
  return Scanline(this->Mapper)->GetLastRenderMilliseconds();
}

void vtkScanlineSurfaceRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ShadingMode: " << this->ShadingMode << "\n";
}
