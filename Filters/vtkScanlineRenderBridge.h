// Private to the ScanShade::Filters module: translates VTK objects (data, camera, lights,
// property, actor matrix) into the VTK-free core's structs, runs the core renderer under
// vtkSMPTools, and turns its frame buffer into a vtkImageData. vtkScanlineShade,
// vtkScanlinePolyDataMapper (and through them the ParaView plugin and the command line) share
// this one render path.
#ifndef vtkScanlineRenderBridge_h
#define vtkScanlineRenderBridge_h

#include "Core/Renderer.h"

#include <vtkFloatArray.h>   // For vtkSmartPointer<vtkFloatArray>
#include <vtkSmartPointer.h> // For the kept arrays
#include <vtkType.h>
#include <vtkUnsignedCharArray.h> // For vtkSmartPointer<vtkUnsignedCharArray>
#include <vtkWeakPointer.h>       // For SourceLeaf

#include <functional>

#include <string>
#include <vector>

class vtkActor;
class vtkCamera;
class vtkCompositeDataDisplayAttributes;
class vtkDataObject;
class vtkImageData;
class vtkLightCollection;
class vtkPolyData;
class vtkProperty;
class vtkRenderer;

namespace scanshade
{

/// Where the vertex normals used by Gouraud and Phong shading come from.
enum class NormalsSource
{
  Input,    // the input's point normals; averaged ones where it has none
  Averaged, // always averaged over each surface (the lecture's vertex normal)
  Face      // each triangle's own normal: Gouraud and Phong then look faceted
};
// Averaged normals come from vtkBoundaryAwareNormals: the average over the triangles of the
// same surface, points split where surfaces meet (feature angle, region labels, boundaries).

/// An override of every positional light's AttenuationValues, or none.
struct AttenuationOverride
{
  bool Enabled = false;
  Attenuation Values;
};

/// The attenuation laws offered on top of the lights' own AttenuationValues; the values are
/// those of vtkScanlineShade::AttenuationModes.
enum class AttenuationLaw
{
  FromLights = 0,
  None,
  Lecture,
  InverseSquare
};
AttenuationOverride MakeAttenuationOverride(AttenuationLaw law, double k);

struct MeshRequest
{
  NormalsSource Normals = NormalsSource::Input;
  bool NeedsNormals = true;   // flat shading asks for none
  double FeatureAngle = 30.0; // degrees; surfaces split at sharper edges
  bool Splitting = true;      // off: only region labels and boundaries split
  std::string RegionArray;    // integer cell array of surface labels, or empty
  // Bump mapping. A height image is applied per pixel (Phong) or per facet (flat) by the core,
  // through texture coordinates; per vertex (Gouraud) by vtkBumpNormals. A height array is
  // always per vertex.
  vtkImageData* BumpImage = nullptr;
  vtkMTimeType BumpImageTime = 0;
  bool BumpPerPixel = false; // the image goes to the core rather than to vtkBumpNormals
  std::string BumpArray;
  double BumpScale = 1.0;
  bool operator==(const MeshRequest& other) const
  {
    return this->Normals == other.Normals && this->NeedsNormals == other.NeedsNormals &&
      this->FeatureAngle == other.FeatureAngle && this->Splitting == other.Splitting &&
      this->RegionArray == other.RegionArray && this->BumpImage == other.BumpImage &&
      this->BumpImageTime == other.BumpImageTime && this->BumpPerPixel == other.BumpPerPixel &&
      this->BumpArray == other.BumpArray && this->BumpScale == other.BumpScale;
  }
};

/// Rec. 709 luminance of an RGB colour: how a colour reduces to the monochrome model.
double Luminance(const double rgb[3]);

/// vtkCamera's composite projection for an image of the given aspect (width / height).
Camera ConvertCamera(vtkCamera* camera, double aspect);

/// The switched-on lights of the collection, headlights and camera lights placed relative to
/// the camera as vtkRenderer places them. With no light on and automaticLight, one white
/// headlight of intensity 1, as vtkRenderer creates when its AutomaticLightCreation is on (VTK's
/// default; ParaView's views turn it off, and draw unlit then).
bool ConvertLights(vtkLightCollection* lights, vtkCamera* camera, bool automaticLight,
  const AttenuationOverride& attenuation, std::vector<Light>& converted, std::string& error);

/// Resets camera on bounds exactly as vtkRenderer::ResetCamera does for a viewport of the
/// given aspect (width / height), clipping range included.
void ResetCamera(vtkCamera* camera, const double bounds[6], double aspect);

/// ka, kd, ks and t from the property, colours reduced to luminance; ambient is the product
/// Ia * ka with Ia the luminance of the renderer's ambient colour.
Material ConvertProperty(vtkProperty* property, const double rendererAmbient[3]);

/// The shading mode for vtkProperty's interpolation constant (VTK_PBR is shaded as Phong).
ShadingMode ShadingModeFromVTK(int interpolation);

/// What vtkScanlinePolyDataMapper renders for an actor in a renderer into an image of size[0] x
/// size[1]: the camera, lights, material and the actor's matrix into scene (its mesh and bump
/// map are the caller's), the mode, background, two-sided lighting and face culling into
/// settings (interpolation and clamping stay as they are). False with the reason in error where
/// a light is unusable.
bool ConvertActor(vtkRenderer* renderer, vtkActor* actor, const AttenuationOverride& attenuation,
  const int size[2], Scene& scene, RenderSettings& settings, std::string& error);

/// The mesh a render needs, from the options vtkScanlineShade and the mapper share: no point
/// normals for flat shading; a bump image per pixel (or per facet) unless shading is Gouraud
/// or perPixelBump is off. Null names mean none.
MeshRequest MakeMeshRequest(ShadingMode mode, int normalsSource, double featureAngle,
  bool splitting, const char* regionArray, vtkImageData* bumpImage, bool perPixelBump,
  const char* bumpArray, double bumpScale);

/// Calls visit on input when it is a vtkPolyData, else on each vtkPolyData leaf of a composite
/// input in the order vtkCompositeDataIterator visits them, leaving out the blocks that blocks
/// (may be null) hides as vtkCompositePolyDataMapper2 does: a block's visibility holds for its
/// whole subtree unless a block below has one of its own. Stops, returning false, at the first
/// visit that returns false. visit also gets the leaf's flat index (0 for a vtkPolyData input).
bool ForEachVisibleLeaf(vtkDataObject* input, vtkCompositeDataDisplayAttributes* blocks,
  const std::function<bool(vtkPolyData*, unsigned int)>& visit);

/// Setup, binning, rasterization and shading milliseconds of a render, in that order.
void GetStageMilliseconds(const RenderStats& stats, double milliseconds[4]);

class RenderBridge
{
public:
  /// Extracts triangles (polygons triangulated, strips expanded, lines and vertices ignored)
  /// and normals from a vtkPolyData or every vtkPolyData leaf of a composite dataset. Cached:
  /// nothing is redone while the input (every leaf of a composite) and the request are
  /// unchanged. On bad input (non-finite coordinates, cells referencing missing points, a
  /// normals or bump array of the wrong size, a bump source with a non-finite BumpScale) returns
  /// false with a one-line reason and leaves the mesh empty; the input is validated before any
  /// filter reads it. A leaf without triangles needs no texture coordinates. Blocks hidden by
  /// blocks (may be null) are left out (see ForEachVisibleLeaf).
  bool UpdateMesh(vtkDataObject* input, const MeshRequest& request, std::string& error,
    vtkCompositeDataDisplayAttributes* blocks = nullptr);
  const TriangleMesh& GetMesh() const { return this->Mesh; }
  /// The height map for per-pixel bump mapping, or null.
  const HeightMap* GetHeightMap() const { return this->Height.IsValid() ? &this->Height : nullptr; }
  /// Where the mesh's triangles come from, for selection: the leaves that gave triangles, in
  /// mesh order, each with its flat index in the composite input (0 for a vtkPolyData input)
  /// and its first triangle; and per triangle, its cell's id within its leaf's vtkPolyData
  /// (polygons and strips numbered after verts and lines, as vtkPolyData numbers them).
  struct SourceLeaf
  {
    vtkWeakPointer<vtkPolyData> Data;
    unsigned int FlatIndex = 0;
    std::size_t FirstTriangle = 0;
  };
  const std::vector<SourceLeaf>& GetSourceLeaves() const { return this->Leaves; }
  const std::vector<vtkIdType>& GetTriangleCells() const { return this->TriangleCells; }
  /// The index in GetSourceLeaves() of the leaf of a triangle of the mesh.
  std::size_t LeafOf(std::size_t triangle) const;
  /// Changes whenever UpdateMesh rebuilds the mesh (not when it finds it up to date).
  std::uint64_t GetMeshGeneration() const { return this->MeshGeneration; }

  /// A source point of a leaf that a point selection shows in at least one pixel: the leaf's
  /// index in GetSourceLeaves(), the point's id in the leaf's vtkPolyData and the eye-space
  /// distance whose window depth is the point's, shifted as it is drawn.
  struct ClaimedPoint
  {
    std::uint32_t Leaf;
    vtkIdType Point;
    float Depth;
  };
  static constexpr std::uint32_t kNoClaim = 0xffffffffu;
  /// What the point passes of a hardware point selection show in the pixels of the last
  /// render (width x height, its Depth in depth: eye-space distance, +inf on background), as
  /// VTK 9.2's OpenGL mappers draw them: every point of the drawn cells (polygons, strips) as a
  /// square of pointSize pixels at the window depth of its vertex less windowShift,
  /// depth-tested (less or equal) against the window depth of the surface (both through
  /// vtkScanlineDepthCompositor::ComputeWindowDepth with zNdcCoefficients) without writing
  /// depth, so that the point drawn last wins a pixel. Cells are drawn in the order of the
  /// leaves and of their cells, each cell's points as its triangles' index buffer lists them
  /// (polygons as fans (0, i, i+1) without triangles with coincident corners, strips as VTK
  /// splits them); a point whose vertex is outside the clip volume is not drawn. claims gets, per
  /// pixel, the index in points of the point shown, kNoClaim where none is. Projects with the
  /// camera and model matrix of the last render.
  void ClaimPoints(const float* depth, int width, int height, const double zNdcCoefficients[4],
    double windowShift, int pointSize, std::vector<std::uint32_t>& claims,
    std::vector<ClaimedPoint>& points) const;

  /// Renders the current mesh into image, in place: its Intensity (active scalars), Depth and
  /// Mask point arrays are the memory the renderer writes, so a frame is never copied. The
  /// arrays of the last frame are reused while nothing but the bridge and image holds them; an
  /// array a caller kept from an earlier frame is never overwritten, and one modified since
  /// (Modified()) is written whole again. threads = 0 uses vtkSMPTools' default
  /// (VTK_SMP_MAX_THREADS); the STDThread backend is chosen when VTK's default is Sequential.
  /// On failure image is left as it was.
  bool Render(Scene scene, const RenderSettings& settings, int threads, vtkImageData* image,
    std::string& error);
  const RenderStats& GetStats() const { return this->Stats; }
  /// The last render's per-pixel triangle ids (FrameBuffer::TriangleId), or null when it was
  /// rendered without RenderSettings::TriangleIds (or failed).
  const std::uint32_t* GetTriangleIds() const
  {
    return this->HasTriangleIds ? this->Frame.TriangleId.data() : nullptr;
  }

private:
  TriangleMesh Mesh;
  std::vector<vtkIdType> TriangleCells;
  std::vector<SourceLeaf> Leaves;
  std::uint64_t MeshGeneration = 0;
  bool HasTriangleIds = false;
  HeightMap Height;
  const vtkDataObject* MeshInput = nullptr;
  vtkMTimeType MeshInputTime = 0;
  MeshRequest MeshRequested;
  const vtkCompositeDataDisplayAttributes* MeshBlocks = nullptr;
  vtkMTimeType MeshBlocksTime = 0;
  bool MeshValid = false;
  Renderer Core;
  FrameBuffer Frame;
  // The projection of the last render, for ClaimPoints.
  Camera LastView;
  glm::dmat4 LastModel{ 1.0 };
  RenderStats Stats;
  // The output arrays of the last frame, reused while no one else holds them.
  vtkSmartPointer<vtkFloatArray> KeptIntensity;
  vtkSmartPointer<vtkFloatArray> KeptDepth;
  vtkSmartPointer<vtkUnsignedCharArray> KeptMask;
  // The latest of their modification times when the last frame was written into them: VTK's
  // times only grow, so writing any of them since (and calling Modified()) changes it.
  vtkMTimeType KeptTime = 0;
  vtkMTimeType KeptArraysTime() const;
};

} // namespace scanshade

#endif
// VTK-HeaderTest-Exclude: vtkScanlineRenderBridge.h
