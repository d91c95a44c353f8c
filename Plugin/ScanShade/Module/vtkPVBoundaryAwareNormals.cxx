#include "vtkPVBoundaryAwareNormals.h"

#include <vtkObjectFactory.h>

#include <cstring>

vtkStandardNewMacro(vtkPVBoundaryAwareNormals);

void vtkPVBoundaryAwareNormals::SetInputArrayToProcess(
  int idx, int port, int connection, int fieldAssociation, const char* name)
{
  if (idx == 0 && (!name || !*name || std::strcmp(name, "None") == 0))
  {
    this->SetRegionArrayName(nullptr);
    return;
  }
  this->Superclass::SetInputArrayToProcess(idx, port, connection, fieldAssociation, name);
}

void vtkPVBoundaryAwareNormals::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
