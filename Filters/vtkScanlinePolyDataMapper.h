/**
 * @class   vtkScanlinePolyDataMapper
 * @brief   A vtkPolyDataMapper that shades on the CPU with the lecture's scanline algorithms.
 *
 * Use it as any mapper: give it to a vtkActor in a vtkRenderer. At render time it takes the
 * renderer's active camera and lights (with none switched on, a headlight if the renderer
 * creates lights automatically, as vtkRenderer does by default and ParaView's views do not), the
 * actor's matrix and vtkProperty -- Interpolation (VTK_FLAT, VTK_GOURAUD, VTK_PHONG; PBR is shaded
 * as Phong), Ambient, Diffuse, Specular, SpecularPower, their colours reduced to Rec. 709
 * luminance, BackfaceCulling and FrontfaceCulling (with both on, back faces only, as VTK culls)
 * -- and the renderer's ambient colour and two-sided lighting, and renders a monochrome image on
 * the CPU with the same render path as vtkScanlineShade.
 *
 * RenderImage() does that without any OpenGL context and returns the vtkImageData (point
 * arrays Intensity, Depth, Mask; see vtkScanlineShade). Inside a live vtkRenderWindow,
 * RenderPiece() renders the image and draws it into the window, depth-composited with the
 * other actors (vtkScanlineDepthCompositor).
 *
 * The input may be a vtkPolyData or a composite dataset of them (ParaView hands mappers a
 * vtkMultiBlockDataSet); block visibilities in a vtkCompositeDataDisplayAttributes hide blocks
 * as in vtkCompositePolyDataMapper2 (block colours and opacities do not apply). Scalars are not
 * coloured: the image is monochrome.
 *
 * Hardware selection (vtkHardwareSelector): while the renderer has a selector, RenderPiece
 * draws, instead of the grey image, the ids of the pass the selector asks for, per pixel of the
 * CPU image: the prop's colour (ACTOR_PASS), the leaf's composite flat index (1 for a
 * vtkPolyData, as vtkOpenGLPolyDataMapper reports), the process id and the cell or point id
 * (low and high 24 bits), as VTK's OpenGL mappers encode them. The ids come from the frame
 * rendered for the first pass, reused while the size, camera, actor matrix and mesh stay the
 * same. Cells: each pixel shows the cell of its triangle, at its depth. Points, as VTK 9.2's
 * vtkOpenGLPolyDataMapper draws every pass of a point selection: each source point of the drawn
 * polygons and strips covers a 6 x 6 pixel square around its vertex, at its window depth less
 * 2/65000, where that is not behind the frame's surface (the one the selector's first, normal
 * render composited); the point drawn last (leaves and cells in order, each cell's points in
 * the order of its triangles' index buffer, fans (0, i, i+1)) wins a pixel, and nothing writes
 * depth. Split or per-corner vertices report their source point. Which of this mapper's points
 * a pixel shows is decided against this mapper's surface alone: where another actor's surface
 * hides the winner but not an earlier point of the same pixel, VTK shows the earlier one and
 * this mapper none. The tests select vtkOpenGLPolyDataMapper's points (see README.md). Where a leaf
 * has the arrays named below, their values are reported instead, as vtkOpenGLPolyDataMapper does.
 */
#ifndef vtkScanlinePolyDataMapper_h
#define vtkScanlinePolyDataMapper_h

#include "ScanShadeFiltersModule.h" // For export macro
#include "vtkPolyDataMapper.h"
#include "vtkSmartPointer.h" // For vtkSmartPointer

#include <memory> // For std::unique_ptr
#include <string> // For std::string
#include <vector> // For std::vector

class vtkCompositeDataDisplayAttributes;
class vtkHardwareSelector;
class vtkImageData;
class vtkScanlineDepthCompositor;
namespace scanshade
{
class RenderBridge;
}

class SCANSHADEFILTERS_EXPORT vtkScanlinePolyDataMapper : public vtkPolyDataMapper
{
public:
  static vtkScanlinePolyDataMapper* New();
  vtkTypeMacro(vtkScanlinePolyDataMapper, vtkPolyDataMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Renders the CPU image and, in a live OpenGL window, draws it depth-composited.
  void RenderPiece(vtkRenderer* renderer, vtkActor* actor) override;

  /// Renders the CPU image for this renderer and actor and returns it; no OpenGL context is
  /// needed. The image has the renderer's size when it sits in a render window, else ImageSize.
  vtkImageData* RenderImage(vtkRenderer* renderer, vtkActor* actor);

  /// The image of the last render (empty before the first, or after bad input). Its arrays are
  /// reused by the next render while nobody else holds them, and only the pixels the last frame
  /// covered are written as background again: a caller that writes into them calls Modified()
  /// on the array (VTK's rule), and the next render writes them whole.
  vtkImageData* GetOutputImage() { return this->Image; }

  ///@{
  /// Image size used when the renderer has no render window (default 512 x 512).
  vtkSetVector2Macro(ImageSize, int);
  vtkGetVector2Macro(ImageSize, int);
  ///@}

  ///@{
  /// As in vtkScanlineShade: perspective-correct interpolation (default on), an override of the
  /// lights' attenuation (default vtkScanlineShade::ATTENUATION_FROM_LIGHTS) and its K, where
  /// vertex normals come from (default vtkScanlineShade::NORMALS_INPUT), clamping to [0,1]
  /// (default on), threads (0: vtkSMPTools' default), and how averaged normals split
  /// surfaces (feature angle 30 degrees, splitting on, no region array).
  vtkSetMacro(PerspectiveCorrect, bool);
  vtkGetMacro(PerspectiveCorrect, bool);
  vtkBooleanMacro(PerspectiveCorrect, bool);
  vtkSetClampMacro(AttenuationMode, int, 0, 3);
  vtkGetMacro(AttenuationMode, int);
  vtkSetClampMacro(AttenuationK, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(AttenuationK, double);
  vtkSetClampMacro(NormalsSource, int, 0, 2);
  vtkGetMacro(NormalsSource, int);
  vtkSetClampMacro(FeatureAngle, double, 0.0, 180.0);
  vtkGetMacro(FeatureAngle, double);
  vtkSetMacro(Splitting, bool);
  vtkGetMacro(Splitting, bool);
  vtkBooleanMacro(Splitting, bool);
  vtkSetStringMacro(RegionArrayName);
  vtkGetStringMacro(RegionArrayName);
  vtkSetMacro(ClampIntensity, bool);
  vtkGetMacro(ClampIntensity, bool);
  vtkBooleanMacro(ClampIntensity, bool);
  vtkSetClampMacro(NumberOfThreads, int, 0, VTK_INT_MAX);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /// Bump mapping as in vtkScanlineShade: a height image (per pixel in Phong, per facet in
  /// flat, per vertex in Gouraud shading) or a point-data height array (per vertex), and the
  /// scale (default 1).
  void SetBumpMap(vtkImageData* heights);
  vtkImageData* GetBumpMap();
  vtkSetMacro(BumpScale, double);
  vtkGetMacro(BumpScale, double);
  vtkSetStringMacro(BumpArrayName);
  vtkGetStringMacro(BumpArrayName);
  ///@}

  ///@{
  /// Block visibilities of a composite input, as vtkCompositePolyDataMapper2 takes them (the
  /// blocks are keyed by their data objects; a hidden block hides its subtree unless a block
  /// below has a visibility of its own). Default none: every block is drawn. The mesh is
  /// extracted again when the attributes are modified.
  void SetCompositeDataDisplayAttributes(vtkCompositeDataDisplayAttributes* attributes);
  vtkCompositeDataDisplayAttributes* GetCompositeDataDisplayAttributes();
  ///@}

  ///@{
  /// Draw the image into a live window in RenderPiece (default on). Off: RenderPiece only
  /// renders the image, which GetOutputImage() returns.
  vtkSetMacro(DrawInWindow, bool);
  vtkGetMacro(DrawInWindow, bool);
  vtkBooleanMacro(DrawInWindow, bool);
  ///@}

  ///@{
  /// Arrays hardware selection reports instead of a cell's own index, its leaf's flat index and
  /// the selector's process id, where a leaf has them (default none): an integer cell-data array
  /// of cell ids (ParaView: vtkOriginalCellIds), an unsigned int one of composite indices
  /// (vtkCompositeIndex; other types are ignored, as VTK's mappers ignore them),
  /// and a point- or cell-data array of process ids (vtkProcessId; a cell takes its first
  /// point's; in a point selection the point's own), used only with the selector's
  /// UseProcessIdFromData; an integer point-data array of point ids (vtkOriginalPointIds), for
  /// point selection.
  vtkSetStringMacro(PointIdArrayName);
  vtkGetStringMacro(PointIdArrayName);
  vtkSetStringMacro(CellIdArrayName);
  vtkGetStringMacro(CellIdArrayName);
  vtkSetStringMacro(CompositeIdArrayName);
  vtkGetStringMacro(CompositeIdArrayName);
  vtkSetStringMacro(ProcessIdArrayName);
  vtkGetStringMacro(ProcessIdArrayName);
  ///@}

  /// The per-pixel triangle ids of the last render (row 0 at the bottom, 0xffffffff on
  /// background), indices into the triangles the mapper made of its input; null unless that
  /// render was a selection pass's. GetSelectionCell maps one back to its cell.
  const unsigned int* GetLastTriangleIds() const;
  /// The cell a triangle of the last mesh comes from: its leaf's flat index in a composite input
  /// (0 for a vtkPolyData) and its id in the leaf. False for an index out of range.
  bool GetSelectionCell(unsigned int triangle, unsigned int& flatIndex, vtkIdType& cellId) const;

  ///@{
  /// Figures of the last CPU render, as vtkScanlineShade gives them.
  double GetLastRenderMilliseconds() const;
  void GetLastStageMilliseconds(double milliseconds[4]) const;
  vtkIdType GetLastNumberOfShadedPixels() const;
  std::string GetLastKernel() const;
  ///@}

  void ReleaseGraphicsResources(vtkWindow* window) override;
  void ComputeBounds() override;

protected:
  vtkScanlinePolyDataMapper();
  ~vtkScanlinePolyDataMapper() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;

  int ImageSize[2] = { 512, 512 };
  bool PerspectiveCorrect = true;
  int AttenuationMode = 0;
  double AttenuationK = 1.0;
  int NormalsSource = 0;
  double FeatureAngle = 30.0;
  bool Splitting = true;
  char* RegionArrayName = nullptr;
  bool ClampIntensity = true;
  int NumberOfThreads = 0;
  bool DrawInWindow = true;
  double BumpScale = 1.0;
  char* BumpArrayName = nullptr;
  char* PointIdArrayName = nullptr;
  char* CellIdArrayName = nullptr;
  char* CompositeIdArrayName = nullptr;
  char* ProcessIdArrayName = nullptr;

private:
  vtkScanlinePolyDataMapper(const vtkScanlinePolyDataMapper&) = delete;
  void operator=(const vtkScanlinePolyDataMapper&) = delete;

  // ids: a selection pass's render, with per-pixel triangle ids (reused when still valid).
  bool Render(vtkRenderer* renderer, vtkActor* actor, const int size[2], bool ids = false);
  void RenderSelectionPass(vtkRenderer* renderer, vtkActor* actor, vtkHardwareSelector* selector);

  // A point selection's per-pixel points, kept from its first pass to the next ones.
  struct PointSelection;
  std::unique_ptr<PointSelection> Points;
  std::unique_ptr<scanshade::RenderBridge> Bridge;
  vtkImageData* Image;
  vtkSmartPointer<vtkScanlineDepthCompositor> Compositor;
  vtkSmartPointer<vtkScanlineDepthCompositor> SelectionCompositor; // EncodedIds on
  vtkSmartPointer<vtkImageData> SelectionImage;
  // What the ids of the last render depend on: equal, a selection pass reuses them.
  std::vector<double> IdsKey;
  vtkSmartPointer<vtkImageData> BumpMap;
  vtkSmartPointer<vtkCompositeDataDisplayAttributes> CompositeAttributes;
};

#endif
