/**
 * @class   vtkScanlineShade
 * @brief   Renders polygonal data on the CPU with the lecture's flat, Gouraud or Phong shading.
 *
 * vtkPolyData (or a composite dataset of them) in, vtkImageData out: a monochrome image of
 * ImageSize pixels rendered by a scanline rasterizer with a z-buffer. The output's point data
 * holds
 *  - `Intensity` (float32, active scalars): ambient + Lambert diffuse + Phong specular with the
 *    lights' attenuation, clamped to [0,1] unless ClampIntensity is off;
 *  - `Depth` (float32): eye-space distance along the view direction, +inf on the background;
 *  - `Mask` (uint8): 1 where a facet covers the pixel centre.
 * Pixel (i, j) is sampled at its centre; row 0 is the bottom row.
 *
 * Parameters follow VTK's own vocabulary: ShadingMode takes vtkProperty's VTK_FLAT,
 * VTK_GOURAUD and VTK_PHONG; Ambient is the product Ia*ka; Diffuse (kd), Specular (ks),
 * SpecularPower (t). Lights are vtkLights: positional ones attenuate by their
 * AttenuationValues 1/(a0 + a1 d + a2 d^2) unless AttenuationMode overrides them; with no light
 * switched on, a headlight. With no Camera set, the camera is reset on the input's bounds as
 * vtkRenderer::ResetCamera does (view direction -z, view up +y, 30 degrees).
 *
 * Pieces: the input is the piece the output is asked for (UpdatePiece, or one rank of an MPI
 * job), and the automatic camera is reset on the bounds of that piece alone. Each piece is then
 * framed differently and the pieces' images cannot be composited: set one Camera for all of
 * them, or use the ParaView plugin's vtkPScanlineShade, which resets the camera on the bounds of
 * all ranks and composites their images. The bump map (port 1) is always read whole.
 *
 * Unlike VTK's OpenGL mapper, whose three modes all light every pixel, Gouraud here is the
 * lecture's Gouraud: intensities computed once per vertex and interpolated.
 *
 * Bad input (non-finite coordinates, cells referencing missing points, a normals or bump
 * array of the wrong size, a non-finite BumpScale with a bump map or array, an image size of
 * zero or beyond 16384x16384, negative light intensities) is reported with vtkErrorMacro and
 * gives an empty output image. An input without cells (an empty piece) renders as background.
 *
 * Images are bit-identical for any NumberOfThreads.
 */
#ifndef vtkScanlineShade_h
#define vtkScanlineShade_h

#include "ScanShadeFiltersModule.h" // For export macro
#include "vtkImageAlgorithm.h"
#include "vtkProperty.h" // For VTK_FLAT, VTK_GOURAUD, VTK_PHONG

#include <memory> // For std::unique_ptr
#include <string> // For std::string

class vtkCamera;
class vtkLight;
class vtkLightCollection;
namespace scanshade
{
class RenderBridge;
}

class SCANSHADEFILTERS_EXPORT vtkScanlineShade : public vtkImageAlgorithm
{
public:
  static vtkScanlineShade* New();
  vtkTypeMacro(vtkScanlineShade, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Output image size in pixels (default 512 x 512).
  vtkSetVector2Macro(ImageSize, int);
  vtkGetVector2Macro(ImageSize, int);
  ///@}

  ///@{
  /// The camera; null (the default) resets a camera on the input's bounds at every update (the
  /// local piece's bounds when pieces are asked for: see the class description).
  void SetCamera(vtkCamera* camera);
  vtkGetObjectMacro(Camera, vtkCamera);
  ///@}

  ///@{
  /// Lights, as vtkRenderer holds them. With none switched on, a headlight (vtkRenderer's
  /// automatic light).
  void AddLight(vtkLight* light);
  void RemoveAllLights();
  vtkLightCollection* GetLights() { return this->Lights; }
  ///@}

  ///@{
  /// Material: Ambient is the product Ia*ka; Diffuse kd, Specular ks, SpecularPower t.
  vtkSetClampMacro(Ambient, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Ambient, double);
  vtkSetClampMacro(Diffuse, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Diffuse, double);
  vtkSetClampMacro(Specular, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Specular, double);
  vtkSetClampMacro(SpecularPower, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SpecularPower, double);
  ///@}

  ///@{
  /// VTK_FLAT, VTK_GOURAUD or VTK_PHONG (vtkProperty's constants; default VTK_PHONG).
  vtkSetClampMacro(ShadingMode, int, VTK_FLAT, VTK_PHONG);
  vtkGetMacro(ShadingMode, int);
  void SetShadingModeToFlat() { this->SetShadingMode(VTK_FLAT); }
  void SetShadingModeToGouraud() { this->SetShadingMode(VTK_GOURAUD); }
  void SetShadingModeToPhong() { this->SetShadingMode(VTK_PHONG); }
  ///@}

  ///@{
  /// Perspective-correct interpolation of shading attributes (default on); off gives the
  /// lecture's screen-space shortcut. Depth is always perspective-correct.
  vtkSetMacro(PerspectiveCorrect, bool);
  vtkGetMacro(PerspectiveCorrect, bool);
  vtkBooleanMacro(PerspectiveCorrect, bool);
  ///@}

  enum AttenuationModes
  {
    ATTENUATION_FROM_LIGHTS = 0, // each light's AttenuationValues
    ATTENUATION_NONE,            // 1
    ATTENUATION_LECTURE,         // 1/(K + d)
    ATTENUATION_INVERSE_SQUARE   // 1/d^2
  };
  ///@{
  /// How positional lights attenuate with distance d (default ATTENUATION_FROM_LIGHTS), and the
  /// lecture's constant K (default 1). Directional lights never attenuate.
  vtkSetClampMacro(AttenuationMode, int, ATTENUATION_FROM_LIGHTS, ATTENUATION_INVERSE_SQUARE);
  vtkGetMacro(AttenuationMode, int);
  vtkSetClampMacro(AttenuationK, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(AttenuationK, double);
  ///@}

  enum NormalsSources
  {
    NORMALS_INPUT = 0, // the input's point normals, averaged ones where it has none
    NORMALS_AVERAGED,  // always the average over triangles of the same surface
    NORMALS_FACE       // each triangle's own normal
  };
  ///@{
  /// Where Gouraud and Phong shading take vertex normals from (default NORMALS_INPUT).
  /// Flat shading uses facet normals and asks for no point normals.
  vtkSetClampMacro(NormalsSource, int, NORMALS_INPUT, NORMALS_FACE);
  vtkGetMacro(NormalsSource, int);
  ///@}

  ///@{
  /// How averaged normals (vtkBoundaryAwareNormals) decide what is one surface: the feature
  /// angle in degrees (default 30) and whether it splits at all (default on), and an integer
  /// cell array of surface labels (default none).
  vtkSetClampMacro(FeatureAngle, double, 0.0, 180.0);
  vtkGetMacro(FeatureAngle, double);
  vtkSetMacro(Splitting, bool);
  vtkGetMacro(Splitting, bool);
  vtkBooleanMacro(Splitting, bool);
  vtkSetStringMacro(RegionArrayName);
  vtkGetStringMacro(RegionArrayName);
  ///@}

  ///@{
  /// Bump mapping (Blinn). A height image on input port 1 (a 2D vtkImageData, e.g. from
  /// vtkPNGReader; heights are its values, times BumpScale) perturbs the normal through the
  /// input's texture coordinates: per pixel in Phong shading, per facet in flat shading, per
  /// vertex (vtkBumpNormals) in Gouraud shading. BumpArrayName instead names a point-data
  /// height array, always applied per vertex. BumpScale defaults to 1.
  void SetBumpMapConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetBumpMapData(vtkImageData* image);
  vtkSetMacro(BumpScale, double);
  vtkGetMacro(BumpScale, double);
  vtkSetStringMacro(BumpArrayName);
  vtkGetStringMacro(BumpArrayName);
  /// Off: the height image is applied per vertex (vtkBumpNormals) in every mode (default on:
  /// per pixel in Phong, per facet in flat shading).
  vtkSetMacro(BumpPerPixel, bool);
  vtkGetMacro(BumpPerPixel, bool);
  vtkBooleanMacro(BumpPerPixel, bool);
  ///@}

  ///@{
  /// Background intensity (default 0), clamping of Intensity to [0,1] (default on), VTK's
  /// two-sided lighting (default on: a normal facing away from the viewer is flipped).
  vtkSetMacro(Background, double);
  vtkGetMacro(Background, double);
  vtkSetMacro(ClampIntensity, bool);
  vtkGetMacro(ClampIntensity, bool);
  vtkBooleanMacro(ClampIntensity, bool);
  vtkSetMacro(TwoSidedLighting, bool);
  vtkGetMacro(TwoSidedLighting, bool);
  vtkBooleanMacro(TwoSidedLighting, bool);
  ///@}

  ///@{
  /// Threads for rendering; 0 (default) uses vtkSMPTools' default (VTK_SMP_MAX_THREADS).
  vtkSetClampMacro(NumberOfThreads, int, 0, VTK_INT_MAX);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /// Figures of the last render: milliseconds, triangles, pixels shaded, back faces skipped as
  /// hidden behind the front faces (per band they touch), threads used, the model terms used
  /// ("ambient,diffuse,specular,attenuation") and the span kernel chosen.
  double GetLastRenderMilliseconds() const;
  vtkIdType GetLastNumberOfTriangles() const;
  vtkIdType GetLastNumberOfShadedPixels() const;
  vtkIdType GetLastNumberOfSkippedBackFaces() const;
  int GetLastNumberOfThreads() const;
  std::string GetLastTerms() const;
  std::string GetLastKernel() const;
  /// Milliseconds of the last render's stages: setup, binning, rasterization, shading.
  void GetLastStageMilliseconds(double milliseconds[4]) const;
  ///@}

  vtkMTimeType GetMTime() override;

protected:
  vtkScanlineShade();
  ~vtkScanlineShade() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// Bounds of every point of input's vtkPolyData leaves, those no cell uses included (as
  /// vtkPolyData::GetBounds counts them): the automatic camera's, whichever points the mesh of
  /// a shading mode keeps. False when there is no point.
  static bool InputPointBounds(vtkDataObject* input, double bounds[6]);

  int ImageSize[2] = { 512, 512 };
  vtkCamera* Camera = nullptr;
  vtkLightCollection* Lights = nullptr;
  double Ambient = 0.0;
  double Diffuse = 1.0;
  double Specular = 0.0;
  double SpecularPower = 1.0;
  int ShadingMode = VTK_PHONG;
  bool PerspectiveCorrect = true;
  int AttenuationMode = ATTENUATION_FROM_LIGHTS;
  double AttenuationK = 1.0;
  int NormalsSource = NORMALS_INPUT;
  double FeatureAngle = 30.0;
  bool Splitting = true;
  char* RegionArrayName = nullptr;
  double BumpScale = 1.0;
  char* BumpArrayName = nullptr;
  bool BumpPerPixel = true;
  double Background = 0.0;
  bool ClampIntensity = true;
  bool TwoSidedLighting = true;
  int NumberOfThreads = 0;

private:
  vtkScanlineShade(const vtkScanlineShade&) = delete;
  void operator=(const vtkScanlineShade&) = delete;

  bool Render(vtkDataObject* input, vtkImageData* bumpMap, vtkImageData* output);

  std::unique_ptr<scanshade::RenderBridge> Bridge;
};

#endif
