/**
 * @class   vtkPScanlineShade
 * @brief   vtkScanlineShade for ParaView: simple camera and light parameters, and a per-pixel
 *          depth composite across MPI ranks so that rank 0 holds the whole image.
 *
 * ParaView's proxies cannot hand a filter a vtkCamera or a vtkLight, so this subclass adds plain
 * parameters for them:
 *  - UseCustomCamera with CameraPosition, CameraFocalPoint, CameraViewUp, CameraViewAngle,
 *    CameraParallelProjection and CameraParallelScale (vtkCamera's meaning). Off (the default),
 *    the camera is reset on the bounds of the *whole* input (all ranks) exactly as
 *    vtkScanlineShade resets it on its input.
 *  - AddLightSource(x, y, z, intensity, type), repeated, after RemoveAllLights(): type
 *    LIGHT_POSITIONAL (0) is a point light at (x, y, z) (cone angle 180, no spot),
 *    LIGHT_DIRECTIONAL (1) a directional light shining from (x, y, z) towards the origin,
 *    LIGHT_HEADLIGHT (2) a light at the camera (x, y, z ignored). No light: a headlight.
 *
 * Distributed execution (a vtkMultiProcessController with N > 1 processes, ParaView's global
 * controller by default): every rank asks its input for piece (rank, N), renders that piece with
 * the serial algorithm into a full-size image, and the images are gathered on rank 0 and
 * composited pixel by pixel: the covered pixel (Mask 1) with the smallest Depth wins, and on
 * equal Depth the lowest rank wins, which mirrors the serial z-buffer rule "ties keep the first
 * cell" because piece r holds cells that come after those of piece r - 1. Rank 0 then holds the
 * whole image; the other ranks output an empty image. The result is bit-identical to one rank
 * when each pixel's values depend only on the triangle covering it: flat shading, or point
 * normals carried by the input (e.g. computed by Boundary-Aware Normals on the whole data set
 * before distribution). Normals averaged *inside* the shade filter on a piece differ at piece
 * boundaries (a vertex there sees only its local triangles) and so do the images there.
 *
 * Progress: 0 at start, 0.8 after the local render, 1 after compositing.
 */
#ifndef vtkPScanlineShade_h
#define vtkPScanlineShade_h

#include "ScanShadeParaViewModule.h" // For export macro
#include "vtkScanlineShade.h"

class vtkMultiProcessController;

class SCANSHADEPARAVIEW_EXPORT vtkPScanlineShade : public vtkScanlineShade
{
public:
  static vtkPScanlineShade* New();
  vtkTypeMacro(vtkPScanlineShade, vtkScanlineShade);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The controller used to composite across ranks (default: the global controller).
  void SetController(vtkMultiProcessController* controller);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

  ///@{
  /// A camera from plain parameters (used when UseCustomCamera is on; default off).
  vtkSetMacro(UseCustomCamera, bool);
  vtkGetMacro(UseCustomCamera, bool);
  vtkBooleanMacro(UseCustomCamera, bool);
  vtkSetVector3Macro(CameraPosition, double);
  vtkGetVector3Macro(CameraPosition, double);
  vtkSetVector3Macro(CameraFocalPoint, double);
  vtkGetVector3Macro(CameraFocalPoint, double);
  vtkSetVector3Macro(CameraViewUp, double);
  vtkGetVector3Macro(CameraViewUp, double);
  vtkSetClampMacro(CameraViewAngle, double, 1e-3, 179.0);
  vtkGetMacro(CameraViewAngle, double);
  vtkSetMacro(CameraParallelProjection, bool);
  vtkGetMacro(CameraParallelProjection, bool);
  vtkSetClampMacro(CameraParallelScale, double, 1e-12, VTK_DOUBLE_MAX);
  vtkGetMacro(CameraParallelScale, double);
  ///@}

  enum LightSourceTypes
  {
    LIGHT_POSITIONAL = 0,
    LIGHT_DIRECTIONAL = 1,
    LIGHT_HEADLIGHT = 2
  };
  /// Adds a light from plain parameters (see the class description); type is a LightSourceTypes.
  /// Doubles throughout so that ParaView's repeated 5-tuple property can call it.
  void AddLightSource(double x, double y, double z, double intensity, double type);

protected:
  vtkPScanlineShade();
  ~vtkPScanlineShade() override;

  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkMultiProcessController* Controller = nullptr;
  bool UseCustomCamera = false;
  double CameraPosition[3] = { 0.0, 0.0, 1.0 };
  double CameraFocalPoint[3] = { 0.0, 0.0, 0.0 };
  double CameraViewUp[3] = { 0.0, 1.0, 0.0 };
  double CameraViewAngle = 30.0;
  bool CameraParallelProjection = false;
  double CameraParallelScale = 1.0;

private:
  vtkPScanlineShade(const vtkPScanlineShade&) = delete;
  void operator=(const vtkPScanlineShade&) = delete;

  /// Bounds of all points of the input's vtkPolyData leaves on all ranks (a collective call when
  /// N > 1; other leaves are not drawn and do not count); false when there are none anywhere.
  bool GlobalBounds(vtkDataObject* input, double bounds[6]);
  /// Gathers the ranks' images on rank 0 and composites them by depth (ties: lowest rank).
  void Composite(vtkImageData* image);
};

#endif
