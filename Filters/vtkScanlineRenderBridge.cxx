#include "vtkScanlineRenderBridge.h"

#include "vtkBoundaryAwareNormals.h"
#include "vtkBumpNormals.h"
#include "vtkScanlineDepthCompositor.h"

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellData.h>
#include <vtkCompositeDataDisplayAttributes.h>
#include <vtkCompositeDataIterator.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataArray.h>
#include <vtkDataObjectTree.h>
#include <vtkDataObjectTreeRange.h>
#include <vtkFloatArray.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkLight.h>
#include <vtkLightCollection.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolygon.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>
#include <sstream>

namespace scanshade
{

double Luminance(const double rgb[3])
{
  return 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2];
}

Camera ConvertCamera(vtkCamera* camera, double aspect)
{
  Camera converted;
  vtkMatrix4x4* m = camera->GetCompositeProjectionTransformMatrix(aspect, -1.0, 1.0);
  for (int row = 0; row < 4; ++row)
  {
    for (int column = 0; column < 4; ++column)
    {
      converted.WorldToClip[column][row] = m->GetElement(row, column); // glm is column-major
    }
  }
  const double* position = camera->GetPosition();
  const double* direction = camera->GetDirectionOfProjection();
  converted.Position = glm::dvec3(position[0], position[1], position[2]);
  converted.ViewDirection = glm::dvec3(direction[0], direction[1], direction[2]);
  converted.Parallel = camera->GetParallelProjection() != 0;
  return converted;
}

namespace
{

bool IsFinite(const double v[3])
{
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

// The core shades in float: a coefficient or an intensity finite as a double but not as a float
// (1e39, 1e308) became inf there, and 0 * inf NaN in the image (--ks 1e308 --no-clamp gave 1013
// NaN pixels in 128 x 128). Finite floats overflow at most to inf, never to NaN.
bool FitsFloat(double v)
{
  return std::abs(v) <= double(std::numeric_limits<float>::max());
}

void TransformPoint(vtkMatrix4x4* m, const double in[3], double out[3])
{
  const double homogeneous[4] = { in[0], in[1], in[2], 1.0 };
  double result[4];
  m->MultiplyPoint(homogeneous, result);
  for (int k = 0; k < 3; ++k)
  {
    out[k] = result[k] / result[3];
  }
}

} // namespace

bool ConvertLights(vtkLightCollection* lights, vtkCamera* camera, bool automaticLight,
  const AttenuationOverride& attenuation, std::vector<Light>& converted, std::string& error)
{
  converted.clear();
  const bool anyLight = lights && lights->GetNumberOfItems() > 0;
  vtkCollectionSimpleIterator it;
  if (anyLight)
  {
    lights->InitTraversal(it);
  }
  while (vtkLight* light = anyLight ? lights->GetNextLight(it) : nullptr)
  {
    if (!light->GetSwitch())
    {
      continue;
    }
    const double intensity = light->GetIntensity() * Luminance(light->GetDiffuseColor());
    if (!(intensity >= 0.0) || !FitsFloat(intensity))
    {
      error = "a light's intensity must be finite (within float range) and not negative";
      return false;
    }
    double position[3], focalPoint[3];
    if (light->LightTypeIsHeadlight())
    {
      camera->GetPosition(position);
      camera->GetFocalPoint(focalPoint);
    }
    else if (light->LightTypeIsCameraLight())
    {
      TransformPoint(camera->GetCameraLightTransformMatrix(), light->GetPosition(), position);
      TransformPoint(camera->GetCameraLightTransformMatrix(), light->GetFocalPoint(), focalPoint);
    }
    else
    {
      light->GetTransformedPosition(position);
      light->GetTransformedFocalPoint(focalPoint);
    }
    const double* values = light->GetAttenuationValues();
    Light l;
    l.positional = light->GetPositional() != 0;
    l.position = glm::dvec3(position[0], position[1], position[2]);
    l.direction = glm::dvec3(focalPoint[0], focalPoint[1], focalPoint[2]) - l.position;
    l.intensity = intensity;
    l.attenuation =
      attenuation.Enabled ? attenuation.Values : Attenuation{ values[0], values[1], values[2] };
    l.coneAngleDegrees = light->GetConeAngle();
    l.spotExponent = light->GetExponent();
    const double a[3] = { l.attenuation.constant, l.attenuation.linear, l.attenuation.quadratic };
    if (!IsFinite(position) || !IsFinite(focalPoint) || !IsFinite(a))
    {
      error = "a light has a non-finite position, focal point or attenuation";
      return false;
    }
    if (a[0] < 0.0 || a[1] < 0.0 || a[2] < 0.0)
    {
      error = "attenuation coefficients must not be negative";
      return false;
    }
    if (!l.positional && !(glm::length(l.direction) > 0.0))
    {
      error = "a directional light needs a focal point different from its position";
      return false;
    }
    converted.push_back(l);
  }
  // Every light switched on is converted: none converted is vtkRenderer's "no light is on",
  // which it counts (not the lights it holds) before it creates one.
  if (converted.empty() && automaticLight)
  {
    // VTK's automatic light: a white headlight of intensity 1.
    Light headlight;
    const double* position = camera->GetPosition();
    const double* focalPoint = camera->GetFocalPoint();
    headlight.position = glm::dvec3(position[0], position[1], position[2]);
    headlight.direction =
      glm::dvec3(focalPoint[0], focalPoint[1], focalPoint[2]) - headlight.position;
    converted.push_back(headlight);
  }
  return true;
}

AttenuationOverride MakeAttenuationOverride(AttenuationLaw law, double k)
{
  AttenuationOverride result;
  result.Enabled = law != AttenuationLaw::FromLights;
  switch (law)
  {
    case AttenuationLaw::Lecture:
      result.Values = Attenuation::Lecture(k);
      break;
    case AttenuationLaw::InverseSquare:
      result.Values = Attenuation::InverseSquare();
      break;
    default:
      result.Values = Attenuation::None();
  }
  return result;
}

void ResetCamera(vtkCamera* camera, const double bounds[6], double aspect)
{
  // vtkRenderer holds the logic (radius, view angle against aspect, clipping range); without a
  // render window its aspect is whatever is set here, and no OpenGL context is created.
  vtkNew<vtkRenderer> renderer;
  renderer->SetAspect(aspect, 1.0);
  renderer->SetActiveCamera(camera);
  renderer->ResetCamera(bounds);
}

Material ConvertProperty(vtkProperty* property, const double rendererAmbient[3])
{
  Material material;
  material.ambient =
    property->GetAmbient() * Luminance(property->GetAmbientColor()) * Luminance(rendererAmbient);
  material.diffuse = property->GetDiffuse() * Luminance(property->GetDiffuseColor());
  material.specular = property->GetSpecular() * Luminance(property->GetSpecularColor());
  material.shininess = property->GetSpecularPower();
  return material;
}

namespace
{

// One vtkPolyData's triangles and points appended to mesh; false with a reason on bad input.
class PolyDataExtractor
{
public:
  PolyDataExtractor(const MeshRequest& request, TriangleMesh& mesh,
    std::vector<vtkIdType>& triangleCells, std::string& error)
    : Request(request)
    , Mesh(mesh)
    , TriangleCells(triangleCells)
    , Error(error)
  {
  }

  bool Append(vtkPolyData* input)
  {
    // Validated before any filter reads the input (vtkBumpNormals trusts point ids and array
    // sizes) by the checks extraction makes, without extracting: the leaf is extracted (and
    // polygons triangulated) once, from what the filters give.
    if (!this->CheckPointsAndIds(input) || !this->CheckBumpArrays(input))
    {
      return false;
    }
    // Averaged normals (asked for, or missing from the input) come with their own points: a
    // point is split once per surface meeting at it. Extraction then reads that output.
    vtkSmartPointer<vtkPolyData> source = input;
    const bool averaged = this->Request.Normals == NormalsSource::Averaged ||
      (this->Request.Normals == NormalsSource::Input && !input->GetPointData()->GetNormals());
    const bool averaging = this->Request.NeedsNormals && averaged && input->GetNumberOfPoints() > 0;
    if (averaging || (this->Request.NeedsNormals && this->PerVertexBump()))
    {
      // The filters may renumber cells (strips split into triangles): each cell carries its id
      // in the input through them as cell data, so that a pixel maps back to the input's cell.
      source = WithCellIds(input);
    }
    if (averaging)
    {
      source = this->AverageNormals(source);
      if (!source)
      {
        return false;
      }
    }
    if (this->Request.NeedsNormals && this->PerVertexBump() && source->GetNumberOfPoints() > 0)
    {
      source = this->BumpNormals(source);
      if (!source)
      {
        return false;
      }
    }
    TriangleMesh leaf;
    if (!this->ExtractPoints(source, leaf) || !this->ExtractTriangles(source, leaf))
    {
      return false;
    }
    if (this->Request.BumpImage && this->Request.BumpPerPixel &&
      !this->ExtractTexCoords(source, leaf))
    {
      return false;
    }
    if (this->Request.NeedsNormals && !this->ExtractNormals(source, leaf))
    {
      return false;
    }
    const std::size_t offset = this->Mesh.Points.size();
    if (offset + leaf.Points.size() >= std::numeric_limits<std::uint32_t>::max())
    {
      this->Error = "too many points (the limit is 2^32 - 1)";
      return false;
    }
    this->Mesh.Points.insert(this->Mesh.Points.end(), leaf.Points.begin(), leaf.Points.end());
    this->Mesh.Normals.insert(this->Mesh.Normals.end(), leaf.Normals.begin(), leaf.Normals.end());
    this->Mesh.TexCoords.insert(
      this->Mesh.TexCoords.end(), leaf.TexCoords.begin(), leaf.TexCoords.end());
    const glm::u32vec3 shift(static_cast<std::uint32_t>(offset));
    for (const glm::u32vec3& t : leaf.Triangles)
    {
      this->Mesh.Triangles.push_back(t + shift);
    }
    this->TriangleCells.insert(
      this->TriangleCells.end(), this->LeafCells.begin(), this->LeafCells.end());
    return true;
  }

  /// The name of the cell array WithCellIds adds.
  static constexpr const char* kCellIdArray = "vtkScanlineInputCellId";

private:
  // A shallow copy of input whose cells carry their own ids (kCellIdArray).
  static vtkSmartPointer<vtkPolyData> WithCellIds(vtkPolyData* input)
  {
    auto copy = vtkSmartPointer<vtkPolyData>::New();
    copy->ShallowCopy(input); // its own attribute containers: the input's are not touched
    vtkNew<vtkIdTypeArray> ids;
    ids->SetName(kCellIdArray);
    ids->SetNumberOfTuples(input->GetNumberOfCells());
    std::iota(ids->GetPointer(0), ids->GetPointer(0) + ids->GetNumberOfTuples(), vtkIdType(0));
    copy->GetCellData()->AddArray(ids);
    return copy;
  }

  bool PerVertexBump() const
  {
    return !this->Request.BumpArray.empty() ||
      (this->Request.BumpImage && !this->Request.BumpPerPixel);
  }

  // What vtkBumpNormals reads per point and does not check the size of: the height array, or
  // the texture coordinates the height image is looked up with.
  bool CheckBumpArrays(vtkPolyData* input)
  {
    if (!this->Request.NeedsNormals || !this->PerVertexBump())
    {
      return true;
    }
    vtkPointData* pointData = input->GetPointData();
    const bool byArray = !this->Request.BumpArray.empty();
    vtkDataArray* array =
      byArray ? pointData->GetArray(this->Request.BumpArray.c_str()) : pointData->GetTCoords();
    if (array && array->GetNumberOfTuples() != input->GetNumberOfPoints())
    {
      std::ostringstream message;
      message << (byArray ? "the height array \"" + this->Request.BumpArray + "\""
                          : std::string("the texture coordinates array"))
              << " has " << array->GetNumberOfTuples() << " tuples; expected "
              << input->GetNumberOfPoints() << ", one per point";
      this->Error = message.str();
      return false;
    }
    return true; // a missing array is vtkBumpNormals' to report
  }

  vtkSmartPointer<vtkPolyData> AverageNormals(vtkPolyData* input)
  {
    this->Normals->SetFeatureAngle(this->Request.FeatureAngle);
    this->Normals->SetSplitting(this->Request.Splitting);
    this->Normals->SetRegionArrayName(
      this->Request.RegionArray.empty() ? nullptr : this->Request.RegionArray.c_str());
    return this->Run(this->Normals, input);
  }

  vtkSmartPointer<vtkPolyData> BumpNormals(vtkPolyData* input)
  {
    this->Bump->SetHeightArrayName(
      this->Request.BumpArray.empty() ? nullptr : this->Request.BumpArray.c_str());
    this->Bump->SetHeightImageData(
      this->Request.BumpArray.empty() ? this->Request.BumpImage : nullptr);
    this->Bump->SetBumpScale(this->Request.BumpScale);
    return this->Run(this->Bump, input);
  }

  // Runs a polydata filter on input; its vtkErrorMacro message becomes this->Error.
  vtkSmartPointer<vtkPolyData> Run(vtkPolyDataAlgorithm* filter, vtkPolyData* input)
  {
    filter->SetInputData(input);
    std::string filterError;
    vtkNew<vtkCallbackCommand> onError;
    onError->SetClientData(&filterError);
    onError->SetCallback(
      [](vtkObject*, unsigned long, void* message, void* text)
      {
        // "ERROR: In file, line N\nvtkClass (0x..): what\n\n": keep "what".
        std::string line(static_cast<const char*>(text));
        const std::size_t at = line.find("): ");
        line = at == std::string::npos ? line : line.substr(at + 3);
        *static_cast<std::string*>(message) = line.substr(0, line.find('\n'));
      });
    const unsigned long tag = filter->AddObserver(vtkCommand::ErrorEvent, onError);
    filter->Update();
    filter->RemoveObserver(tag);
    vtkSmartPointer<vtkPolyData> output = filter->GetOutput();
    filter->SetInputData(nullptr); // hold no reference to the caller's data
    if (!filterError.empty())
    {
      this->Error = filterError;
      return nullptr;
    }
    // A copy of the structure: the filter reuses its output object on the next leaf.
    auto copy = vtkSmartPointer<vtkPolyData>::New();
    copy->ShallowCopy(output);
    return copy;
  }

  bool ExtractTexCoords(vtkPolyData* input, TriangleMesh& leaf)
  {
    if (leaf.Triangles.empty())
    {
      // Nothing is drawn, so nothing is looked up (an empty piece has no texture coordinates).
      leaf.TexCoords.assign(leaf.Points.size(), glm::vec2(0.0f));
      return true;
    }
    vtkDataArray* tcoords = input->GetPointData()->GetTCoords();
    if (!tcoords || tcoords->GetNumberOfComponents() < 2 ||
      tcoords->GetNumberOfTuples() != input->GetNumberOfPoints())
    {
      this->Error = "the bump map needs 2D texture coordinates on every point";
      return false;
    }
    leaf.TexCoords.resize(leaf.Points.size());
    for (vtkIdType i = 0; i < tcoords->GetNumberOfTuples(); ++i)
    {
      leaf.TexCoords[i] = glm::vec2(tcoords->GetComponent(i, 0), tcoords->GetComponent(i, 1));
    }
    return true;
  }

  bool CheckPoint(vtkIdType i, const double p[3])
  {
    if (IsFinite(p))
    {
      return true;
    }
    std::ostringstream message;
    message << "point " << i << " has a non-finite coordinate";
    this->Error = message.str();
    return false;
  }

  bool CheckIds(vtkIdType pointCount, vtkIdType size, const vtkIdType* ids)
  {
    for (vtkIdType k = 0; k < size; ++k)
    {
      if (ids[k] < 0 || ids[k] >= pointCount)
      {
        std::ostringstream message;
        message << "a cell references point " << ids[k] << " but there are only " << pointCount
                << " points";
        this->Error = message.str();
        return false;
      }
    }
    return true;
  }

  // What ExtractPoints and ExtractTriangles check, without building anything.
  bool CheckPointsAndIds(vtkPolyData* input)
  {
    const vtkIdType count = input->GetNumberOfPoints();
    for (vtkIdType i = 0; i < count; ++i)
    {
      double p[3];
      input->GetPoint(i, p);
      if (!this->CheckPoint(i, p))
      {
        return false;
      }
    }
    for (vtkCellArray* cells : { input->GetPolys(), input->GetStrips() })
    {
      auto it = vtkSmartPointer<vtkCellArrayIterator>::Take(cells->NewIterator());
      for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
      {
        vtkIdType size;
        const vtkIdType* ids;
        it->GetCurrentCell(size, ids);
        if (!this->CheckIds(count, size, ids))
        {
          return false;
        }
      }
    }
    // The ghost flags decide which cells are drawn: one per cell, or the input is refused.
    vtkDataArray* ghosts = input->GetCellData()->GetArray(vtkDataSetAttributes::GhostArrayName());
    if (ghosts &&
      (!vtkUnsignedCharArray::SafeDownCast(ghosts) || ghosts->GetNumberOfComponents() != 1 ||
        ghosts->GetNumberOfTuples() < input->GetNumberOfCells()))
    {
      std::ostringstream message;
      message << "the ghost array " << vtkDataSetAttributes::GhostArrayName() << " has "
              << ghosts->GetNumberOfTuples() << " tuples of " << ghosts->GetNumberOfComponents()
              << " " << ghosts->GetDataTypeAsString() << "; expected one unsigned char per cell ("
              << input->GetNumberOfCells() << ")";
      this->Error = message.str();
      return false;
    }
    return true;
  }

  bool ExtractPoints(vtkPolyData* input, TriangleMesh& leaf)
  {
    const vtkIdType count = input->GetNumberOfPoints();
    leaf.Points.resize(count);
    for (vtkIdType i = 0; i < count; ++i)
    {
      double p[3];
      input->GetPoint(i, p);
      if (!this->CheckPoint(i, p))
      {
        return false;
      }
      leaf.Points[i] = glm::dvec3(p[0], p[1], p[2]);
    }
    return true;
  }

  bool ExtractTriangles(vtkPolyData* input, TriangleMesh& leaf)
  {
    const vtkIdType pointCount = input->GetNumberOfPoints();
    auto checkIds = [&](vtkIdType size, const vtkIdType* ids)
    { return this->CheckIds(pointCount, size, ids); };
    // Each triangle's cell: vtkPolyData numbers verts, lines, polys, strips in turn; through
    // the normals filters, the input's number the cell carries (WithCellIds).
    vtkIdTypeArray* inputIds =
      vtkIdTypeArray::SafeDownCast(input->GetCellData()->GetAbstractArray(kCellIdArray));
    if (inputIds &&
      (inputIds->GetNumberOfComponents() != 1 ||
        inputIds->GetNumberOfTuples() != input->GetNumberOfCells()))
    {
      inputIds = nullptr;
    }
    vtkIdType cell = input->GetNumberOfVerts() + input->GetNumberOfLines();
    this->LeafCells.clear();
    auto add = [&](vtkIdType a, vtkIdType b, vtkIdType c)
    {
      leaf.Triangles.emplace_back(static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b),
        static_cast<std::uint32_t>(c));
      this->LeafCells.push_back(inputIds ? inputIds->GetValue(cell) : cell);
    };
    // Ghost cells are not drawn: another piece draws them (DUPLICATECELL), or no one is to
    // (HIDDENCELL). They have shaped the averaged normals of the points this piece shares with
    // them, which is what they are there for. Cell ids run over vertices, lines, polygons, then
    // strips.
    auto* ghosts = vtkUnsignedCharArray::SafeDownCast(
      input->GetCellData()->GetArray(vtkDataSetAttributes::GhostArrayName()));
    if (ghosts && ghosts->GetNumberOfTuples() < input->GetNumberOfCells())
    {
      ghosts = nullptr; // CheckPointsAndIds refuses it; never read past its end all the same
    }
    auto hidden = [ghosts](vtkIdType id)
    {
      return ghosts &&
        (ghosts->GetValue(id) &
          (vtkDataSetAttributes::DUPLICATECELL | vtkDataSetAttributes::HIDDENCELL));
    };
    // Cell order is input order (polygons, then strips): z-buffer ties keep the first drawn.
    auto polys = vtkSmartPointer<vtkCellArrayIterator>::Take(input->GetPolys()->NewIterator());
    for (polys->GoToFirstCell(); !polys->IsDoneWithTraversal(); polys->GoToNextCell(), ++cell)
    {
      vtkIdType size;
      const vtkIdType* ids;
      polys->GetCurrentCell(size, ids);
      if (!checkIds(size, ids))
      {
        return false;
      }
      if (hidden(cell))
      {
        continue;
      }
      if (size == 3)
      {
        add(ids[0], ids[1], ids[2]);
      }
      else if (size > 3)
      {
        this->Triangulate(input, size, ids, add);
      }
    }
    auto strips = vtkSmartPointer<vtkCellArrayIterator>::Take(input->GetStrips()->NewIterator());
    for (strips->GoToFirstCell(); !strips->IsDoneWithTraversal(); strips->GoToNextCell(), ++cell)
    {
      vtkIdType size;
      const vtkIdType* ids;
      strips->GetCurrentCell(size, ids);
      if (!checkIds(size, ids))
      {
        return false;
      }
      if (hidden(cell))
      {
        continue;
      }
      for (vtkIdType k = 0; k + 2 < size; ++k)
      {
        // Every other triangle of a strip is wound the other way round.
        if (k % 2 == 0)
        {
          add(ids[k], ids[k + 1], ids[k + 2]);
        }
        else
        {
          add(ids[k + 1], ids[k], ids[k + 2]);
        }
      }
    }
    return true;
  }

  template <class Add>
  void Triangulate(vtkPolyData* input, vtkIdType size, const vtkIdType* ids, Add&& add)
  {
    this->Polygon->Initialize(static_cast<int>(size), ids, input->GetPoints());
    this->Polygon->GetPointIds()->SetNumberOfIds(size);
    for (vtkIdType k = 0; k < size; ++k)
    {
      this->Polygon->GetPointIds()->SetId(k, k); // local ids: map back through ids[]
    }
    if (this->Polygon->Triangulate(this->Triangles) && this->Triangles->GetNumberOfIds() > 0)
    {
      for (vtkIdType k = 0; k + 2 < this->Triangles->GetNumberOfIds(); k += 3)
      {
        add(ids[this->Triangles->GetId(k)], ids[this->Triangles->GetId(k + 1)],
          ids[this->Triangles->GetId(k + 2)]);
      }
      return;
    }
    for (vtkIdType k = 1; k + 1 < size; ++k) // degenerate polygon: a fan covers what there is
    {
      add(ids[0], ids[k], ids[k + 1]);
    }
  }

  bool ExtractNormals(vtkPolyData* input, TriangleMesh& leaf)
  {
    vtkDataArray* normals = input->GetPointData()->GetNormals();
    if (this->Request.Normals != NormalsSource::Face && normals)
    {
      if (normals->GetNumberOfComponents() != 3 ||
        normals->GetNumberOfTuples() != input->GetNumberOfPoints())
      {
        std::ostringstream message;
        message << "the point normals array has " << normals->GetNumberOfTuples() << " tuples of "
                << normals->GetNumberOfComponents() << " components; expected "
                << input->GetNumberOfPoints() << " of 3";
        this->Error = message.str();
        return false;
      }
      leaf.Normals.resize(leaf.Points.size());
      for (vtkIdType i = 0; i < normals->GetNumberOfTuples(); ++i)
      {
        double n[3];
        normals->GetTuple(i, n);
        leaf.Normals[i] = glm::vec3(n[0], n[1], n[2]);
      }
      return true;
    }
    if (this->Request.Normals == NormalsSource::Face)
    {
      // One point per triangle corner, each carrying its triangle's normal.
      TriangleMesh faceted;
      faceted.Points.reserve(3 * leaf.Triangles.size());
      faceted.Normals.reserve(3 * leaf.Triangles.size());
      const bool withTexCoords = leaf.HasTexCoords();
      for (const glm::u32vec3& t : leaf.Triangles)
      {
        const glm::vec3 n(FacetNormal(leaf.Points[t[0]], leaf.Points[t[1]], leaf.Points[t[2]]));
        const auto first = static_cast<std::uint32_t>(faceted.Points.size());
        for (int k = 0; k < 3; ++k)
        {
          faceted.Points.push_back(leaf.Points[t[k]]);
          faceted.Normals.push_back(n);
          if (withTexCoords)
          {
            faceted.TexCoords.push_back(leaf.TexCoords[t[k]]);
          }
        }
        faceted.Triangles.emplace_back(first, first + 1, first + 2);
      }
      leaf = std::move(faceted);
      return true;
    }
    // Reached only for an input without points or without polygons and strips (which
    // vtkBoundaryAwareNormals passes through without normals): nothing to average.
    leaf.Normals = AveragedVertexNormals(leaf);
    return true;
  }

  const MeshRequest& Request;
  TriangleMesh& Mesh;
  std::vector<vtkIdType>& TriangleCells;
  std::vector<vtkIdType> LeafCells; // the cell of each triangle of the leaf being extracted
  std::string& Error;
  vtkNew<vtkPolygon> Polygon;
  vtkNew<vtkIdList> Triangles;
  vtkNew<vtkBoundaryAwareNormals> Normals;
  vtkNew<vtkBumpNormals> Bump;
};

// A composite's own MTime does not move when a leaf (or its points, cells or arrays) is
// modified: the latest of its leaves' too, as VTK's composite mappers key their caches.
vtkMTimeType InputTime(vtkDataObject* input)
{
  vtkMTimeType time = input ? input->GetMTime() : 0;
  if (auto* composite = vtkCompositeDataSet::SafeDownCast(input))
  {
    auto it = vtkSmartPointer<vtkCompositeDataIterator>::Take(composite->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      if (vtkDataObject* leaf = it->GetCurrentDataObject())
      {
        time = std::max(time, leaf->GetMTime());
      }
    }
  }
  return time;
}

} // namespace

bool ForEachVisibleLeaf(vtkDataObject* input, vtkCompositeDataDisplayAttributes* blocks,
  const std::function<bool(vtkPolyData*, unsigned int)>& visit)
{
  // Depth first, children in order: the order of vtkCompositeDataIterator's leaves, which keeps
  // the triangles' order (and so which of two coincident triangles wins) as it was. Flat
  // indices count every node so met, empty ones too, from the root's 0, as VTK numbers them.
  unsigned int next = 0;
  std::function<bool(vtkDataObject*, bool)> walk = [&](vtkDataObject* node, bool visible)
  {
    const unsigned int flatIndex = next++;
    if (!node)
    {
      return true;
    }
    if (blocks && blocks->HasBlockVisibility(node))
    {
      visible = blocks->GetBlockVisibility(node);
    }
    if (auto* tree = vtkDataObjectTree::SafeDownCast(node))
    {
      for (vtkDataObject* child : vtk::Range(tree, vtk::DataObjectTreeOptions::None))
      {
        if (!walk(child, visible))
        {
          return false;
        }
      }
      return true;
    }
    // Any other composite is AMR, whose leaves are image data: nothing to draw.
    auto* leaf = vtkPolyData::SafeDownCast(node);
    return !leaf || !visible || visit(leaf, flatIndex);
  };
  return walk(input, true);
}

bool RenderBridge::UpdateMesh(vtkDataObject* input, const MeshRequest& request, std::string& error,
  vtkCompositeDataDisplayAttributes* blocks)
{
  const vtkMTimeType inputTime = InputTime(input);
  const vtkMTimeType blocksTime = blocks ? blocks->GetMTime() : 0;
  if (this->MeshValid && input == this->MeshInput && input && inputTime == this->MeshInputTime &&
    request == this->MeshRequested && blocks == this->MeshBlocks &&
    blocksTime == this->MeshBlocksTime)
  {
    return true;
  }
  this->Mesh.Clear();
  this->TriangleCells.clear();
  this->Leaves.clear();
  ++this->MeshGeneration;
  this->MeshValid = false;
  this->MeshInput = input;
  this->MeshInputTime = inputTime;
  this->MeshRequested = request;
  this->MeshBlocks = blocks;
  this->MeshBlocksTime = blocksTime;
  // Checked whatever the mode and input, so that every path agrees; the renderer and
  // vtkBumpNormals take the scale as a float.
  const bool bump = request.BumpImage || !request.BumpArray.empty();
  if (bump && !FitsFloat(request.BumpScale))
  {
    error = "BumpScale is not finite (or beyond float range)";
    return false;
  }
  PolyDataExtractor extractor(request, this->Mesh, this->TriangleCells, error);
  bool ok = true;
  auto append = [&](vtkPolyData* leaf, unsigned int flatIndex)
  {
    const std::size_t first = this->Mesh.Triangles.size();
    if (!extractor.Append(leaf))
    {
      return false;
    }
    if (this->Mesh.Triangles.size() > first)
    {
      this->Leaves.push_back({ leaf, flatIndex, first });
    }
    return true;
  };
  if (vtkPolyData::SafeDownCast(input) || vtkCompositeDataSet::SafeDownCast(input))
  {
    ok = ForEachVisibleLeaf(input, blocks, append);
  }
  else if (input)
  {
    error = std::string("the input is a ") + input->GetClassName() +
      ", not a vtkPolyData or a composite dataset of them";
    ok = false;
  }
  if (!ok)
  {
    this->Mesh.Clear();
    this->TriangleCells.clear();
    this->Leaves.clear();
    return false;
  }
  this->Height = HeightMap();
  if (request.BumpImage && request.BumpPerPixel)
  {
    if (!vtkBumpNormals::ExtractHeightSamples(
          request.BumpImage, this->Height.Width, this->Height.Height, this->Height.Samples, error))
    {
      this->Mesh.Clear();
      this->TriangleCells.clear();
      this->Leaves.clear();
      this->Height = HeightMap();
      return false;
    }
  }
  this->MeshValid = true;
  return true;
}

ShadingMode ShadingModeFromVTK(int interpolation)
{
  return interpolation == VTK_FLAT ? ShadingMode::Flat
    : interpolation == VTK_GOURAUD ? ShadingMode::Gouraud
                                   : ShadingMode::Phong;
}

bool ConvertActor(vtkRenderer* renderer, vtkActor* actor, const AttenuationOverride& attenuation,
  const int size[2], Scene& scene, RenderSettings& settings, std::string& error)
{
  vtkProperty* property = actor->GetProperty();
  vtkCamera* camera = renderer->GetActiveCamera();
  const double aspect = size[1] > 0 ? double(size[0]) / size[1] : 1.0;
  scene.View = ConvertCamera(camera, aspect);
  if (!ConvertLights(renderer->GetLights(), camera, renderer->GetAutomaticLightCreation() != 0,
        attenuation, scene.Lights, error))
  {
    return false;
  }
  scene.Surface = ConvertProperty(property, renderer->GetAmbient());
  vtkMatrix4x4* matrix = actor->GetMatrix();
  for (int row = 0; row < 4; ++row)
  {
    for (int column = 0; column < 4; ++column)
    {
      scene.ModelMatrix[column][row] = matrix->GetElement(row, column);
    }
  }
  settings.Width = size[0];
  settings.Height = size[1];
  settings.Mode = ShadingModeFromVTK(property->GetInterpolation());
  settings.Background = static_cast<float>(Luminance(renderer->GetBackground()));
  settings.TwoSidedLighting = renderer->GetTwoSidedLighting() != 0;
  settings.BackfaceCulling = property->GetBackfaceCulling() != 0;
  // As vtkOpenGLProperty culls: with both on, back faces only.
  settings.FrontfaceCulling = property->GetFrontfaceCulling() != 0 && !settings.BackfaceCulling;
  return true;
}

MeshRequest MakeMeshRequest(ShadingMode mode, int normalsSource, double featureAngle,
  bool splitting, const char* regionArray, vtkImageData* bumpImage, bool perPixelBump,
  const char* bumpArray, double bumpScale)
{
  MeshRequest request;
  request.Normals = static_cast<NormalsSource>(normalsSource);
  request.NeedsNormals = mode != ShadingMode::Flat;
  request.FeatureAngle = featureAngle;
  request.Splitting = splitting;
  request.RegionArray = regionArray ? regionArray : "";
  request.BumpImage = bumpImage;
  request.BumpImageTime = bumpImage ? bumpImage->GetMTime() : 0;
  request.BumpPerPixel = perPixelBump && mode != ShadingMode::Gouraud;
  request.BumpArray = bumpArray ? bumpArray : "";
  request.BumpScale = bumpScale;
  return request;
}

void GetStageMilliseconds(const RenderStats& stats, double milliseconds[4])
{
  milliseconds[0] = stats.SetupMs;
  milliseconds[1] = stats.BinningMs;
  milliseconds[2] = stats.RasterMs;
  milliseconds[3] = stats.ShadingMs;
}

namespace
{
// The eye-space distance along the view direction whose window depth (0.5 * z_ndc + 0.5,
// vtkScanlineDepthCompositor::ComputeWindowDepth) is windowDepth: the inverse of z_ndc =
// (P22 z + P23) / (P32 z + P33) at z = -distance.
float EyeDistance(double windowDepth, const double c[4])
{
  const double ndc = 2.0 * windowDepth - 1.0;
  const double denominator = ndc * c[2] - c[0];
  return denominator != 0.0 ? static_cast<float>(-(c[1] - ndc * c[3]) / denominator) : 0.0f;
}

// The points of a cell in the order VTK 9.2's OpenGL mappers draw them in a point selection:
// its triangles' index buffer as GL_POINTS (vtkOpenGLIndexBufferObject). A polygon is the fan
// (0, i, i+1), leaving out the triangles two of whose corners coincide; a strip's triangle j is
// (j, j+1+j%2, j+1+(j+1)%2). A point drawn more than once shows where it was drawn last.
void DrawOrder(vtkPolyData* data, const vtkIdType* ids, vtkIdType count, bool strip,
  std::vector<vtkIdType>& order)
{
  order.clear();
  for (vtkIdType j = 0; j + 2 < count; ++j)
  {
    if (strip)
    {
      order.insert(order.end(), { ids[j], ids[j + 1 + j % 2], ids[j + 1 + (j + 1) % 2] });
      continue;
    }
    double a[3], b[3], c[3];
    data->GetPoint(ids[0], a);
    data->GetPoint(ids[j + 1], b);
    data->GetPoint(ids[j + 2], c);
    auto same = [](const double* p, const double* q)
    { return p[0] == q[0] && p[1] == q[1] && p[2] == q[2]; };
    if (!same(a, b) && !same(a, c) && !same(b, c))
    {
      order.insert(order.end(), { ids[0], ids[j + 1], ids[j + 2] });
    }
  }
}
} // namespace

void RenderBridge::ClaimPoints(const float* depth, int width, int height,
  const double zNdcCoefficients[4], double windowShift, int pointSize,
  std::vector<std::uint32_t>& claims, std::vector<ClaimedPoint>& points) const
{
  claims.assign(std::size_t(width) * std::size_t(height), kNoClaim);
  points.clear();
  const glm::dmat4 modelToClip = this->LastView.WorldToClip * this->LastModel;
  const bool identityModel = this->LastModel == glm::dmat4(1.0);
  // A square point of side s at window (x, y) covers the pixels whose centre c has
  // x - s/2 <= c < x + s/2 (and so in y): s pixels a side wherever it lands.
  const double half = 0.5 * pointSize;
  std::vector<unsigned char> drawn;
  std::vector<unsigned char> visited;
  std::vector<vtkIdType> order;
  vtkNew<vtkIdList> cellPoints;
  // The last point drawn over a pixel (and passing the depth test there) is the one it shows:
  // walking the draw order backwards, the first claim of a pixel is final, and each point needs
  // looking at once, at its last occurrence (all its occurrences cover the same pixels at the
  // same depth).
  for (std::size_t k = this->Leaves.size(); k-- > 0;)
  {
    vtkPolyData* data = this->Leaves[k].Data;
    if (!data)
    {
      continue;
    }
    const vtkIdType cellCount = data->GetNumberOfCells();
    const std::size_t first = this->Leaves[k].FirstTriangle;
    const std::size_t end =
      k + 1 < this->Leaves.size() ? this->Leaves[k + 1].FirstTriangle : this->TriangleCells.size();
    drawn.assign(std::size_t(cellCount), 0); // the cells that gave triangles
    for (std::size_t t = first; t < end; ++t)
    {
      const vtkIdType cell = this->TriangleCells[t];
      if (cell >= 0 && cell < cellCount)
      {
        drawn[std::size_t(cell)] = 1;
      }
    }
    visited.assign(std::size_t(data->GetNumberOfPoints()), 0);
    auto claim = [&](vtkIdType id)
    {
      if (id < 0 || std::size_t(id) >= visited.size() || visited[std::size_t(id)])
      {
        return;
      }
      visited[std::size_t(id)] = 1;
      double p[3];
      data->GetPoint(id, p);
      const glm::dvec4 point(p[0], p[1], p[2], 1.0);
      const glm::dvec4 clip = modelToClip * point;
      // OpenGL discards a point whose vertex is outside the clip volume.
      if (!(clip.w > 0.0) || !(std::abs(clip.x) <= clip.w) || !(std::abs(clip.y) <= clip.w) ||
        !(std::abs(clip.z) <= clip.w))
      {
        return;
      }
      const glm::dvec3 world =
        identityModel ? glm::dvec3(point) : glm::dvec3(this->LastModel * point);
      // Compared in window depth, as OpenGL compares, through the conversion the compositor
      // draws the surface's depth with; OpenGL clamps the shifted depth to [0, 1].
      const double distance =
        glm::dot(world - this->LastView.Position, this->LastView.ViewDirection);
      const double shifted = std::max(0.0,
        vtkScanlineDepthCompositor::ComputeWindowDepth(distance, zNdcCoefficients) - windowShift);
      // Window coordinates as the rasterizer computes them (pixel (i, j) covers [i, i+1)).
      const double inverseW = 1.0 / clip.w;
      // OpenGL snaps window coordinates to its sub-pixel grid (GL_SUBPIXEL_BITS, 8 on Mesa's
      // llvmpipe) before rasterizing: where a square's edge falls decides between pixels.
      const auto snap = [](double v) { return std::floor(v * 256.0 + 0.5) / 256.0; };
      const glm::dvec2 window(snap((clip.x * inverseW * 0.5 + 0.5) * width),
        snap((clip.y * inverseW * 0.5 + 0.5) * height));
      const int x0 = std::max(0, static_cast<int>(std::ceil(window.x - half - 0.5)));
      const int x1 = std::min(width - 1, static_cast<int>(std::ceil(window.x + half - 0.5)) - 1);
      const int y0 = std::max(0, static_cast<int>(std::ceil(window.y - half - 0.5)));
      const int y1 = std::min(height - 1, static_cast<int>(std::ceil(window.y + half - 0.5)) - 1);
      const auto index = static_cast<std::uint32_t>(points.size());
      bool shown = false;
      for (int y = y0; y <= y1; ++y)
      {
        for (int x = x0; x <= x1; ++x)
        {
          const std::size_t pixel = std::size_t(y) * std::size_t(width) + std::size_t(x);
          if (claims[pixel] == kNoClaim &&
            shifted <= vtkScanlineDepthCompositor::ComputeWindowDepth(
                         double(depth[pixel]), zNdcCoefficients))
          {
            claims[pixel] = index;
            shown = true;
          }
        }
      }
      if (shown)
      {
        points.push_back(
          { static_cast<std::uint32_t>(k), id, EyeDistance(shifted, zNdcCoefficients) });
      }
    };
    // vtkPolyData numbers verts, lines, polygons, then strips; the last drawn first.
    const vtkIdType polysStart = data->GetNumberOfVerts() + data->GetNumberOfLines();
    const vtkIdType stripsStart = polysStart + data->GetNumberOfPolys();
    for (const auto& cells : { std::make_pair(data->GetStrips(), stripsStart),
           std::make_pair(data->GetPolys(), polysStart) })
    {
      for (vtkIdType c = cells.first->GetNumberOfCells(); c-- > 0;)
      {
        const vtkIdType cell = cells.second + c;
        if (cell >= cellCount || !drawn[std::size_t(cell)])
        {
          continue;
        }
        cells.first->GetCellAtId(c, cellPoints);
        const bool strip = cells.first == data->GetStrips();
        DrawOrder(data, cellPoints->GetPointer(0), cellPoints->GetNumberOfIds(), strip, order);
        for (std::size_t j = order.size(); j-- > 0;)
        {
          claim(order[j]);
        }
      }
    }
  }
}

std::size_t RenderBridge::LeafOf(std::size_t triangle) const
{
  const auto after = std::upper_bound(this->Leaves.begin(), this->Leaves.end(), triangle,
    [](std::size_t t, const SourceLeaf& leaf) { return t < leaf.FirstTriangle; });
  return after == this->Leaves.begin() ? 0 : std::size_t(after - this->Leaves.begin()) - 1;
}

namespace
{

// The array image gets for name: the previous frame's when nothing holds it but the bridge (and
// the very image being refilled), so that a frame at an unchanged size neither allocates nor
// faults in fresh pages; a new one otherwise, so that an array a caller kept is never
// overwritten. True when the previous frame's array is kept.
template <class ArrayType>
bool PrepareArray(
  vtkSmartPointer<ArrayType>& kept, vtkImageData* image, const char* name, vtkIdType count)
{
  const bool heldByImage = kept && image->GetPointData()->GetArray(name) == kept.Get();
  const bool free = kept && kept->GetReferenceCount() == (heldByImage ? 2 : 1);
  if (!free || kept->GetNumberOfTuples() != count)
  {
    kept = vtkSmartPointer<ArrayType>::New();
    kept->SetName(name);
    kept->SetNumberOfTuples(count);
    return false;
  }
  return true;
}

} // namespace

vtkMTimeType RenderBridge::KeptArraysTime() const
{
  return std::max(
    { this->KeptIntensity->GetMTime(), this->KeptDepth->GetMTime(), this->KeptMask->GetMTime() });
}

bool RenderBridge::Render(
  Scene scene, const RenderSettings& settings, int threads, vtkImageData* image, std::string& error)
{
  this->HasTriangleIds = false;
  if (settings.Width <= 0 || settings.Height <= 0 ||
    std::size_t(settings.Width) * std::size_t(settings.Height) > kMaxPixels)
  {
    std::ostringstream message;
    message << "image size " << settings.Width << "x" << settings.Height
            << " is empty or larger than the cap of " << kMaxPixels << " pixels (16384x16384)";
    error = message.str();
    return false;
  }
  // vtkSetClampMacro (and vtkProperty's setters) let NaN through: a NaN coefficient would reach
  // every pixel. Infinite ones too (ambient inf gives inf without clamping, NaN after 0 * inf).
  const Material& m = scene.Surface;
  if (!FitsFloat(m.ambient) || !FitsFloat(m.diffuse) || !FitsFloat(m.specular) ||
    !FitsFloat(m.shininess) || !FitsFloat(settings.Background) || m.ambient < 0.0 ||
    m.diffuse < 0.0 || m.specular < 0.0 || m.shininess < 0.0)
  {
    error = "the material (ambient, diffuse, specular, specular power) and the background must "
            "be finite (within float range) and not negative";
    return false;
  }
  scene.Mesh = &this->Mesh;
  this->LastView = scene.View;
  this->LastModel = scene.ModelMatrix;
  // ParaView's VTK defaults to the Sequential backend although STDThread is compiled in.
  const char* backend = vtkSMPTools::GetBackend();
  const std::string useBackend =
    backend && std::strcmp(backend, "Sequential") == 0 ? "STDThread" : (backend ? backend : "");
  const vtkIdType pixels = vtkIdType(settings.Width) * settings.Height;
  bool kept = PrepareArray(this->KeptIntensity, image, "Intensity", pixels);
  kept = PrepareArray(this->KeptDepth, image, "Depth", pixels) && kept;
  kept = PrepareArray(this->KeptMask, image, "Mask", pixels) && kept;
  // The renderer leaves the last frame's background where it is only if the arrays still hold
  // that frame: the same arrays, not modified since (VTK's rule: whoever writes an array calls
  // Modified()). New arrays may reuse the old ones' addresses, so the frame forgets either way.
  if (!kept || this->KeptArraysTime() != this->KeptTime)
  {
    this->Frame.ForgetContents();
  }
  this->Frame.ExternalIntensity = this->KeptIntensity->GetPointer(0);
  this->Frame.ExternalDepth = this->KeptDepth->GetPointer(0);
  this->Frame.ExternalMask = this->KeptMask->GetPointer(0);
  bool rendered = false;
  vtkSMPTools::LocalScope(vtkSMPTools::Config{ threads, useBackend, false },
    [&]()
    {
      const int threadsUsed = vtkSMPTools::GetEstimatedNumberOfThreads();
      this->Core.SetParallelFor(
        [threadsUsed](std::size_t count, const std::function<void(std::size_t, std::size_t)>& body)
        {
          if (threadsUsed <= 1)
          {
            // VTK 9.2's STDThread backend starts a pool even for one thread: about 70 us per
            // stage for nothing.
            body(0, count);
            return;
          }
          vtkSMPTools::For(0, static_cast<vtkIdType>(count),
            [&body](vtkIdType begin, vtkIdType end)
            { body(std::size_t(begin), std::size_t(end)); });
        },
        threadsUsed);
      rendered = this->Core.Render(scene, settings, this->Frame, &this->Stats);
    });
  this->Frame.ExternalIntensity = nullptr;
  this->Frame.ExternalDepth = nullptr;
  this->Frame.ExternalMask = nullptr;
  this->HasTriangleIds = rendered && settings.TriangleIds;
  if (!rendered)
  {
    error = "rendering failed";
    return false;
  }
  image->SetExtent(0, settings.Width - 1, 0, settings.Height - 1, 0, 0);
  image->SetSpacing(1.0, 1.0, 1.0);
  image->SetOrigin(0.0, 0.0, 0.0);
  for (vtkDataArray* array : { static_cast<vtkDataArray*>(this->KeptIntensity),
         static_cast<vtkDataArray*>(this->KeptDepth), static_cast<vtkDataArray*>(this->KeptMask) })
  {
    array->Modified();
    image->GetPointData()->AddArray(array); // replaces an array of the same name
  }
  this->KeptTime = this->KeptArraysTime();
  image->GetPointData()->SetActiveScalars("Intensity");
  return true;
}

} // namespace scanshade
