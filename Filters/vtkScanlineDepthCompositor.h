/**
 * @class   vtkScanlineDepthCompositor
 * @brief   draw a CPU-rendered grey image with per-pixel depth into the current OpenGL frame
 *
 * vtkScanlineDepthCompositor takes the output of ScanShade's CPU scanline renderer (a
 * vtkImageData the size of the renderer's viewport) and draws it into the framebuffer that
 * is currently bound by the vtkOpenGLRenderWindow, so that it is depth-composited with the
 * other (ordinary, GPU-rendered) opaque actors of the renderer. It is meant to be called from a
 * mapper's RenderPiece().
 *
 * The image must have dimensions (width, height, 1) equal to the renderer's tiled viewport
 * size in pixels (vtkViewport::GetTiledSizeAndOrigin) and these point-data arrays, row 0 being
 * the bottom row and x varying fastest:
 *  - "Intensity" (float): grey value in [0, 1];
 *  - "Depth" (float): eye-space distance d along the view direction (+inf on background);
 *  - "Mask" (unsigned char): 1 where the pixel is covered, 0 elsewhere.
 *
 * Covered pixels write the colour (I, I, I, 1) and the window depth
 * 0.5 * z_ndc + 0.5 with z_ndc = (P22 * z_e + P23) / (P32 * z_e + P33), z_e = -d, where
 * {P22, P23, P32, P33} are the coefficients passed to Draw() (taken from
 * vtkCamera::GetProjectionTransformMatrix(aspect, -1, 1)). The window depth is computed on the
 * CPU in double precision, clamped to [0, 1] and uploaded together with the intensity in a single
 * two-component 32-bit float texture. The depth test (GL_LEQUAL) and depth writes (see DepthWrites)
 * are enabled while drawing, so the result composites by depth with everything else. Uncovered
 * pixels (Mask 0) are discarded: their colour and depth stay untouched.
 *
 * The image is drawn as a quad over the current GL viewport, which during RenderPiece is where
 * the renderer's other actors are drawn: the renderer's tiled viewport in the window
 * (GetTiledSizeAndOrigin), or the (0,0)-based viewport of a render pass's framebuffer object.
 * The image's pixel (i, j) lands on viewport pixel (i, j); if the viewport and image sizes differ
 * (e.g. a supersampling pass), the image is stretched with nearest-pixel sampling.
 *
 * Blending and face culling are disabled while drawing; all modified OpenGL state is restored
 * through vtkOpenGLState before Draw() returns. The colour mask is left as the caller set it
 * (so depth-only prepasses behave as for ordinary geometry).
 *
 * With EncodedIds on (hardware selection), "Intensity" holds integers in [0, 2^24) instead, each
 * written as the colour (r, g, b) / 255 of its three bytes, red the lowest, as
 * vtkHardwareSelector decodes a pass's pixels: exact, since the texture is 32-bit float and
 * sampled nearest.
 *
 * Call ReleaseGraphicsResources() from the owning mapper's ReleaseGraphicsResources().
 */

#ifndef vtkScanlineDepthCompositor_h
#define vtkScanlineDepthCompositor_h

#include "ScanShadeFiltersModule.h" // for export macro
#include "vtkNew.h"                 // for vtkNew
#include "vtkObject.h"
#include "vtkWeakPointer.h" // for vtkWeakPointer

#include <memory> // for std::unique_ptr
#include <vector> // for std::vector

class vtkImageData;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkRenderer;
class vtkTextureObject;
class vtkWindow;

class SCANSHADEFILTERS_EXPORT vtkScanlineDepthCompositor : public vtkObject
{
public:
  static vtkScanlineDepthCompositor* New();
  vtkTypeMacro(vtkScanlineDepthCompositor, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Draw `image` into the current framebuffer of `renderer`'s vtkOpenGLRenderWindow, covering
   * the current viewport (the renderer's tiled viewport, or that of the framebuffer object a
   * render pass draws the renderer into), depth-composited with what is already there.
   * zNdcCoefficients = {P22, P23, P32, P33} of the camera's projection matrix.
   * Must be called while the render window's context is current (e.g. in RenderPiece).
   */
  void Draw(vtkRenderer* renderer, vtkImageData* image, double zNdcCoefficients[4]);

  /**
   * Release the OpenGL objects (texture, shader program, VAO) held for `window`.
   */
  void ReleaseGraphicsResources(vtkWindow* window);

  /**
   * Window depth (glDepthRange 0..1) of a point at eye-space distance `distance` along the view
   * direction, i.e. 0.5 * z_ndc + 0.5 clamped to [0, 1], for the given coefficients
   * {P22, P23, P32, P33}. Non-finite results (e.g. +inf distance) map to 1 (far plane).
   */
  static double ComputeWindowDepth(double distance, const double zNdcCoefficients[4]);

  ///@{
  /// Draw "Intensity" as 24-bit ids in the colour's three bytes rather than grey (default off).
  vtkSetMacro(EncodedIds, bool);
  vtkGetMacro(EncodedIds, bool);
  vtkBooleanMacro(EncodedIds, bool);
  ///@}

  ///@{
  /// Write the depth of covered pixels (default on). Off, the depth test still applies but the
  /// depth buffer is left as it was, as VTK's OpenGL mappers draw the points of a point
  /// selection's passes (glDepthMask(GL_FALSE)).
  vtkSetMacro(DepthWrites, bool);
  vtkGetMacro(DepthWrites, bool);
  vtkBooleanMacro(DepthWrites, bool);
  ///@}

protected:
  vtkScanlineDepthCompositor();
  ~vtkScanlineDepthCompositor() override;

  // Check the image's dimensions and arrays; on success return the three array pointers.
  bool ValidateImage(vtkImageData* image, int width, int height, const float*& intensity,
    const float*& depth, const unsigned char*& mask);

  // Fill this->TexelData with (intensity, window depth) pairs, depth -1 meaning "not covered".
  void PackTexels(int count, const float* intensity, const float* depth, const unsigned char* mask,
    const double zNdcCoefficients[4]);

  // (Re)create the texture and upload this->TexelData; reuses the texture object.
  bool UploadTexture(vtkOpenGLRenderWindow* renWin, int width, int height);

  // Create or ready the shader program of the full-viewport quad.
  bool ReadyProgram(vtkOpenGLRenderWindow* renWin);

  // Draw the textured quad over the current viewport with the right GL state, restoring it
  // after. imageWidth/Height: the texture's size in texels.
  void RenderQuad(
    vtkOpenGLRenderWindow* renWin, vtkRenderer* renderer, int imageWidth, int imageHeight);

  vtkNew<vtkTextureObject> Texture;
  std::unique_ptr<vtkOpenGLQuadHelper> QuadHelper;
  vtkWeakPointer<vtkOpenGLRenderWindow> Context; // window the GL resources belong to
  std::vector<float> TexelData;                  // CPU staging buffer, RG interleaved
  bool EncodedIds = false;
  bool DepthWrites = true;

private:
  vtkScanlineDepthCompositor(const vtkScanlineDepthCompositor&) = delete;
  void operator=(const vtkScanlineDepthCompositor&) = delete;
};

#endif
