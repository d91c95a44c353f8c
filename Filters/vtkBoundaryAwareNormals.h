/**
 * @class   vtkBoundaryAwareNormals
 * @brief   averaged vertex normals that keep surface discontinuities (OpenMesh topology)
 *
 * vtkBoundaryAwareNormals computes one normal per vertex *and per surface meeting at the
 * vertex*: the normal of a vertex is the (weighted) average of the facet normals of the faces
 * around it that belong to the same surface, and a vertex where several surfaces meet is
 * duplicated once per surface so that each keeps its own normal (the discontinuity is preserved).
 *
 * Two faces adjacent across an edge belong to the same surface unless one of these separates them
 * (all of them can be combined):
 * - a region label: an integer cell-data array (SetRegionArrayName(), or the VTK/ParaView array
 *   selection SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, name));
 *   faces with different labels never share a normal;
 * - the feature angle (Splitting on, FeatureAngle, default 30 degrees): the angle between the two
 *   facet normals is larger than FeatureAngle;
 * - a mesh boundary edge, or a non-manifold edge (three or more faces, or two faces whose windings
 *   disagree): these always separate. A non-manifold ("bow-tie") vertex where several fans of
 *   faces touch gets one copy per fan. No face is ever dropped.
 *
 * The topology is an OpenMesh half-edge mesh (PolyMesh, so polygons stay polygons). It is built
 * directly from the cell arrays: each vertex fan becomes one OpenMesh vertex, so OpenMesh's
 * add_face() never has to refuse a face ("complex edge"/"complex vertex"); this is the vertex
 * splitting OpenMesh's own importer does when add_face() fails, but per fan instead of per face.
 * The mesh is kept between executions: when only FeatureAngle, Splitting, Weighting, the region
 * array, ComputeCellNormals or the original-id options change and the input's MTime is unchanged,
 * only the per-vertex work is redone (see GetMeshReused()). Per-vertex work runs through
 * vtkSMPTools with whatever backend the application selected (the filter never changes it), and
 * the result is bit-identical whatever the number of threads: each vertex sums its faces in a
 * fixed (half-edge ring) order, with no floating-point atomics.
 *
 * Weighting of the average (SetWeighting()):
 * - UNWEIGHTED: the plain average of the unit facet normals (the lecture's definition);
 * - AREA: facet normals weighted by the face area;
 * - ANGLE (default): weighted by the face's corner angle at the vertex (Thuermer and Wuethrich
 *   1998), which does not depend on how a surface is tessellated.
 * Measured by TestBoundaryAwareNormalsAccuracy (mean / max angular error in degrees against the
 * analytic normal over the interior points; "perturbed" = every grid point moved in parameter space
 * by up to 20% of a cell and each quad's diagonal chosen at random, fixed seed):
 *
 * | surface (triangles)          | Unweighted      | Area            | Angle           |
 * |------------------------------|-----------------|-----------------|-----------------|
 * | sphere 48x24, regular        | 0.1100 / 0.7651 | 0.3337 / 1.2680 | 0.0964 / 0.1547 |
 * | sphere 48x24, perturbed      | 0.9107 / 2.7895 | 1.2079 / 3.9873 | 0.3923 / 1.2948 |
 * | torus 48x24, regular         | 0.1042 / 0.1648 | 0.2076 / 0.3081 | 0.1972 / 0.3116 |
 * | torus 48x24, perturbed       | 1.6491 / 5.1525 | 2.1919 / 6.7054 | 0.8377 / 3.2920 |
 * | height field 32x32, regular  | 0.1462 / 0.1975 | 0.1360 / 0.1958 | 0.1251 / 0.1738 |
 * | height field 32x32, perturbed| 0.5655 / 2.5021 | 0.6632 / 2.7876 | 0.4027 / 2.5885 |
 *
 * Angle weighting has the lowest mean error in 5 of the 6 cases (the regular torus, whose
 * triangles are all alike, favours Unweighted) and by far the lowest mean over all of them
 * (Unweighted 0.58, Area 0.79, Angle 0.34 degrees): it is the default. On irregular meshes it
 * roughly halves the error of the lecture's plain average.
 *
 * Output:
 * - point data "Normals" (float32, unit length), with every other input point array copied to
 *   the duplicated points (the input's own normals are not copied). Output points
 *   0..N-1 are the input points in order (each keeps its first surface); duplicates follow.
 *   A point used by no face (or only by a degenerate one, see below) gets the normal (0,0,0).
 * - optionally (GenerateOriginalPointIds) a vtkIdTypeArray point array, named
 *   OriginalPointIdsArrayName ("OriginalPointIds"), giving each output point's input point id.
 * - cells: vertices and lines are passed through; polygons keep their input order and their
 *   number of points; triangle strips are decomposed into triangles (their degenerate connector
 *   triangles dropped), appended after the polygons as VTK orders cells, with the strip's cell
 *   data copied to each triangle, so cell data stays aligned with the cells. Cell data are passed
 *   unchanged otherwise.
 * - optionally (ComputeCellNormals) cell data "Normals" (float32): the unit facet normal of each
 *   polygon (Newell's method), (0,0,0) for vertices, lines and degenerate polygons.
 * - field data: the input's, passed through.
 *
 * Options:
 * - Consistency (default on): orient the faces of each connected component consistently (as
 *   vtkPolyDataNormals does), reordering the points of reversed polygons. Off: faces whose
 *   winding disagrees with a neighbour are treated as separated by a non-manifold edge.
 * - AutoOrient (default off): after Consistency, reverse each connected component whose signed
 *   volume is negative, so that normals point outwards on closed surfaces (on open surfaces the
 *   volume is measured against the component's first point and the result is only a heuristic).
 *
 * Robustness: zero-area and collinear faces contribute nothing (never NaN); a surface at a vertex
 * whose weighted sum is zero falls back to the normal of one of its faces; a polygon with fewer
 * than three points or a repeated point (such as vtkCleanPolyData leaves, (0,1,2,2)) is kept in
 * the output but takes no part in the surfaces' normals: a point that only such polygons use
 * takes their normals summed by area and normalised (zero if they have none), as
 * vtkPolyDataNormals gives every point of a polygon its normal;
 * NaN or infinite coordinates, cells referencing missing points and point or cell arrays shorter
 * than the points or cells give vtkErrorMacro and an empty output (see ValidatePolyData()). An
 * input without polygons or triangle strips (only points, vertices or lines) has no facet to take
 * a normal from: it passes unchanged, all its arrays included, as vtkPolyDataNormals passes it
 * (no "Normals", OriginalPointIds or cell normals are added).
 *
 * Speed (BenchNormals, 2 cores, STDThread backend, feature angle 30, 1M triangles, medians of 7):
 * a sphere takes 244-282 ms with the mesh built and 48 ms with the mesh reused, against 860 ms for
 * vtkPolyDataNormals (splitting, consistency) and 132 ms for vtkTriangleMeshPointNormals; a box
 * with sharp edges 210-277 ms / 50 ms against 800 ms. Most of the first figure is the first touch
 * of fresh memory (page faults); with warm allocator pages the whole build takes about 105 ms.
 *
 * @sa vtkPolyDataNormals vtkTriangleMeshPointNormals
 */

#ifndef vtkBoundaryAwareNormals_h
#define vtkBoundaryAwareNormals_h

#include "ScanShadeFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // For std::unique_ptr
#include <string> // For ValidatePolyData

class SCANSHADEFILTERS_EXPORT vtkBoundaryAwareNormals : public vtkPolyDataAlgorithm
{
public:
  static vtkBoundaryAwareNormals* New();
  vtkTypeMacro(vtkBoundaryAwareNormals, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * How facet normals are weighted in a vertex's average.
   */
  enum WeightingType
  {
    UNWEIGHTED = 0,
    AREA = 1,
    ANGLE = 2
  };

  ///@{
  /**
   * Weighting of the facet normals (default ANGLE, the most accurate measured; see above).
   */
  vtkSetClampMacro(Weighting, int, UNWEIGHTED, ANGLE);
  vtkGetMacro(Weighting, int);
  void SetWeightingToUnweighted() { this->SetWeighting(UNWEIGHTED); }
  void SetWeightingToArea() { this->SetWeighting(AREA); }
  void SetWeightingToAngle() { this->SetWeighting(ANGLE); }
  const char* GetWeightingAsString();
  ///@}

  ///@{
  /**
   * Feature angle in degrees (default 30): two adjacent faces whose normals differ by more than
   * this belong to different surfaces when Splitting is on.
   */
  vtkSetClampMacro(FeatureAngle, double, 0.0, 180.0);
  vtkGetMacro(FeatureAngle, double);
  ///@}

  ///@{
  /**
   * Turn the feature-angle test on or off (default on). Region labels, boundaries and
   * non-manifold edges separate surfaces either way.
   */
  vtkSetMacro(Splitting, vtkTypeBool);
  vtkGetMacro(Splitting, vtkTypeBool);
  vtkBooleanMacro(Splitting, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Name of an integer cell-data array of region labels; faces with different labels never
   * share a normal. nullptr or "" (default) means no labels. This is the same setting as
   * SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, name).
   * A name that the input does not have gives a warning and no labels.
   */
  void SetRegionArrayName(const char* name);
  const char* GetRegionArrayName();
  ///@}

  ///@{
  /**
   * Orient faces consistently within each connected component (default on).
   */
  vtkSetMacro(Consistency, vtkTypeBool);
  vtkGetMacro(Consistency, vtkTypeBool);
  vtkBooleanMacro(Consistency, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Orient each connected component outwards (positive signed volume); default off.
   */
  vtkSetMacro(AutoOrient, vtkTypeBool);
  vtkGetMacro(AutoOrient, vtkTypeBool);
  vtkBooleanMacro(AutoOrient, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Also output cell data "Normals", the unit facet normals (default off).
   */
  vtkSetMacro(ComputeCellNormals, vtkTypeBool);
  vtkGetMacro(ComputeCellNormals, vtkTypeBool);
  vtkBooleanMacro(ComputeCellNormals, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Output a point array (vtkIdTypeArray) with the input point id of each output point
   * (default off), named OriginalPointIdsArrayName (default "OriginalPointIds").
   */
  vtkSetMacro(GenerateOriginalPointIds, vtkTypeBool);
  vtkGetMacro(GenerateOriginalPointIds, vtkTypeBool);
  vtkBooleanMacro(GenerateOriginalPointIds, vtkTypeBool);
  vtkSetStringMacro(OriginalPointIdsArrayName);
  vtkGetStringMacro(OriginalPointIdsArrayName);
  ///@}

  /**
   * True when the last execution reused the OpenMesh mesh of the one before (same input, input
   * MTime and Consistency/AutoOrient; only the other parameters changed).
   */
  vtkGetMacro(MeshReused, bool);

  /**
   * The checks this filter makes before it reads its input (vtkBumpNormals makes them too):
   * every cell's point ids lie in [0, number of points), the coordinates are finite, and no point
   * or cell data array has fewer tuples than the points or cells. Returns false with a message
   * in error for input that fails one of them.
   */
  static bool ValidatePolyData(vtkPolyData* input, std::string& error);

protected:
  vtkBoundaryAwareNormals();
  ~vtkBoundaryAwareNormals() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Weighting = ANGLE;
  double FeatureAngle = 30.0;
  vtkTypeBool Splitting = 1;
  vtkTypeBool Consistency = 1;
  vtkTypeBool AutoOrient = 0;
  vtkTypeBool ComputeCellNormals = 0;
  vtkTypeBool GenerateOriginalPointIds = 0;
  char* OriginalPointIdsArrayName = nullptr;
  bool MeshReused = false;

private:
  vtkBoundaryAwareNormals(const vtkBoundaryAwareNormals&) = delete;
  void operator=(const vtkBoundaryAwareNormals&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Impl;

  bool ValidateInput(vtkPolyData* input);
  vtkDataArray* FindRegionArray(vtkPolyData* input);
};

#endif
