#include "vtkBumpNormals.h"

#include "BumpMap.h"
#include "vtkBoundaryAwareNormals.h"

#include "vtkAlgorithmOutput.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <cstring>
#include <vector>

vtkStandardNewMacro(vtkBumpNormals);

namespace
{
// Corner angle of triangle (a, b, c) at a, in radians: the weight of the triangle's offset at a.
double CornerAngle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c)
{
  const glm::dvec3 e1 = b - a;
  const glm::dvec3 e2 = c - a;
  const double angle = std::atan2(glm::length(glm::cross(e1, e2)), glm::dot(e1, e2));
  return std::isfinite(angle) ? angle : 0.0;
}

// Calls f(i0, i1, i2) for each triangle of the polygons (fans) and strips, in cell order.
template <typename F>
void ForEachTriangle(vtkPolyData* pd, F&& f)
{
  vtkIdType n;
  const vtkIdType* ids;
  auto polys = vtk::TakeSmartPointer(pd->GetPolys()->NewIterator());
  for (polys->GoToFirstCell(); !polys->IsDoneWithTraversal(); polys->GoToNextCell())
  {
    polys->GetCurrentCell(n, ids);
    for (vtkIdType k = 1; k + 1 < n; ++k)
    {
      f(ids[0], ids[k], ids[k + 1]);
    }
  }
  auto strips = vtk::TakeSmartPointer(pd->GetStrips()->NewIterator());
  for (strips->GoToFirstCell(); !strips->IsDoneWithTraversal(); strips->GoToNextCell())
  {
    strips->GetCurrentCell(n, ids);
    for (vtkIdType k = 0; k + 2 < n; ++k)
    {
      if (k % 2 == 0)
      {
        f(ids[k], ids[k + 1], ids[k + 2]);
      }
      else
      {
        f(ids[k + 1], ids[k], ids[k + 2]);
      }
    }
  }
}
} // namespace

//------------------------------------------------------------------------------
vtkBumpNormals::vtkBumpNormals()
{
  this->SetNumberOfInputPorts(2);
  this->NormalsFilter = vtkBoundaryAwareNormals::New();
}

//------------------------------------------------------------------------------
vtkBumpNormals::~vtkBumpNormals()
{
  this->SetHeightArrayName(nullptr);
  this->NormalsFilter->Delete();
}

//------------------------------------------------------------------------------
void vtkBumpNormals::SetHeightImageConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

//------------------------------------------------------------------------------
void vtkBumpNormals::SetHeightImageData(vtkImageData* image)
{
  this->SetInputData(1, image);
}

//------------------------------------------------------------------------------
const char* vtkBumpNormals::GetWrapAsString()
{
  return this->Wrap == CLAMP ? "Clamp" : "Repeat";
}

//------------------------------------------------------------------------------
int vtkBumpNormals::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    return 1;
  }
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  return 0;
}

//------------------------------------------------------------------------------
// The surface keeps the piece asked of the output (the default), but any piece's texture
// coordinates may sample any texel: the height image is asked for whole (piece 0 of 1, its whole
// extent), as vtkProbeFilter asks for its source.
int vtkBumpNormals::RequestUpdateExtent(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  using SDDP = vtkStreamingDemandDrivenPipeline;
  this->Superclass::RequestUpdateExtent(request, inputVector, outputVector);
  if (vtkInformation* imageInfo = inputVector[1]->GetInformationObject(0))
  {
    imageInfo->Set(SDDP::UPDATE_PIECE_NUMBER(), 0);
    imageInfo->Set(SDDP::UPDATE_NUMBER_OF_PIECES(), 1);
    imageInfo->Set(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
    imageInfo->Remove(SDDP::UPDATE_EXTENT());
    if (imageInfo->Has(SDDP::WHOLE_EXTENT()))
    {
      imageInfo->Set(SDDP::UPDATE_EXTENT(), imageInfo->Get(SDDP::WHOLE_EXTENT()), 6);
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
bool vtkBumpNormals::ExtractHeightSamples(
  vtkImageData* image, int& width, int& height, std::vector<float>& samples, std::string& error)
{
  width = height = 0;
  samples.clear();
  if (!image)
  {
    error = "no height image";
    return false;
  }
  int dims[3];
  image->GetDimensions(dims);
  if (dims[0] < 1 || dims[1] < 1 || dims[2] < 1)
  {
    error = "the height image is empty";
    return false;
  }
  if (dims[2] != 1)
  {
    error = "the height image is not 2D (it has " + std::to_string(dims[2]) + " slices in z)";
    return false;
  }
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!scalars || scalars->GetNumberOfTuples() != static_cast<vtkIdType>(dims[0]) * dims[1])
  {
    error = "the height image has no point scalars";
    return false;
  }
  const int nc = scalars->GetNumberOfComponents();
  const vtkIdType n = scalars->GetNumberOfTuples();
  samples.resize(static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    double value;
    if (nc >= 3)
    {
      value = 0.2126 * scalars->GetComponent(i, 0) + 0.7152 * scalars->GetComponent(i, 1) +
        0.0722 * scalars->GetComponent(i, 2);
    }
    else
    {
      value = scalars->GetComponent(i, 0);
    }
    samples[static_cast<std::size_t>(i)] = static_cast<float>(value);
  }
  width = dims[0];
  height = dims[1];
  return true;
}

//------------------------------------------------------------------------------
// The height source and what it needs; fills map in image mode. False after vtkErrorMacro.
bool vtkBumpNormals::ValidateInput(
  vtkPolyData* input, vtkImageData* image, scanshade::HeightMap& map)
{
  const bool haveName = this->HeightArrayName && this->HeightArrayName[0];
  const bool imageMode = this->GetNumberOfInputConnections(1) > 0;
  if (!std::isfinite(this->BumpScale))
  {
    vtkErrorMacro("BumpScale is not finite.");
    return false;
  }
  if (!imageMode && !haveName)
  {
    vtkErrorMacro("No height: set HeightArrayName or connect a height image "
                  "(SetHeightImageConnection / SetHeightImageData).");
    return false;
  }
  if (imageMode && haveName)
  {
    vtkWarningMacro("Both a height image and HeightArrayName are set; using the height image.");
  }
  if (input->GetNumberOfPoints() == 0)
  {
    return true; // nothing to bump, and not an error
  }
  // The cells, points and arrays are read unchecked below, as vtkBoundaryAwareNormals reads them.
  std::string error;
  if (!vtkBoundaryAwareNormals::ValidatePolyData(input, error))
  {
    vtkErrorMacro(<< error);
    return false;
  }
  if (imageMode)
  {
    if (!ExtractHeightSamples(image, map.Width, map.Height, map.Samples, error))
    {
      vtkErrorMacro("Bad height image: " << error << ".");
      return false;
    }
    map.Wrap = this->Wrap == CLAMP ? scanshade::WrapMode::Clamp : scanshade::WrapMode::Repeat;
    vtkDataArray* tcoords = input->GetPointData()->GetTCoords();
    if (!tcoords || tcoords->GetNumberOfComponents() < 2)
    {
      vtkErrorMacro("A height image needs texture coordinates (point data TCoords with at least "
                    "two components); the input has none.");
      return false;
    }
  }
  else
  {
    vtkDataArray* heights = input->GetPointData()->GetArray(this->HeightArrayName);
    if (!heights)
    {
      vtkErrorMacro("The input has no point array named \"" << this->HeightArrayName << "\".");
      return false;
    }
    if (heights->GetNumberOfComponents() != 1)
    {
      vtkErrorMacro("The height array \"" << this->HeightArrayName << "\" has "
                                          << heights->GetNumberOfComponents()
                                          << " components; it needs one.");
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkBumpNormals::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  vtkImageData* image =
    this->GetNumberOfInputConnections(1) > 0 ? vtkImageData::GetData(inputVector[1]) : nullptr;
  this->NormalsComputed = false;
  output->Initialize();
  if (!input)
  {
    return 1;
  }
  if (input->GetNumberOfPolys() + input->GetNumberOfStrips() == 0)
  {
    // Nothing to bump (an empty piece, points, lines): the input passes through as
    // vtkBoundaryAwareNormals passes it, whatever the heights or texture coordinates are.
    std::string error;
    if (!vtkBoundaryAwareNormals::ValidatePolyData(input, error))
    {
      vtkErrorMacro(<< error);
      return 1;
    }
    output->ShallowCopy(input);
    return 1;
  }
  scanshade::HeightMap map;
  if (!this->ValidateInput(input, image, map) || input->GetNumberOfPoints() == 0)
  {
    return 1;
  }
  const bool imageMode = this->GetNumberOfInputConnections(1) > 0;

  // The surface with normals: the input's, or computed.
  vtkSmartPointer<vtkPolyData> surface = input;
  if (!input->GetPointData()->GetNormals())
  {
    vtkNew<vtkPolyData> copy;
    copy->ShallowCopy(input);
    this->NormalsFilter->SetInputData(copy);
    this->NormalsFilter->Update();
    surface = this->NormalsFilter->GetOutput();
    this->NormalsFilter->SetInputData(nullptr);
    this->NormalsComputed = true;
    if (surface->GetNumberOfPoints() == 0)
    {
      vtkErrorMacro("The input has no normals and vtkBoundaryAwareNormals could not compute them.");
      return 1;
    }
  }
  vtkPointData* pd = surface->GetPointData();
  vtkDataArray* normals = pd->GetNormals();
  if (!normals)
  {
    vtkErrorMacro("vtkBoundaryAwareNormals gave the surface no normals.");
    return 1;
  }
  const vtkIdType numPoints = surface->GetNumberOfPoints();
  if (normals->GetNumberOfComponents() != 3 || normals->GetNumberOfTuples() != numPoints)
  {
    vtkErrorMacro("The normals array has " << normals->GetNumberOfTuples() << " tuples of "
                                           << normals->GetNumberOfComponents()
                                           << " components; expected " << numPoints << " of 3.");
    return 1;
  }

  vtkSmartPointer<vtkDataArray> result;
  if (this->BumpScale == 0.0)
  {
    // Bit-identical: the input array itself when it is already named "Normals", else a copy.
    if (normals->GetName() && std::strcmp(normals->GetName(), "Normals") == 0)
    {
      result = normals;
    }
    else
    {
      result = vtk::TakeSmartPointer(normals->NewInstance());
      result->DeepCopy(normals);
      result->SetName("Normals");
    }
  }
  else
  {
    const float scale = static_cast<float>(this->BumpScale);
    std::vector<glm::vec3> n(static_cast<std::size_t>(numPoints));
    for (vtkIdType i = 0; i < numPoints; ++i)
    {
      double v[3];
      normals->GetTuple(i, v);
      n[i] =
        glm::vec3(static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]));
    }
    vtkPoints* points = surface->GetPoints();
    auto point = [points](vtkIdType i)
    {
      double p[3];
      points->GetPoint(i, p);
      return glm::dvec3(p[0], p[1], p[2]);
    };

    // Per point: (F_u, F_v) at its (u, v) in image mode; its height in array mode.
    std::vector<glm::vec2> gradient;
    std::vector<glm::dvec2> uv;
    std::vector<double> h;
    if (imageMode)
    {
      vtkDataArray* tcoords = pd->GetTCoords();
      gradient.resize(n.size());
      uv.resize(n.size());
      for (vtkIdType i = 0; i < numPoints; ++i)
      {
        uv[i] = glm::dvec2(tcoords->GetComponent(i, 0), tcoords->GetComponent(i, 1));
        gradient[i] = scanshade::HeightGradient(map, glm::vec2(uv[i]));
      }
    }
    else
    {
      vtkDataArray* heights = pd->GetArray(this->HeightArrayName);
      h.resize(n.size());
      for (vtkIdType i = 0; i < numPoints; ++i)
      {
        h[i] = heights->GetComponent(i, 0);
      }
    }

    // Angle-weighted sum of each triangle's offset at its corners, in cell order.
    std::vector<glm::dvec3> sum(n.size(), glm::dvec3(0.0));
    std::vector<double> weight(n.size(), 0.0);
    ForEachTriangle(surface,
      [&](vtkIdType a, vtkIdType b, vtkIdType c)
      {
        const vtkIdType corner[3] = { a, b, c };
        const glm::dvec3 p[3] = { point(a), point(b), point(c) };
        scanshade::BumpFrame frame;
        glm::vec2 dF(0.0f);
        if (imageMode)
        {
          frame = scanshade::MakeBumpFrame(p[0], p[1], p[2], uv[a], uv[b], uv[c]);
        }
        else
        {
          frame = scanshade::MakeBumpFrame(p[0], p[1], p[2]);
          dF = glm::vec2(static_cast<float>(h[b] - h[a]), static_cast<float>(h[c] - h[a]));
        }
        if (!frame.Valid)
        {
          return;
        }
        for (int k = 0; k < 3; ++k)
        {
          const vtkIdType v = corner[k];
          const double w = CornerAngle(p[k], p[(k + 1) % 3], p[(k + 2) % 3]);
          const glm::vec3 offset =
            scanshade::BlinnOffset(frame, n[v], imageMode ? gradient[v] : dF);
          sum[v] += w * glm::dvec3(offset);
          weight[v] += w;
        }
      });

    vtkNew<vtkFloatArray> out;
    out->SetName("Normals");
    out->SetNumberOfComponents(3);
    out->SetNumberOfTuples(numPoints);
    for (vtkIdType i = 0; i < numPoints; ++i)
    {
      glm::vec3 m = n[i];
      if (weight[i] > 0.0)
      {
        m = scanshade::PerturbNormal(n[i], glm::vec3(sum[i] / weight[i]), scale);
      }
      out->SetTypedTuple(i, &m.x);
    }
    result = out;
  }

  output->ShallowCopy(surface);
  // The field data is the input's even when the surface is vtkBoundaryAwareNormals' output.
  output->GetFieldData()->ShallowCopy(input->GetFieldData());
  vtkPointData* outPD = output->GetPointData();
  if (outPD->GetNormals() != result)
  {
    outPD->RemoveArray("Normals"); // a non-active array of that name would be a duplicate
    outPD->SetNormals(result);     // replaces the active normals
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkBumpNormals::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "HeightArrayName: " << (this->HeightArrayName ? this->HeightArrayName : "(none)")
     << "\n";
  os << indent
     << "HeightImage: " << (this->GetNumberOfInputConnections(1) > 0 ? "connected" : "(none)")
     << "\n";
  os << indent << "BumpScale: " << this->BumpScale << "\n";
  os << indent << "Wrap: " << this->GetWrapAsString() << "\n";
  os << indent << "NormalsComputed: " << (this->NormalsComputed ? "true" : "false") << "\n";
}
