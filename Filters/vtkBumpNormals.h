/**
 * @class   vtkBumpNormals
 * @brief   perturbs point normals by a height function (Blinn's bump mapping, per vertex)
 *
 * vtkBumpNormals perturbs the point normals of a surface as Blinn (1978) does, so that shading
 * shows the detail of a height function F without displacing any point:
 *
 *     N' = N + (F_u (N x P_v) - F_v (N x P_u)) / |N|,   N = P_u x P_v,   then normalised,
 *
 * (DESIGN.md §1; the arithmetic is the VTK-free Filters/Core/BumpMap.h that the renderer also
 * uses per pixel). F = BumpScale * height, from one of two sources:
 *
 * - a height image (SetHeightImageConnection() / SetHeightImageData(), input port 1): a 2D
 *   vtkImageData (one slice in z, e.g. from vtkPNGReader), sampled through the input's texture
 *   coordinates (point data TCoords, at least two components) with texel (i, j) centred at
 *   ((i + 0.5) / width, (j + 0.5) / height) and row 0 at v = 0. F_u and F_v are central
 *   differences of the texels, bilinearly interpolated (Filters/Core/BumpMap.h), at each vertex's
 *   own (u, v); P_u, P_v come from each triangle's (u, v) parameterisation. Wrap sets what lies
 *   beyond [0, 1]: REPEAT (default) or CLAMP. The image's point scalars are the height: one
 *   component (or two, gray + alpha) as is, three or four (RGB, RGBA) as Rec. 709 luminance.
 *   The image's origin and spacing play no part: only its texel grid.
 * - a point-data scalar array (SetHeightArrayName()), used when no height image is connected:
 *   each triangle's own geometry is its parameterisation, P = p0 + u (p1 - p0) + v (p2 - p0),
 *   with F linear over it (F_u = F1 - F0, F_v = F2 - F0), so the offset is the height's surface
 *   gradient on the triangle; no texture coordinates are needed.
 *
 * Each vertex gets the average of the offsets of the triangles around it, computed with the
 * vertex's own normal, weighted by the triangle's corner angle at the vertex (as
 * vtkBoundaryAwareNormals weights by default: independent of how a surface is tessellated; on a
 * regular grid it makes the array mode's gradient the central difference, error O(h^2)); then
 * n' = normalize(n + BumpScale * offset). A positive height raises the surface towards the
 * normals whatever the orientation of the (u, v) parameterisation. Polygons are split into
 * fans and triangle strips into their triangles for this; the output keeps the input's cells.
 *
 * Input normals (point data, the active normals) are required; when the input has none they are
 * computed with vtkBoundaryAwareNormals (its defaults: angle weighting, feature angle 30,
 * splitting), whose output - with points duplicated along sharp edges, all point data copied -
 * is then the surface this filter perturbs and outputs. An input with neither normals nor
 * polygons or strips to compute them from (only points, vertices or lines) has nothing to bump
 * and passes unchanged.
 *
 * Output: the input (shallow copy) with point data "Normals" (float32, the active normals) in
 * place of the input's normals, and the input's field data either way. Perturbed normals are unit
 * length. A vertex whose offset is zero (a flat height, no triangle with a usable frame) keeps its
 * input normal bit for bit. A BumpScale of 0 gives the input normals array unchanged
 * (bit-identical, same type, renamed "Normals" if needed).
 *
 * Robustness: a triangle degenerate in (u, v) or in space contributes nothing (no NaN). Errors
 * (vtkErrorMacro, empty output): neither a height image nor a height array name; an array name
 * the input does not have, or an array with other than one component; a height image that is
 * not 2D, is empty or has no point scalars; no texture coordinates in image mode; a non-finite
 * BumpScale; normals with the wrong number of tuples or components; what
 * vtkBoundaryAwareNormals::ValidatePolyData() rejects (cells referencing missing points, NaN or
 * infinite coordinates, a point or cell array shorter than the points or cells), whether or not
 * the normals are computed. An input without points gives an empty output and no error. With
 * both a height image and an array name, the image is used and a warning says so.
 *
 * @sa vtkBoundaryAwareNormals vtkPolyDataNormals
 */

#ifndef vtkBumpNormals_h
#define vtkBumpNormals_h

#include "ScanShadeFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // For ExtractHeightSamples
#include <vector> // For ExtractHeightSamples

class vtkBoundaryAwareNormals;
class vtkImageData;
namespace scanshade
{
struct HeightMap;
}

class SCANSHADEFILTERS_EXPORT vtkBumpNormals : public vtkPolyDataAlgorithm
{
public:
  static vtkBumpNormals* New();
  vtkTypeMacro(vtkBumpNormals, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * What the height image holds beyond the texture coordinates [0, 1].
   */
  enum WrapType
  {
    REPEAT = 0,
    CLAMP = 1
  };

  ///@{
  /**
   * The height image on input port 1 (optional): a 2D vtkImageData sampled through the input's
   * texture coordinates. Pass nullptr to disconnect.
   */
  void SetHeightImageConnection(vtkAlgorithmOutput* output);
  void SetHeightImageData(vtkImageData* image);
  ///@}

  ///@{
  /**
   * Name of a one-component point-data array holding the height at each point (default none);
   * used when no height image is connected.
   */
  vtkSetStringMacro(HeightArrayName);
  vtkGetStringMacro(HeightArrayName);
  ///@}

  ///@{
  /**
   * The height F is BumpScale times the image's samples or the array's values (default 1). Its
   * sign chooses bumps or dents; 0 leaves the normals bit-identical.
   */
  vtkSetMacro(BumpScale, double);
  vtkGetMacro(BumpScale, double);
  ///@}

  ///@{
  /**
   * The height image's border: REPEAT (default, the image tiles the (u, v) plane) or CLAMP
   * (the edge texels continue; derivatives one-sided at the edge).
   */
  vtkSetClampMacro(Wrap, int, REPEAT, CLAMP);
  vtkGetMacro(Wrap, int);
  void SetWrapToRepeat() { this->SetWrap(REPEAT); }
  void SetWrapToClamp() { this->SetWrap(CLAMP); }
  const char* GetWrapAsString();
  ///@}

  /**
   * True when the last execution computed the input's normals with vtkBoundaryAwareNormals.
   */
  vtkGetMacro(NormalsComputed, bool);

  /**
   * The height samples of a 2D image as this filter reads them: width, height, and
   * width * height floats, x fastest, row 0 at the bottom (one component as is, two as the first,
   * three or four as Rec. 709 luminance). Returns false with a message in error for an image
   * that is null, not 2D, empty or without point scalars. For other users of the same height
   * images (the renderer's per-pixel bump mapping, the command line).
   */
  static bool ExtractHeightSamples(
    vtkImageData* image, int& width, int& height, std::vector<float>& samples, std::string& error);

protected:
  vtkBumpNormals();
  ~vtkBumpNormals() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* HeightArrayName = nullptr;
  double BumpScale = 1.0;
  int Wrap = REPEAT;
  bool NormalsComputed = false;

private:
  vtkBumpNormals(const vtkBumpNormals&) = delete;
  void operator=(const vtkBumpNormals&) = delete;

  bool ValidateInput(vtkPolyData* input, vtkImageData* image, scanshade::HeightMap& map);

  vtkBoundaryAwareNormals* NormalsFilter = nullptr;
};

#endif
