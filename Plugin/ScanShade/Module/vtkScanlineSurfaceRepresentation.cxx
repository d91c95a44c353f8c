#include "vtkScanlineSurfaceRepresentation.h"

#include "vtkScanlinePolyDataMapper.h"

#include <vtkObjectFactory.h>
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
  this->SetupDefaults();
  this->Property->SetInterpolation(this->ShadingMode);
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
