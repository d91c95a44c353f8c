/**
 * @class   vtkScanlineSurfaceRepresentation
 * @brief   ParaView's surface representation drawn by vtkScanlinePolyDataMapper: the lecture's
 *          flat, Gouraud or Phong shading computed on the CPU, composited by depth in the view.
 *
 * The pattern of ParaView's EmbossingRepresentations plugin: a vtkGeometryRepresentationWithFaces
 * whose Mapper and LODMapper are replaced, here by vtkScanlinePolyDataMapper, so that the
 * geometry filter, delivery, LOD, the view's camera and lights, the actor transform and the
 * material (Ambient, Diffuse, Specular, SpecularPower of the shared Surface properties) are
 * ParaView's own. The mapper renders an image the size of the view on the CPU and draws it with
 * its depth into the view's framebuffer, so other representations composite with it by depth.
 *
 * The shading mode is ShadingMode (Flat, Gouraud, Phong: VTK_FLAT, VTK_GOURAUD, VTK_PHONG);
 * ParaView's own Interpolation property (Flat, Gouraud, PBR) is ignored by this representation
 * because it has no Phong and because VTK's "Gouraud" is per-pixel lighting.
 */
#ifndef vtkScanlineSurfaceRepresentation_h
#define vtkScanlineSurfaceRepresentation_h

#include "ScanShadeParaViewModule.h"           // For export macro
#include "vtkCompositeDataDisplayAttributes.h" // For vtkNew
#include "vtkGeometryRepresentationWithFaces.h"
#include "vtkNew.h" // For vtkNew

class SCANSHADEPARAVIEW_EXPORT vtkScanlineSurfaceRepresentation
  : public vtkGeometryRepresentationWithFaces
{
public:
  static vtkScanlineSurfaceRepresentation* New();
  vtkTypeMacro(vtkScanlineSurfaceRepresentation, vtkGeometryRepresentationWithFaces);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// VTK_FLAT, VTK_GOURAUD or VTK_PHONG (default VTK_PHONG).
  void SetShadingMode(int mode);
  int GetShadingMode() const { return this->ShadingMode; }

  /// Ignored: see the class description (ShadingMode replaces it).
  void SetInterpolation(int) override {}

  /// Ignored, the surface stays opaque: the CPU image is composited as opaque pixels with their
  /// depth, and an opacity below 1 moved the actor into the translucent passes, which drew it
  /// striped (depth peeling) or not at all.
  void SetOpacity(double) override {}

  /// Forwarded to both mappers (defaults vtkOriginalPointIds and vtkOriginalCellIds, as the
  /// superclass's), so that cell selection reports the ids ParaView expects. The superclass's is
  /// not called: it takes its mapper for a vtkCompositePolyDataMapper2 unchecked (ParaView 5.11
  /// calls it on every representation in a surface selection, which crashed). Cell selection
  /// works as for Surface (the prop is registered for selection by the superclass's AddToView);
  /// point selection finds nothing (see vtkScanlinePolyDataMapper).
  void SetArrayIdNames(const char* pointArray, const char* cellArray) override;

  ///@{
  /// Forwarded to both mappers (see vtkScanlinePolyDataMapper).
  void SetPerspectiveCorrect(bool on);
  void SetAttenuationMode(int mode);
  void SetAttenuationK(double k);
  void SetNormalsSource(int source);
  void SetClampIntensity(bool on);
  void SetNumberOfThreads(int threads);
  ///@}

  /// Milliseconds of the last full-resolution CPU render (0 before the first).
  double GetLastRenderMilliseconds();

  /// The superclass's, then the block visibilities (Properties > Blocks, BlockSelectors) for
  /// our mappers: the superclass hands them only to a vtkCompositePolyDataMapper2.
  int ProcessViewRequest(vtkInformationRequestKey* request_type, vtkInformation* inInfo,
    vtkInformation* outInfo) override;

protected:
  vtkScanlineSurfaceRepresentation();
  ~vtkScanlineSurfaceRepresentation() override = default;

  int ShadingMode;
  // Each mapper's block visibilities, filled from BlockSelectors when they or the delivered
  // data change.
  vtkNew<vtkCompositeDataDisplayAttributes> Blocks;
  vtkNew<vtkCompositeDataDisplayAttributes> BlocksLOD;
  vtkTimeStamp BlocksTime;
  vtkTimeStamp BlocksLODTime;
  bool BlocksLODStale = true;

private:
  vtkScanlineSurfaceRepresentation(const vtkScanlineSurfaceRepresentation&) = delete;
  void operator=(const vtkScanlineSurfaceRepresentation&) = delete;
};

#endif
