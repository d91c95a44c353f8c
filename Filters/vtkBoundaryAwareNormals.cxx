#include "vtkBoundaryAwareNormals.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <numeric>
#include <set>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkBoundaryAwareNormals);

namespace
{
// Double precision points and normals: the facet normals of small faces far from the origin
// lose too many digits in float, and the output is converted to float once, at the end.
struct MeshTraits : public OpenMesh::DefaultTraits
{
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
using Mesh = OpenMesh::PolyMesh_ArrayKernelT<MeshTraits>;
using Vec3 = OpenMesh::Vec3d;
using Index = int; // OpenMesh handles are int: corner/face/vertex indices share that range
using HH = OpenMesh::HalfedgeHandle;
using VH = OpenMesh::VertexHandle;
using FH = OpenMesh::FaceHandle;

// Unit vector of v, or (0,0,0) when v has no usable length (zero, components all subnormal, or
// overflowed): the one place where a normal is normalised, so no NaN can ever leave it. Where
// |v|^2 underflows (|v| below about 1e-154) it is subnormal or zero and its square root has
// lost digits (v / |v| came out 1.0008 long), so v is first scaled by its largest component;
// every other v takes the plain division, whose results are unchanged.
inline Vec3 SafeNormalize(const Vec3& v, double* length = nullptr)
{
  const double length2 = v.sqrnorm();
  double len = 0.0;
  Vec3 unit(0.0, 0.0, 0.0);
  if (length2 >= std::numeric_limits<double>::min() && std::isfinite(length2))
  {
    len = std::sqrt(length2);
    unit = v / len;
  }
  else if (std::isfinite(length2))
  {
    const double largest = std::max({ std::abs(v[0]), std::abs(v[1]), std::abs(v[2]) });
    if (largest >= std::numeric_limits<double>::min())
    {
      const Vec3 scaled = v / largest; // its largest component is +-1
      const double scaledLength = scaled.norm();
      unit = scaled / scaledLength;
      len = scaledLength * largest;
    }
  }
  if (length)
  {
    *length = len;
  }
  return unit;
}

// Sum of (p_i - p_0) x (p_{i+1} - p_0) over the fan of a polygon: twice its area times its unit
// normal (exactly the cross product for a triangle). Taking p_0 as origin keeps the cancellation
// of large coordinates out of the products.
template <typename PointAt>
Vec3 PolygonAreaVector(int n, PointAt&& pointAt)
{
  Vec3 sum(0.0, 0.0, 0.0);
  if (n < 3)
  {
    return sum; // no area; and a polygon of no points has no pointAt(0)
  }
  const Vec3 p0 = pointAt(0);
  for (int i = 1; i + 1 < n; ++i)
  {
    sum += OpenMesh::cross(pointAt(i) - p0, pointAt(i + 1) - p0);
  }
  return sum;
}

// Input coordinates as double, with direct access for the usual float and double arrays (the
// generic vtkDataArray path costs a virtual call per value).
class PointReader
{
public:
  explicit PointReader(vtkDataArray* a)
    : Array(a)
  {
    if (auto* f = vtkFloatArray::FastDownCast(a))
    {
      this->Float = f->GetPointer(0);
    }
    else if (auto* d = vtkDoubleArray::FastDownCast(a))
    {
      this->Double = d->GetPointer(0);
    }
  }
  Vec3 operator()(vtkIdType p) const
  {
    if (this->Float)
    {
      const float* x = this->Float + 3 * p;
      return Vec3(x[0], x[1], x[2]);
    }
    if (this->Double)
    {
      const double* x = this->Double + 3 * p;
      return Vec3(x[0], x[1], x[2]);
    }
    double x[3];
    this->Array->GetTuple(p, x);
    return Vec3(x[0], x[1], x[2]);
  }

private:
  vtkDataArray* Array;
  const float* Float = nullptr;
  const double* Double = nullptr;
};

bool HasRepeatedId(const int* ids, vtkIdType n)
{
  if (n <= 16)
  {
    for (vtkIdType i = 0; i < n; ++i)
    {
      for (vtkIdType j = i + 1; j < n; ++j)
      {
        if (ids[i] == ids[j])
        {
          return true;
        }
      }
    }
    return false;
  }
  // A std::set, not a sorted std::vector: GCC 12 warns -Wfree-nonheap-object (a false positive)
  // on the vector once this is inlined into the SMP functor.
  std::set<int> seen;
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (!seen.insert(ids[i]).second)
    {
      return true;
    }
  }
  return false;
}

} // namespace

//------------------------------------------------------------------------------
// Everything that depends only on the input (and Consistency/AutoOrient) lives here and is kept
// between executions; see vtkBoundaryAwareNormals::GetMeshReused().
struct vtkBoundaryAwareNormals::Internals
{
  // Cache key.
  bool Valid = false;
  vtkPolyData* Input = nullptr; // compared, never dereferenced
  vtkMTimeType InputMTime = 0;
  bool Consistency = false;
  bool AutoOrient = false;

  // The output polygons, in output order: input polygons, then strip triangles.
  vtkIdType NumberOfInputPoints = 0;
  vtkIdType NumberOfVertsAndLines = 0;
  bool HasStrips = false;
  std::vector<vtkIdType> FaceOffsets; // F + 1
  vtkIdType NumberOfPolys = 0;
  std::vector<Index> Corners;          // input point id of each corner, input order
  std::vector<vtkIdType> StripCell;    // input cell id of each strip triangle
  std::vector<unsigned char> FaceFlip; // 1: output reversed (Consistency and AutoOrient)
  std::vector<Index> FaceMesh;         // OpenMesh face, -1 for a degenerate ("loose") polygon
  std::vector<Index> CornerHalfedge;   // OpenMesh halfedge leaving the corner, -1 when loose

  // The half-edge mesh and what the per-vertex work reads from it.
  Mesh OM;
  std::vector<vtkIdType> VertexOrigin; // OpenMesh vertex -> input point
  std::vector<Vec3> FaceNormal;        // per OpenMesh face: unit, or (0,0,0) when degenerate
  std::vector<double> FaceArea;

  // Scratch used only while building (released afterwards).
  std::vector<Index> CornerNext, CornerPrev, Opposite;
  std::vector<Index> VertexStart, VertexCorners;
  vtkDataArray* InputPoints = nullptr;

  bool Matches(vtkPolyData* input, bool consistency, bool autoOrient) const
  {
    return this->Valid && this->Input == input && this->InputMTime == input->GetMTime() &&
      this->Consistency == consistency && this->AutoOrient == autoOrient;
  }

  void Build(vtkPolyData* input, bool consistency, bool autoOrient);
  void CollectFaces(vtkPolyData* input);
  void BuildVertexCorners();
  void EdgeMates(Index c, int& nOpp, Index& opp, int& nSame, Index& same) const;
  void OrientConsistently();
  void FlipFace(Index f);
  bool MatchEdges();
  void BuildOpenMesh();
  void ComputeFaceGeometry();
  void LooseOnlyNormals(
    vtkDataArray* points, const std::vector<Index>& surfaces, float* normals) const;
  void OrientOutwards();
  void ReleaseScratch();

  Index NumberOfFaces() const { return static_cast<Index>(this->FaceOffsets.size() - 1); }
  vtkIdType InputCell(Index f) const
  {
    return f < this->NumberOfPolys ? this->NumberOfVertsAndLines + f
                                   : this->StripCell[f - this->NumberOfPolys];
  }
  Index FaceOfCorner(Index c) const
  {
    return static_cast<Index>(
      std::upper_bound(this->FaceOffsets.begin(), this->FaceOffsets.end(), c) -
      this->FaceOffsets.begin() - 1);
  }
};

//------------------------------------------------------------------------------
vtkBoundaryAwareNormals::vtkBoundaryAwareNormals()
  : Impl(new Internals)
{
  this->SetOriginalPointIdsArrayName("OriginalPointIds");
}

//------------------------------------------------------------------------------
vtkBoundaryAwareNormals::~vtkBoundaryAwareNormals()
{
  this->SetOriginalPointIdsArrayName(nullptr);
}

//------------------------------------------------------------------------------
// The region array is stored as input array 0, so that SetRegionArrayName() and ParaView's
// array selection (SetInputArrayToProcess) are one setting and cannot disagree.
void vtkBoundaryAwareNormals::SetRegionArrayName(const char* name)
{
  const char* current = this->GetRegionArrayName();
  const bool empty = !name || !*name;
  if ((empty && !current) || (!empty && current && strcmp(current, name) == 0))
  {
    return;
  }
  if (empty)
  {
    this->GetInputArrayInformation(0)->Remove(vtkDataObject::FIELD_NAME());
    this->Modified();
  }
  else
  {
    this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, name);
  }
}

//------------------------------------------------------------------------------
const char* vtkBoundaryAwareNormals::GetRegionArrayName()
{
  vtkInformation* info = this->GetInputArrayInformation(0);
  if (!info || !info->Has(vtkDataObject::FIELD_NAME()))
  {
    return nullptr;
  }
  const char* name = info->Get(vtkDataObject::FIELD_NAME());
  return (name && *name) ? name : nullptr;
}

//------------------------------------------------------------------------------
const char* vtkBoundaryAwareNormals::GetWeightingAsString()
{
  switch (this->Weighting)
  {
    case UNWEIGHTED:
      return "Unweighted";
    case AREA:
      return "Area";
    default:
      return "Angle";
  }
}

//------------------------------------------------------------------------------
vtkDataArray* vtkBoundaryAwareNormals::FindRegionArray(vtkPolyData* input)
{
  const char* name = this->GetRegionArrayName();
  if (!name)
  {
    return nullptr;
  }
  vtkInformation* info = this->GetInputArrayInformation(0);
  if (info->Has(vtkDataObject::FIELD_ASSOCIATION()) &&
    info->Get(vtkDataObject::FIELD_ASSOCIATION()) != vtkDataObject::FIELD_ASSOCIATION_CELLS)
  {
    vtkWarningMacro("Region array '" << name << "' must be a cell array; ignoring it.");
    return nullptr;
  }
  vtkDataArray* array = input->GetCellData()->GetArray(name);
  if (!array)
  {
    vtkWarningMacro("Input has no cell data array '" << name << "'; no region labels used.");
    return nullptr;
  }
  if (array->GetNumberOfComponents() != 1)
  {
    vtkWarningMacro("Region array '" << name << "' has several components; using the first.");
  }
  return array;
}

//------------------------------------------------------------------------------
// Bad input must give an error and an empty output, never a crash: the index arithmetic of this
// filter and of vtkBumpNormals trusts the point ids and the array lengths, and NaN coordinates
// would poison every normal they touch.
bool vtkBoundaryAwareNormals::ValidatePolyData(vtkPolyData* input, std::string& error)
{
  std::ostringstream message;
  const vtkIdType numPts = input->GetNumberOfPoints();
  for (vtkCellArray* ca :
    { input->GetVerts(), input->GetLines(), input->GetPolys(), input->GetStrips() })
  {
    if (!ca || ca->GetNumberOfConnectivityIds() == 0)
    {
      continue;
    }
    double range[2];
    ca->GetConnectivityArray()->GetRange(range, 0);
    if (range[0] < 0 || range[1] >= static_cast<double>(numPts))
    {
      message << "Cells reference point ids outside [0, " << numPts << "): range [" << range[0]
              << ", " << range[1] << "].";
      error = message.str();
      return false;
    }
  }
  bool finite = true;
  if (numPts > 0)
  {
    const PointReader points(input->GetPoints()->GetData());
    for (vtkIdType p = 0; p < numPts && finite; ++p)
    {
      const Vec3 x = points(p);
      finite = std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]);
    }
  }
  if (!finite)
  {
    error = "Input points contain NaN or infinite coordinates.";
    return false;
  }
  // Point and cell arrays are copied (or read) per point and per cell: one shorter than the
  // points or cells would be read out of bounds.
  vtkDataSetAttributes* attributes[2] = { input->GetPointData(), input->GetCellData() };
  const vtkIdType expected[2] = { numPts, input->GetNumberOfCells() };
  const char* what[2] = { "point", "cell" };
  for (int a = 0; a < 2; ++a)
  {
    for (int k = 0; k < attributes[a]->GetNumberOfArrays(); ++k)
    {
      vtkAbstractArray* array = attributes[a]->GetAbstractArray(k);
      if (array && array->GetNumberOfTuples() < expected[a])
      {
        message << "The " << what[a] << " data array '"
                << (array->GetName() ? array->GetName() : "(unnamed)") << "' has "
                << array->GetNumberOfTuples() << " tuples for " << expected[a] << " " << what[a]
                << "s.";
        error = message.str();
        return false;
      }
    }
  }
  return true;
}

//------------------------------------------------------------------------------
// ValidatePolyData(), and the sizes an OpenMesh mesh (int handles) can hold.
bool vtkBoundaryAwareNormals::ValidateInput(vtkPolyData* input)
{
  const vtkIdType numPts = input->GetNumberOfPoints();
  if (numPts >= INT_MAX / 2)
  {
    vtkErrorMacro("Too many points (" << numPts << ") for an OpenMesh mesh.");
    return false;
  }
  vtkIdType corners = 0;
  for (vtkCellArray* ca :
    { input->GetVerts(), input->GetLines(), input->GetPolys(), input->GetStrips() })
  {
    corners += ca ? 3 * ca->GetNumberOfConnectivityIds() : 0; // strips: up to 3 corners per id
  }
  if (corners >= INT_MAX / 2)
  {
    vtkErrorMacro("Too many cell corners for an OpenMesh mesh.");
    return false;
  }
  std::string error;
  if (!ValidatePolyData(input, error))
  {
    vtkErrorMacro(<< error);
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkBoundaryAwareNormals::Internals::Build(
  vtkPolyData* input, bool consistency, bool autoOrient)
{
  this->Valid = false;
  this->InputPoints = input->GetPoints()->GetData();
  this->CollectFaces(input);
  this->BuildVertexCorners();
  // One pass finds the opposite corners and tells whether any face needs reorienting; most
  // meshes are consistent already, so the reorientation (and a second pass) is the rare path.
  if (!this->MatchEdges() && consistency)
  {
    this->OrientConsistently();
    this->MatchEdges();
  }
  this->BuildOpenMesh();
  this->ComputeFaceGeometry();
  if (autoOrient)
  {
    this->OrientOutwards();
  }
  this->ReleaseScratch();
  this->Input = input;
  this->InputMTime = input->GetMTime();
  this->Consistency = consistency;
  this->AutoOrient = autoOrient;
  this->Valid = true;
}

//------------------------------------------------------------------------------
// Polygons are kept whole (OpenMesh's PolyMesh takes n-gons); strips become triangles with VTK's
// alternating winding. A polygon with a repeated point cannot be an OpenMesh face: it is kept
// ("loose") for the output but takes no part in the topology. Consecutive repeats are not
// collapsed either: in Normals.Robustness, (2,1,1,0) would become the reversed twin of the face
// (0,1,2), joined to it across edge 0-2, and turn that face's normal at point 0 to -z.
void vtkBoundaryAwareNormals::Internals::CollectFaces(vtkPolyData* input)
{
  this->NumberOfInputPoints = input->GetNumberOfPoints();
  this->NumberOfVertsAndLines = input->GetNumberOfVerts() + input->GetNumberOfLines();
  this->NumberOfPolys = input->GetNumberOfPolys();
  this->HasStrips = input->GetNumberOfStrips() > 0;
  this->StripCell.clear();

  // Polygons: the offsets and connectivity are copied as they are (in parallel: this is memory
  // bound, and the first touch of fresh pages is the expensive part).
  vtkCellArray* polys = input->GetPolys();
  const vtkIdType numPolys = this->NumberOfPolys;
  this->FaceOffsets.resize(numPolys + 1);
  this->FaceOffsets[0] = 0;
  this->Corners.resize(polys->GetNumberOfConnectivityIds());
  polys->Visit(
    [&](auto& state)
    {
      const auto* offsets = state.GetOffsets()->GetPointer(0);
      const auto* conn = state.GetConnectivity()->GetPointer(0);
      vtkSMPTools::For(0, numPolys,
        [&](vtkIdType begin, vtkIdType end)
        {
          for (vtkIdType cell = begin; cell < end; ++cell)
          {
            this->FaceOffsets[cell + 1] = static_cast<vtkIdType>(offsets[cell + 1]);
            for (auto k = offsets[cell]; k < offsets[cell + 1]; ++k)
            {
              this->Corners[k] = static_cast<Index>(conn[k]);
            }
          }
        });
    });

  if (this->HasStrips)
  {
    const vtkIdType firstStrip = this->NumberOfVertsAndLines + numPolys;
    input->GetStrips()->Visit(
      [&](auto& state)
      {
        const vtkIdType n = state.GetNumberOfCells();
        const auto* offsets = state.GetOffsets()->GetPointer(0);
        const auto* conn = state.GetConnectivity()->GetPointer(0);
        for (vtkIdType cell = 0; cell < n; ++cell)
        {
          for (auto k = offsets[cell]; k + 2 < offsets[cell + 1]; ++k)
          {
            const bool odd = ((k - offsets[cell]) & 1) != 0;
            const Index tri[3] = { static_cast<Index>(conn[odd ? k + 1 : k]),
              static_cast<Index>(conn[odd ? k : k + 1]), static_cast<Index>(conn[k + 2]) };
            if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2])
            {
              continue; // a strip's connector triangle, not a face
            }
            this->Corners.insert(this->Corners.end(), tri, tri + 3);
            this->FaceOffsets.push_back(static_cast<vtkIdType>(this->Corners.size()));
            this->StripCell.push_back(firstStrip + cell);
          }
        }
      });
  }

  const Index numFaces = this->NumberOfFaces();
  this->FaceFlip.assign(numFaces, 0);
  this->FaceMesh.resize(numFaces);
  const Index numCorners = static_cast<Index>(this->Corners.size());
  this->CornerNext.resize(numCorners);
  this->CornerPrev.resize(numCorners);
  vtkSMPTools::For(0, numFaces,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType f = begin; f < end; ++f)
      {
        const vtkIdType b = this->FaceOffsets[f];
        const vtkIdType n = this->FaceOffsets[f + 1] - b;
        const bool loose = n < 3 || HasRepeatedId(this->Corners.data() + b, n);
        this->FaceMesh[f] = loose ? -2 : 0; // numbered in BuildOpenMesh
        for (vtkIdType i = 0; i < n; ++i)
        {
          this->CornerNext[b + i] = static_cast<Index>(b + (i + 1 == n ? 0 : i + 1));
          this->CornerPrev[b + i] = static_cast<Index>(b + (i == 0 ? n - 1 : i - 1));
        }
      }
    });
}

//------------------------------------------------------------------------------
// Vertex -> corners (counting sort, input order within a vertex so the result is deterministic).
void vtkBoundaryAwareNormals::Internals::BuildVertexCorners()
{
  const vtkIdType numPts = this->NumberOfInputPoints;
  const Index numFaces = this->NumberOfFaces();
  this->VertexStart.assign(numPts + 1, 0);
  for (Index f = 0; f < numFaces; ++f)
  {
    if (this->FaceMesh[f] == -2)
    {
      continue;
    }
    for (vtkIdType c = this->FaceOffsets[f]; c < this->FaceOffsets[f + 1]; ++c)
    {
      ++this->VertexStart[this->Corners[c] + 1];
    }
  }
  for (vtkIdType p = 0; p < numPts; ++p)
  {
    this->VertexStart[p + 1] += this->VertexStart[p];
  }
  this->VertexCorners.resize(this->VertexStart[numPts]);
  std::vector<Index> fill(this->VertexStart.begin(), this->VertexStart.end() - 1);
  for (Index f = 0; f < numFaces; ++f)
  {
    if (this->FaceMesh[f] == -2)
    {
      continue;
    }
    for (vtkIdType c = this->FaceOffsets[f]; c < this->FaceOffsets[f + 1]; ++c)
    {
      this->VertexCorners[fill[this->Corners[c]]++] = static_cast<Index>(c);
    }
  }
}

//------------------------------------------------------------------------------
// The other faces on the undirected edge from corner c to the next corner of its face: nOpp of
// them run the edge the other way (a consistent neighbour), nSame the same way. Every such face
// has a corner at the edge's far end, so scanning that vertex's corners finds them all.
void vtkBoundaryAwareNormals::Internals::EdgeMates(
  Index c, int& nOpp, Index& opp, int& nSame, Index& same) const
{
  const Index nextC = this->CornerNext[c];
  const Index a = this->Corners[c];
  const Index b = this->Corners[nextC];
  nOpp = nSame = 0;
  opp = same = -1;
  for (Index i = this->VertexStart[b]; i < this->VertexStart[b + 1]; ++i)
  {
    const Index k = this->VertexCorners[i];
    if (k == nextC)
    {
      continue;
    }
    if (this->Corners[this->CornerNext[k]] == a)
    {
      ++nOpp;
      opp = k;
    }
    else if (this->Corners[this->CornerPrev[k]] == a)
    {
      ++nSame;
      same = this->CornerPrev[k];
    }
  }
}

//------------------------------------------------------------------------------
void vtkBoundaryAwareNormals::Internals::FlipFace(Index f)
{
  this->FaceFlip[f] ^= 1;
  for (vtkIdType c = this->FaceOffsets[f]; c < this->FaceOffsets[f + 1]; ++c)
  {
    std::swap(this->CornerNext[c], this->CornerPrev[c]);
  }
}

//------------------------------------------------------------------------------
// As vtkPolyDataNormals: a traversal over manifold edges reverses each face that runs a shared
// edge the same way as its already-oriented neighbour. Serial, but only run when MatchEdges()
// found such an edge.
void vtkBoundaryAwareNormals::Internals::OrientConsistently()
{
  const Index numFaces = this->NumberOfFaces();
  std::vector<unsigned char> visited(numFaces, 0);
  std::vector<Index> stack;
  for (Index seed = 0; seed < numFaces; ++seed)
  {
    if (visited[seed] || this->FaceMesh[seed] == -2)
    {
      continue;
    }
    visited[seed] = 1;
    stack.push_back(seed);
    while (!stack.empty())
    {
      const Index f = stack.back();
      stack.pop_back();
      for (vtkIdType c = this->FaceOffsets[f]; c < this->FaceOffsets[f + 1]; ++c)
      {
        int nOpp, nSame;
        Index opp, same;
        this->EdgeMates(static_cast<Index>(c), nOpp, opp, nSame, same);
        if (nOpp + nSame != 1)
        {
          continue; // boundary or non-manifold: no orientation to propagate
        }
        const Index g = this->FaceOfCorner(nOpp ? opp : same);
        if (!visited[g])
        {
          visited[g] = 1;
          if (nSame)
          {
            this->FlipFace(g);
          }
          stack.push_back(g);
        }
      }
    }
  }
}

//------------------------------------------------------------------------------
// An edge is a manifold OpenMesh edge only when exactly two faces use it, in opposite directions.
// Everything else (three or more faces, or windings that disagree) is cut: each of its faces sees
// a boundary there. This is what makes OpenMesh's "complex edge" impossible below.
// Returns false when some edge is shared by exactly two faces whose windings disagree.
bool vtkBoundaryAwareNormals::Internals::MatchEdges()
{
  const Index numFaces = this->NumberOfFaces();
  this->Opposite.resize(this->Corners.size());
  std::vector<unsigned char> consistent(numFaces, 1);
  vtkSMPTools::For(0, numFaces,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType f = begin; f < end; ++f)
      {
        const bool loose = this->FaceMesh[f] == -2;
        for (vtkIdType c = this->FaceOffsets[f]; c < this->FaceOffsets[f + 1]; ++c)
        {
          this->Opposite[c] = -1;
          if (loose)
          {
            continue;
          }
          int nOpp, nSame;
          Index opp, same;
          this->EdgeMates(static_cast<Index>(c), nOpp, opp, nSame, same);
          if (nOpp == 1 && nSame == 0)
          {
            this->Opposite[c] = opp;
          }
          else if (nOpp == 0 && nSame == 1)
          {
            consistent[f] = 0;
          }
        }
      }
    });
  return std::find(consistent.begin(), consistent.end(), 0) == consistent.end();
}

//------------------------------------------------------------------------------
// Builds the OpenMesh connectivity directly instead of through add_face(): add_face() costs a
// search per corner and refuses non-manifold faces, which OpenMesh's importer then detaches by
// duplicating all their vertices. Here each vertex is split into its fans first (the faces around
// it connected through manifold edges): every fan is a disk or half-disk, so it becomes one
// OpenMesh vertex, the "complex vertex"/"complex edge" cases cannot arise and no face is dropped.
void vtkBoundaryAwareNormals::Internals::BuildOpenMesh()
{
  const vtkIdType numPts = this->NumberOfInputPoints;
  const Index numFaces = this->NumberOfFaces();
  const Index numCorners = static_cast<Index>(this->Corners.size());
  const std::vector<Index>& next = this->CornerNext;
  const std::vector<Index>& prev = this->CornerPrev;
  const std::vector<Index>& opp = this->Opposite;

  // 1. Fans around each vertex. Across its outgoing edge a corner c meets corner
  // next[opp[c]] of the neighbour face at the same vertex; across its incoming edge, opp[prev[c]].
  std::vector<Index> fan(numCorners, -1);
  std::vector<Index> boundaryNext(numCorners, -1);   // boundary corner -> corner whose boundary
                                                     // halfedge follows its own
  std::vector<unsigned char> fanHead(numCorners, 0); // 1: first corner of an open fan, 2: closed
  std::vector<Index> fanCount(numPts, 0);
  vtkSMPTools::For(0, numPts,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType v = begin; v < end; ++v)
      {
        const Index first = this->VertexStart[v];
        const Index last = this->VertexStart[v + 1];
        const Index guard = last - first + 1; // a fan never has more corners than its vertex
        Index fans = 0;
        for (Index i = first; i < last; ++i)
        {
          const Index k = this->VertexCorners[i];
          if (fan[k] >= 0)
          {
            continue;
          }
          Index s = k;
          bool closed = false;
          for (Index steps = 0; steps < guard; ++steps)
          {
            const Index o = opp[prev[s]];
            if (o < 0)
            {
              break;
            }
            s = o;
            if (s == k)
            {
              closed = true;
              break;
            }
          }
          Index c = s;
          for (Index steps = 0; steps < guard; ++steps)
          {
            fan[c] = fans;
            const Index o = opp[c];
            if (o < 0)
            {
              boundaryNext[c] = prev[s];
              break;
            }
            c = next[o];
            if (c == s)
            {
              break;
            }
          }
          fanHead[s] = closed ? 2 : 1;
          ++fans;
        }
        fanCount[v] = fans;
      }
    });

  // 2. Number the OpenMesh vertices (fan 0 keeps the input id, later fans are appended), faces
  // and edges. Serial prefix sums: cheap, and they fix the numbering whatever the thread count.
  std::vector<Index> extraBase(numPts, 0);
  Index numVertices = static_cast<Index>(numPts);
  for (vtkIdType v = 0; v < numPts; ++v)
  {
    extraBase[v] = numVertices;
    numVertices += std::max(fanCount[v] - 1, 0);
  }
  auto meshVertex = [&](Index c) -> Index
  {
    const vtkIdType v = this->Corners[c];
    return fan[c] == 0 ? static_cast<Index>(v) : extraBase[v] + fan[c] - 1;
  };
  Index numMeshFaces = 0;
  this->CornerHalfedge.resize(numCorners);
  Index numEdges = 0;
  for (Index f = 0; f < numFaces; ++f)
  {
    const bool loose = this->FaceMesh[f] == -2;
    this->FaceMesh[f] = loose ? -1 : numMeshFaces++;
    for (Index c = static_cast<Index>(this->FaceOffsets[f]); c < this->FaceOffsets[f + 1]; ++c)
    {
      this->CornerHalfedge[c] = (!loose && (opp[c] < 0 || c < opp[c])) ? 2 * numEdges++ : -1;
    }
  }
  for (Index c = 0; c < numCorners; ++c)
  {
    if (opp[c] >= 0 && c > opp[c])
    {
      this->CornerHalfedge[c] = this->CornerHalfedge[opp[c]] + 1;
    }
  }

  // 3. The mesh itself: all storage at once, then each face writes its own halfedges.
  Mesh& om = this->OM;
  const PointReader points(this->InputPoints);
  om.clean();
  om.resize(numVertices, numEdges, numMeshFaces);
  this->VertexOrigin.resize(numVertices);
  vtkSMPTools::For(0, numPts,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType v = begin; v < end; ++v)
      {
        const Vec3 p = points(v);
        om.point(VH(static_cast<int>(v))) = p;
        this->VertexOrigin[v] = v;
        for (Index i = 1; i < fanCount[v]; ++i)
        {
          om.point(VH(extraBase[v] + i - 1)) = p;
          this->VertexOrigin[extraBase[v] + i - 1] = v;
        }
      }
    });
  const std::vector<Index>& he = this->CornerHalfedge;
  vtkSMPTools::For(0, numFaces,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType f = begin; f < end; ++f)
      {
        const Index mf = this->FaceMesh[f];
        if (mf < 0)
        {
          continue;
        }
        const Index c0 = static_cast<Index>(this->FaceOffsets[f]);
        om.set_halfedge_handle(FH(mf), HH(he[c0]));
        Index c = c0;
        do
        {
          const HH h(he[c]);
          om.set_vertex_handle(h, VH(meshVertex(next[c])));
          om.set_face_handle(h, FH(mf));
          om.set_next_halfedge_handle(h, HH(he[next[c]]));
          if (opp[c] < 0)
          {
            const HH b(he[c] ^ 1);
            om.set_vertex_handle(b, VH(meshVertex(c)));
            om.set_next_halfedge_handle(b, HH(he[boundaryNext[c]] ^ 1));
          }
          if (fanHead[c])
          {
            // OpenMesh expects a boundary vertex to point at its outgoing boundary halfedge.
            om.set_halfedge_handle(
              VH(meshVertex(c)), HH(fanHead[c] == 1 ? (he[prev[c]] ^ 1) : he[c]));
          }
          c = next[c];
        } while (c != c0);
      }
    });
}

//------------------------------------------------------------------------------
void vtkBoundaryAwareNormals::Internals::ComputeFaceGeometry()
{
  const Index numFaces = this->NumberOfFaces();
  const Index numMeshFaces = static_cast<Index>(this->OM.n_faces());
  this->FaceNormal.resize(numMeshFaces);
  this->FaceArea.resize(numMeshFaces);
  vtkSMPTools::For(0, numFaces,
    [&](vtkIdType begin, vtkIdType end)
    {
      std::vector<Index> ring;
      for (vtkIdType f = begin; f < end; ++f)
      {
        const Index mf = this->FaceMesh[f];
        if (mf < 0)
        {
          continue;
        }
        // Corners in the (consistently oriented) order of the mesh face.
        ring.clear();
        const Index c0 = static_cast<Index>(this->FaceOffsets[f]);
        Index c = c0;
        do
        {
          ring.push_back(c);
          c = this->CornerNext[c];
        } while (c != c0);
        const Vec3 areaVector = PolygonAreaVector(static_cast<int>(ring.size()),
          [&](int i) { return this->OM.point(VH(this->Corners[ring[i]])); });
        double length;
        this->FaceNormal[mf] = SafeNormalize(areaVector, &length);
        this->FaceArea[mf] = 0.5 * length;
      }
    });
}

//------------------------------------------------------------------------------
// A point that only loose polygons use has no surface in the half-edge mesh (surfaces[p] == 0)
// and would keep a zero normal: lit by the ambient term alone in Gouraud shading, a dark corner
// where vtkCleanPolyData turned a quad into (0,1,2,2). It takes its loose polygons' area vectors
// summed (area-weighted whatever the Weighting: a repeated corner has no angle), in the output's
// winding, normalised. Points a mesh face uses keep their surface's normal: joining a loose
// polygon there could turn it (see CollectFaces). Serial: loose polygons are rare, nothing is
// walked when there is none, and the sums are allocated only when one has such a point. Linear
// in a polygon's corners (a point's last polygon is remembered), however long the polygon.
void vtkBoundaryAwareNormals::Internals::LooseOnlyNormals(
  vtkDataArray* points, const std::vector<Index>& surfaces, float* normals) const
{
  const Index numFaces = this->NumberOfFaces();
  if (static_cast<std::size_t>(numFaces) == this->OM.n_faces())
  {
    return; // every polygon is a mesh face
  }
  std::vector<Vec3> sums;
  std::vector<Index> lastFace; // the loose polygon a point was last added from
  for (Index f = 0; f < numFaces; ++f)
  {
    if (this->FaceMesh[f] >= 0)
    {
      continue;
    }
    const Index* corners = this->Corners.data() + this->FaceOffsets[f];
    const int size = static_cast<int>(this->FaceOffsets[f + 1] - this->FaceOffsets[f]);
    auto looseOnly = [&](int i) { return surfaces[corners[i]] == 0; };
    bool any = false;
    for (int i = 0; i < size && !any; ++i)
    {
      any = looseOnly(i);
    }
    if (!any)
    {
      continue;
    }
    const Vec3 area = PolygonAreaVector(size,
      [&](int i)
      {
        double x[3];
        points->GetTuple(corners[this->FaceFlip[f] ? (size - i) % size : i], x);
        return Vec3(x[0], x[1], x[2]);
      });
    if (sums.empty())
    {
      sums.assign(static_cast<std::size_t>(this->NumberOfInputPoints), Vec3(0.0, 0.0, 0.0));
      lastFace.assign(static_cast<std::size_t>(this->NumberOfInputPoints), -1);
    }
    for (int i = 0; i < size; ++i)
    {
      // A repeated corner adds the polygon once.
      if (looseOnly(i) && lastFace[corners[i]] != f)
      {
        lastFace[corners[i]] = f;
        sums[corners[i]] += area;
      }
    }
  }
  for (std::size_t p = 0; p < sums.size(); ++p)
  {
    if (surfaces[p] == 0)
    {
      const Vec3 n = SafeNormalize(sums[p]); // zero stays zero
      for (int k = 0; k < 3; ++k)
      {
        normals[3 * p + k] = static_cast<float>(n[k]);
      }
    }
  }
}

//------------------------------------------------------------------------------
// Outward orientation by the sign of each connected component's volume (divergence theorem):
// exact for closed surfaces whatever their shape, unlike vtkPolyDataNormals' leftmost-point rule
// which needs the extreme point's faces to be well-shaped. A reversed component simply gets its
// facet normals negated and its polygons written backwards; the topology is unchanged.
void vtkBoundaryAwareNormals::Internals::OrientOutwards()
{
  const Mesh& om = this->OM;
  const Index numFaces = this->NumberOfFaces();
  const Index numMeshFaces = static_cast<Index>(om.n_faces());
  std::vector<Index> component(numMeshFaces, -1);
  std::vector<unsigned char> reverse;
  std::vector<Index> stack;
  for (Index seed = 0; seed < numMeshFaces; ++seed)
  {
    if (component[seed] >= 0)
    {
      continue;
    }
    const Index id = static_cast<Index>(reverse.size());
    const Vec3 origin = om.point(om.to_vertex_handle(om.halfedge_handle(FH(seed))));
    double volume = 0.0;
    component[seed] = id;
    stack.push_back(seed);
    while (!stack.empty())
    {
      const FH f(stack.back());
      stack.pop_back();
      const HH h0 = om.halfedge_handle(f);
      volume +=
        OpenMesh::dot(om.point(om.to_vertex_handle(h0)) - origin, this->FaceNormal[f.idx()]) *
        this->FaceArea[f.idx()];
      HH h = h0;
      do
      {
        const FH g = om.face_handle(om.opposite_halfedge_handle(h));
        if (g.is_valid() && component[g.idx()] < 0)
        {
          component[g.idx()] = id;
          stack.push_back(g.idx());
        }
        h = om.next_halfedge_handle(h);
      } while (h != h0);
    }
    reverse.push_back(volume < 0.0 ? 1 : 0);
  }
  for (Index f = 0; f < numFaces; ++f)
  {
    const Index mf = this->FaceMesh[f];
    if (mf >= 0 && reverse[component[mf]])
    {
      this->FaceFlip[f] ^= 1;
      this->FaceNormal[mf] = -this->FaceNormal[mf];
    }
  }
}

//------------------------------------------------------------------------------
void vtkBoundaryAwareNormals::Internals::ReleaseScratch()
{
  for (std::vector<Index>* v : { &this->CornerNext, &this->CornerPrev, &this->Opposite,
         &this->VertexStart, &this->VertexCorners })
  {
    std::vector<Index>().swap(*v);
  }
  this->InputPoints = nullptr;
}

//------------------------------------------------------------------------------
namespace
{
// The per-vertex work. Around an OpenMesh vertex the outgoing halfedges are visited clockwise
// (h -> next(opposite(h))); stepping from h to the next one crosses edge(h). A run of faces between
// two separating edges is one surface: it gets one output point and one normal.
struct VertexNormalsWorker
{
  const Mesh& OM;
  const std::vector<unsigned char>& Separator; // per edge
  const std::vector<Vec3>& FaceNormal;
  const std::vector<double>& FaceArea;
  int Weighting;

  // Clockwise step; first halfedge after a separating edge (or the vertex's own halfedge when
  // nothing separates, i.e. a single closed surface). Returns an invalid handle when isolated.
  HH Start(VH v, bool& anySeparator) const
  {
    anySeparator = false;
    const HH h0 = this->OM.halfedge_handle(v);
    if (!h0.is_valid())
    {
      return h0;
    }
    HH h = h0;
    const size_t guard = this->OM.n_halfedges();
    for (size_t steps = 0; steps < guard; ++steps)
    {
      if (this->Separator[h.idx() >> 1])
      {
        anySeparator = true;
        return this->OM.cw_rotated_halfedge_handle(h);
      }
      h = this->OM.cw_rotated_halfedge_handle(h);
      if (h == h0)
      {
        break;
      }
    }
    return h0;
  }

  Index CountSurfaces(VH v) const
  {
    bool anySeparator;
    const HH start = this->Start(v, anySeparator);
    if (!start.is_valid())
    {
      return 0;
    }
    Index surfaces = 0;
    bool open = false;
    HH h = start;
    do
    {
      open = open || !this->OM.is_boundary(h);
      if (this->Separator[h.idx() >> 1] && open)
      {
        ++surfaces;
        open = false;
      }
      h = this->OM.cw_rotated_halfedge_handle(h);
    } while (h != start);
    return surfaces + (open ? 1 : 0);
  }

  double CornerAngle(HH h) const
  {
    const Vec3 p = this->OM.point(this->OM.from_vertex_handle(h));
    const Vec3 e1 = this->OM.point(this->OM.to_vertex_handle(h)) - p;
    const Vec3 e2 =
      this->OM.point(this->OM.from_vertex_handle(this->OM.prev_halfedge_handle(h))) - p;
    // atan2 of |cross| and dot: accurate at every angle, and 0 (not NaN) for a zero-length edge.
    return std::atan2(OpenMesh::cross(e1, e2).norm(), OpenMesh::dot(e1, e2));
  }

  Vec3 Contribution(HH h) const
  {
    const int f = this->OM.face_handle(h).idx();
    switch (this->Weighting)
    {
      case vtkBoundaryAwareNormals::UNWEIGHTED:
        return this->FaceNormal[f];
      case vtkBoundaryAwareNormals::AREA:
        return this->FaceNormal[f] * this->FaceArea[f];
      default:
        return this->FaceNormal[f] * this->CornerAngle(h);
    }
  }

  // Writes the output id of every face corner at v and the normal of each of its surfaces.
  // ids(k) gives the output point of the k-th surface at v.
  template <typename OutputId, typename Emit>
  void Compute(VH v, OutputId&& ids, Emit&& emit, Index* halfedgeOutput) const
  {
    bool anySeparator;
    const HH start = this->Start(v, anySeparator);
    if (!start.is_valid())
    {
      return;
    }
    Index surface = 0;
    bool open = false;
    Vec3 sum(0.0, 0.0, 0.0);
    int fallback = -1; // first face of this surface with a usable normal
    auto close = [&]()
    {
      Vec3 n = SafeNormalize(sum);
      if (n == Vec3(0.0, 0.0, 0.0))
      {
        // The weighted sum vanished (degenerate faces, or faces folded onto each other):
        // fall back to a facet normal rather than emit a zero or NaN normal.
        const int f = fallback >= 0 ? fallback : this->AnyFace(start);
        n = f >= 0 ? this->FaceNormal[f] : Vec3(0.0, 0.0, 0.0);
      }
      emit(ids(surface), n);
      ++surface;
      open = false;
      sum = Vec3(0.0, 0.0, 0.0);
      fallback = -1;
    };
    HH h = start;
    do
    {
      if (!this->OM.is_boundary(h))
      {
        const int f = this->OM.face_handle(h).idx();
        open = true;
        sum += this->Contribution(h);
        halfedgeOutput[h.idx()] = ids(surface);
        if (fallback < 0 && this->FaceArea[f] > 0.0)
        {
          fallback = f;
        }
      }
      if (this->Separator[h.idx() >> 1] && open)
      {
        close();
      }
      h = this->OM.cw_rotated_halfedge_handle(h);
    } while (h != start);
    if (open)
    {
      close();
    }
  }

  // First face around the vertex with a usable normal, -1 if every face there is degenerate.
  int AnyFace(HH start) const
  {
    HH h = start;
    do
    {
      const FH f = this->OM.face_handle(h);
      if (f.is_valid() && this->FaceArea[f.idx()] > 0.0)
      {
        return f.idx();
      }
      h = this->OM.cw_rotated_halfedge_handle(h);
    } while (h != start);
    return -1;
  }
};
} // namespace

//------------------------------------------------------------------------------
int vtkBoundaryAwareNormals::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->Initialize();
  this->MeshReused = false;
  if (!input)
  {
    return 1;
  }
  if (!this->ValidateInput(input))
  {
    this->Impl->Valid = false;
    return 1;
  }
  if (input->GetNumberOfPolys() + input->GetNumberOfStrips() == 0)
  {
    // No facet, no normal: the input passes unchanged, as vtkPolyDataNormals passes it.
    vtkDebugMacro("No polygons to compute normals for.");
    output->ShallowCopy(input);
    return 1;
  }

  Internals& mesh = *this->Impl;
  this->MeshReused = mesh.Matches(input, this->Consistency != 0, this->AutoOrient != 0);
  if (!this->MeshReused)
  {
    mesh.Build(input, this->Consistency != 0, this->AutoOrient != 0);
  }
  this->UpdateProgress(0.5);

  const Mesh& om = mesh.OM;
  const Index numVertices = static_cast<Index>(om.n_vertices());
  const Index numEdges = static_cast<Index>(om.n_edges());
  const Index numMeshFaces = static_cast<Index>(om.n_faces());
  const vtkIdType numPts = mesh.NumberOfInputPoints;
  const Index numFaces = mesh.NumberOfFaces();

  // Region label of each mesh face (compared exactly, so any integer type works).
  std::vector<double> label;
  if (vtkDataArray* regions = this->FindRegionArray(input))
  {
    label.resize(numMeshFaces);
    vtkSMPTools::For(0, numFaces,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType f = begin; f < end; ++f)
        {
          if (mesh.FaceMesh[f] >= 0)
          {
            label[mesh.FaceMesh[f]] =
              regions->GetComponent(mesh.InputCell(static_cast<Index>(f)), 0);
          }
        }
      });
  }

  // Which edges separate surfaces. The feature test compares cosines (as OpenMesh's
  // is_estimated_feature_edge does) instead of find_feature_edges' acos per edge.
  const bool splitting = this->Splitting != 0;
  const double cosFeature = std::cos(vtkMath::RadiansFromDegrees(this->FeatureAngle));
  std::vector<unsigned char> separator(numEdges, 0);
  vtkSMPTools::For(0, numEdges,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType e = begin; e < end; ++e)
      {
        const FH f0 = om.face_handle(HH(static_cast<int>(2 * e)));
        const FH f1 = om.face_handle(HH(static_cast<int>(2 * e + 1)));
        bool cut = !f0.is_valid() || !f1.is_valid();
        if (!cut && !label.empty())
        {
          cut = label[f0.idx()] != label[f1.idx()];
        }
        if (!cut && splitting)
        {
          cut = OpenMesh::dot(mesh.FaceNormal[f0.idx()], mesh.FaceNormal[f1.idx()]) < cosFeature;
        }
        separator[e] = cut ? 1 : 0;
      }
    });

  VertexNormalsWorker worker{ om, separator, mesh.FaceNormal, mesh.FaceArea, this->Weighting };

  // Output point numbering: a serial prefix over per-vertex surface counts.
  std::vector<Index> surfaces(numVertices, 0);
  vtkSMPTools::For(0, numVertices,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType v = begin; v < end; ++v)
      {
        surfaces[v] = worker.CountSurfaces(VH(static_cast<int>(v)));
      }
    });
  std::vector<Index> extraBase(numVertices, 0);
  Index numOut = static_cast<Index>(numPts);
  for (Index v = 0; v < numVertices; ++v)
  {
    extraBase[v] = numOut;
    numOut += v < numPts ? std::max(surfaces[v] - 1, 0) : surfaces[v];
  }

  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(numOut);
  float* nrm = normals->GetPointer(0);
  // Input point of each duplicate; output id of each face halfedge (every one is written below,
  // so the buffer is left uninitialised: fresh pages are the dominant cost at this size).
  std::vector<vtkIdType> extraOrigin(numOut - numPts);
  std::unique_ptr<Index[]> halfedgeOutput(new Index[om.n_halfedges()]);
  vtkSMPTools::For(0, numVertices,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType v = begin; v < end; ++v)
      {
        const Index base = extraBase[v];
        const bool original = v < numPts;
        if (original)
        {
          // Points no face uses keep a zero normal.
          std::fill(nrm + 3 * v, nrm + 3 * v + 3, 0.0f);
        }
        auto ids = [&](Index k) -> Index
        { return original ? (k == 0 ? static_cast<Index>(v) : base + k - 1) : base + k; };
        auto emit = [&](Index id, const Vec3& n)
        {
          nrm[3 * id] = static_cast<float>(n[0]);
          nrm[3 * id + 1] = static_cast<float>(n[1]);
          nrm[3 * id + 2] = static_cast<float>(n[2]);
          if (id >= numPts)
          {
            extraOrigin[id - numPts] = mesh.VertexOrigin[v];
          }
        };
        worker.Compute(VH(static_cast<int>(v)), ids, emit, halfedgeOutput.get());
      }
    });
  mesh.LooseOnlyNormals(input->GetPoints()->GetData(), surfaces, nrm);
  this->UpdateProgress(0.8);

  // Points and point data: the input's first, in order, then the duplicates.
  vtkPoints* inPts = input->GetPoints();
  vtkNew<vtkPoints> outPts;
  outPts->SetDataType(inPts->GetDataType());
  outPts->SetNumberOfPoints(numOut);
  outPts->GetData()->InsertTuples(0, numPts, 0, inPts->GetData());
  for (vtkIdType id = numPts; id < numOut; ++id)
  {
    outPts->GetData()->SetTuple(id, extraOrigin[id - numPts], inPts->GetData());
  }
  output->SetPoints(outPts);

  vtkPointData* inPD = input->GetPointData();
  vtkPointData* outPD = output->GetPointData();
  outPD->CopyNormalsOff();
  outPD->CopyAllocate(inPD, numOut);
  outPD->CopyData(inPD, 0, numPts, 0);
  for (vtkIdType id = numPts; id < numOut; ++id)
  {
    outPD->CopyData(inPD, extraOrigin[id - numPts], id);
  }
  outPD->SetNormals(normals);
  if (this->GenerateOriginalPointIds)
  {
    vtkNew<vtkIdTypeArray> ids;
    ids->SetName(
      this->OriginalPointIdsArrayName ? this->OriginalPointIdsArrayName : "OriginalPointIds");
    ids->SetNumberOfTuples(numOut);
    vtkIdType* out = ids->GetPointer(0);
    std::iota(out, out + numPts, vtkIdType(0));
    std::copy(extraOrigin.begin(), extraOrigin.end(), out + numPts);
    outPD->AddArray(ids);
  }

  output->GetFieldData()->PassData(input->GetFieldData());

  // Cells: verts and lines shared with the input, polygons rewritten (reversed where reoriented).
  output->SetVerts(input->GetVerts());
  output->SetLines(input->GetLines());
  vtkNew<vtkIdTypeArray> offsets;
  vtkNew<vtkIdTypeArray> connectivity;
  offsets->SetNumberOfTuples(numFaces + 1);
  std::copy(mesh.FaceOffsets.begin(), mesh.FaceOffsets.end(), offsets->GetPointer(0));
  connectivity->SetNumberOfTuples(static_cast<vtkIdType>(mesh.Corners.size()));
  vtkIdType* conn = connectivity->GetPointer(0);
  vtkSMPTools::For(0, numFaces,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType f = begin; f < end; ++f)
      {
        const vtkIdType b = mesh.FaceOffsets[f];
        const vtkIdType n = mesh.FaceOffsets[f + 1] - b;
        for (vtkIdType i = 0; i < n; ++i)
        {
          const vtkIdType c = b + (mesh.FaceFlip[f] ? (n - i) % n : i);
          const Index h = mesh.CornerHalfedge[c];
          conn[b + i] = h >= 0 ? halfedgeOutput[h] : mesh.Corners[c];
        }
      }
    });
  vtkNew<vtkCellArray> polys;
  polys->SetData(offsets, connectivity);
  output->SetPolys(polys);

  // Cell data: unchanged unless strips were split into triangles.
  vtkCellData* inCD = input->GetCellData();
  vtkCellData* outCD = output->GetCellData();
  const vtkIdType numVL = mesh.NumberOfVertsAndLines;
  const vtkIdType numOutCells = numVL + numFaces;
  if (this->ComputeCellNormals)
  {
    outCD->CopyNormalsOff();
  }
  if (!mesh.HasStrips)
  {
    outCD->PassData(inCD);
  }
  else
  {
    outCD->CopyAllocate(inCD, numOutCells);
    outCD->CopyData(inCD, 0, numVL, 0);
    for (Index f = 0; f < numFaces; ++f)
    {
      outCD->CopyData(inCD, mesh.InputCell(f), numVL + f);
    }
  }
  if (this->ComputeCellNormals)
  {
    vtkNew<vtkFloatArray> cellNormals;
    cellNormals->SetName("Normals");
    cellNormals->SetNumberOfComponents(3);
    cellNormals->SetNumberOfTuples(numOutCells);
    float* cn = cellNormals->GetPointer(0);
    std::fill(cn, cn + 3 * numVL, 0.0f);
    vtkSMPTools::For(0, numFaces,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType f = begin; f < end; ++f)
        {
          Vec3 n;
          if (mesh.FaceMesh[f] >= 0)
          {
            n = mesh.FaceNormal[mesh.FaceMesh[f]];
          }
          else
          {
            const vtkIdType b = mesh.FaceOffsets[f];
            const int size = static_cast<int>(mesh.FaceOffsets[f + 1] - b);
            n = SafeNormalize(PolygonAreaVector(size,
              [&](int i)
              {
                double x[3];
                inPts->GetPoint(mesh.Corners[b + (mesh.FaceFlip[f] ? (size - i) % size : i)], x);
                return Vec3(x[0], x[1], x[2]);
              }));
          }
          float* out = cn + 3 * (numVL + f);
          out[0] = static_cast<float>(n[0]);
          out[1] = static_cast<float>(n[1]);
          out[2] = static_cast<float>(n[2]);
        }
      });
    outCD->SetNormals(cellNormals);
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkBoundaryAwareNormals::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const char* region = this->GetRegionArrayName();
  os << indent << "Weighting: " << this->GetWeightingAsString() << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "Splitting: " << (this->Splitting ? "On" : "Off") << "\n";
  os << indent << "RegionArrayName: " << (region ? region : "(none)") << "\n";
  os << indent << "Consistency: " << (this->Consistency ? "On" : "Off") << "\n";
  os << indent << "AutoOrient: " << (this->AutoOrient ? "On" : "Off") << "\n";
  os << indent << "ComputeCellNormals: " << (this->ComputeCellNormals ? "On" : "Off") << "\n";
  os << indent << "GenerateOriginalPointIds: " << (this->GenerateOriginalPointIds ? "On" : "Off")
     << "\n";
  os << indent << "OriginalPointIdsArrayName: "
     << (this->OriginalPointIdsArrayName ? this->OriginalPointIdsArrayName : "(none)") << "\n";
  os << indent << "MeshReused: " << (this->MeshReused ? "true" : "false") << "\n";
}
