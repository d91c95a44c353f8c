/**
 * @class   vtkPVBoundaryAwareNormals
 * @brief   vtkBoundaryAwareNormals with ParaView's "None" entry of an array selection.
 *
 * ParaView's array selector offers "None" for "no region labels" and hands that name to
 * SetInputArrayToProcess(); vtkBoundaryAwareNormals would look for a cell array called "None"
 * and warn. Here "None" (and an empty name) mean SetRegionArrayName(nullptr). Nothing else
 * differs.
 */
#ifndef vtkPVBoundaryAwareNormals_h
#define vtkPVBoundaryAwareNormals_h

#include "ScanShadeParaViewModule.h" // For export macro
#include "vtkBoundaryAwareNormals.h"

class SCANSHADEPARAVIEW_EXPORT vtkPVBoundaryAwareNormals : public vtkBoundaryAwareNormals
{
public:
  static vtkPVBoundaryAwareNormals* New();
  vtkTypeMacro(vtkPVBoundaryAwareNormals, vtkBoundaryAwareNormals);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  using Superclass::SetInputArrayToProcess;
  void SetInputArrayToProcess(
    int idx, int port, int connection, int fieldAssociation, const char* name) override;

protected:
  vtkPVBoundaryAwareNormals() = default;
  ~vtkPVBoundaryAwareNormals() override = default;

private:
  vtkPVBoundaryAwareNormals(const vtkPVBoundaryAwareNormals&) = delete;
  void operator=(const vtkPVBoundaryAwareNormals&) = delete;
};

#endif
