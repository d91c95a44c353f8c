#include "vtkScanlinePolyDataMapper.h"

#include "vtkScanlineDepthCompositor.h"
#include "vtkScanlineRenderBridge.h"

#include <vtkActor.h>
#include <vtkAlgorithm.h>
#include <vtkBoundingBox.h>
#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkCompositeDataDisplayAttributes.h>
#include <vtkCompositeDataIterator.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkHardwareSelector.h>
#include <vtkIdList.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkMath.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <cstdint>
#include <limits>

vtkStandardNewMacro(vtkScanlinePolyDataMapper);

struct vtkScanlinePolyDataMapper::PointSelection
{
  std::vector<double> Key; // the frame's ids key and the depth conversion
  std::vector<std::uint32_t> Claims;
  std::vector<scanshade::RenderBridge::ClaimedPoint> Points;
  vtkNew<vtkFloatArray> Depth;
};

vtkScanlinePolyDataMapper::vtkScanlinePolyDataMapper()
  : Bridge(new scanshade::RenderBridge)
  , Image(vtkImageData::New())
  , Compositor(vtkSmartPointer<vtkScanlineDepthCompositor>::New())
  , SelectionCompositor(vtkSmartPointer<vtkScanlineDepthCompositor>::New())
  , SelectionImage(vtkSmartPointer<vtkImageData>::New())
{
  this->SelectionCompositor->EncodedIdsOn();
}

vtkScanlinePolyDataMapper::~vtkScanlinePolyDataMapper()
{
  this->SetRegionArrayName(nullptr);
  this->SetBumpArrayName(nullptr);
  this->SetPointIdArrayName(nullptr);
  this->SetCellIdArrayName(nullptr);
  this->SetCompositeIdArrayName(nullptr);
  this->SetProcessIdArrayName(nullptr);
  this->Image->Delete();
}

void vtkScanlinePolyDataMapper::SetBumpMap(vtkImageData* heights)
{
  if (this->BumpMap != heights)
  {
    this->BumpMap = heights;
    this->Modified();
  }
}

vtkImageData* vtkScanlinePolyDataMapper::GetBumpMap()
{
  return this->BumpMap;
}

int vtkScanlinePolyDataMapper::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCompositeDataSet");
  return 1;
}

void vtkScanlinePolyDataMapper::SetCompositeDataDisplayAttributes(
  vtkCompositeDataDisplayAttributes* attributes)
{
  if (this->CompositeAttributes != attributes)
  {
    this->CompositeAttributes = attributes;
    this->Modified();
  }
}

vtkCompositeDataDisplayAttributes* vtkScanlinePolyDataMapper::GetCompositeDataDisplayAttributes()
{
  return this->CompositeAttributes;
}

void vtkScanlinePolyDataMapper::ComputeBounds()
{
  // vtkPolyDataMapper only knows vtkPolyData; composite input is bounded by its visible leaves.
  vtkMath::UninitializeBounds(this->Bounds);
  vtkBoundingBox box;
  scanshade::ForEachVisibleLeaf(this->GetInputDataObject(0, 0), this->CompositeAttributes,
    [&box](vtkPolyData* leaf, unsigned int)
    {
      if (leaf->GetNumberOfPoints() > 0)
      {
        double bounds[6];
        leaf->GetCellsBounds(bounds);
        box.AddBounds(bounds);
      }
      return true;
    });
  if (box.IsValid())
  {
    box.GetBounds(this->Bounds);
  }
}

vtkImageData* vtkScanlinePolyDataMapper::RenderImage(vtkRenderer* renderer, vtkActor* actor)
{
  if (!this->GetInputDataObject(0, 0))
  {
    vtkErrorMacro(<< "No input!"); // as RenderPiece says; not a background image
    this->Image->Initialize();
    return this->Image;
  }
  if (!this->Static && this->GetInputAlgorithm())
  {
    this->GetInputAlgorithm()->Update();
  }
  // In a window the image has the renderer's tiled size: the pixels the viewport covers.
  int size[2] = { this->ImageSize[0], this->ImageSize[1] };
  if (renderer->GetRenderWindow())
  {
    int width, height, x, y;
    renderer->GetTiledSizeAndOrigin(&width, &height, &x, &y);
    if (width > 0 && height > 0)
    {
      size[0] = width;
      size[1] = height;
    }
  }
  if (!this->Render(renderer, actor, size))
  {
    this->Image->Initialize();
  }
  return this->Image;
}

bool vtkScanlinePolyDataMapper::Render(
  vtkRenderer* renderer, vtkActor* actor, const int size[2], bool ids)
{
  std::string error;
  vtkProperty* property = actor->GetProperty();
  const scanshade::ShadingMode mode = scanshade::ShadingModeFromVTK(property->GetInterpolation());
  const scanshade::MeshRequest request =
    scanshade::MakeMeshRequest(mode, this->NormalsSource, this->FeatureAngle, this->Splitting,
      this->RegionArrayName, this->BumpMap, true, this->BumpArrayName, this->BumpScale);
  if (!this->Bridge->UpdateMesh(
        this->GetInputDataObject(0, 0), request, error, this->CompositeAttributes))
  {
    vtkErrorMacro(<< error);
    return false;
  }

  scanshade::Scene scene;
  scanshade::RenderSettings settings;
  if (!scanshade::ConvertActor(renderer, actor,
        scanshade::MakeAttenuationOverride(
          static_cast<scanshade::AttenuationLaw>(this->AttenuationMode), this->AttenuationK),
        size, scene, settings, error))
  {
    vtkErrorMacro(<< error);
    return false;
  }
  scene.Bump = this->Bridge->GetHeightMap();
  scene.BumpScale = static_cast<float>(this->BumpScale);
  settings.Interpolate = this->PerspectiveCorrect ? scanshade::Interpolation::PerspectiveCorrect
                                                  : scanshade::Interpolation::ScreenSpace;
  settings.ClampIntensity = this->ClampIntensity;
  settings.TriangleIds = ids;
  // A selection renders once per pass; the ids depend on the image size, the projection, the
  // actor's matrix, the mesh and what decides coverage, none of which a pass changes.
  std::vector<double> key;
  if (ids)
  {
    key = { double(size[0]), double(size[1]), double(this->Bridge->GetMeshGeneration()),
      double(this->GetMTime()), double(settings.Mode), double(settings.Interpolate),
      double(settings.BackfaceCulling), double(settings.FrontfaceCulling) };
    for (int column = 0; column < 4; ++column)
    {
      for (int row = 0; row < 4; ++row)
      {
        key.push_back(scene.View.WorldToClip[column][row]);
        key.push_back(scene.ModelMatrix[column][row]);
      }
    }
    if (this->Bridge->GetTriangleIds() && key == this->IdsKey &&
      this->Image->GetNumberOfPoints() == vtkIdType(size[0]) * size[1])
    {
      return true;
    }
  }
  this->IdsKey.clear();
  if (!this->Bridge->Render(scene, settings, this->NumberOfThreads, this->Image, error))
  {
    vtkErrorMacro(<< error);
    return false;
  }
  this->IdsKey = key;
  return true;
}

const unsigned int* vtkScanlinePolyDataMapper::GetLastTriangleIds() const
{
  return this->Bridge->GetTriangleIds();
}

bool vtkScanlinePolyDataMapper::GetSelectionCell(
  unsigned int triangle, unsigned int& flatIndex, vtkIdType& cellId) const
{
  const std::vector<vtkIdType>& cells = this->Bridge->GetTriangleCells();
  if (triangle >= cells.size())
  {
    return false;
  }
  flatIndex = this->Bridge->GetSourceLeaves()[this->Bridge->LeafOf(triangle)].FlatIndex;
  cellId = cells[triangle];
  return true;
}

namespace
{
// A one-component integer array of the data's cell (or point) data with one value per cell
// (point): ids in floats would be rounded past 2^24. VTK's mappers take a composite-index
// array only as unsigned int (compositeOnly), and so does this one.
vtkDataArray* SelectionArray(
  vtkDataSetAttributes* attributes, const char* name, vtkIdType count, bool compositeOnly = false)
{
  vtkDataArray* array = name && attributes ? attributes->GetArray(name) : nullptr;
  if (!array || array->GetNumberOfComponents() != 1 || array->GetNumberOfTuples() != count)
  {
    return nullptr;
  }
  const int type = array->GetDataType();
  const bool integer = type == VTK_CHAR || type == VTK_SIGNED_CHAR || type == VTK_UNSIGNED_CHAR ||
    type == VTK_SHORT || type == VTK_UNSIGNED_SHORT || type == VTK_INT ||
    type == VTK_UNSIGNED_INT || type == VTK_LONG || type == VTK_UNSIGNED_LONG ||
    type == VTK_LONG_LONG || type == VTK_UNSIGNED_LONG_LONG || type == VTK_ID_TYPE;
  return (compositeOnly ? type == VTK_UNSIGNED_INT : integer) ? array : nullptr;
}

// The id an id array gives a cell or point, or -1 where it gives none the selector can carry:
// negative, or from 2^48 on (two 24-bit passes), unsigned 64-bit values among them (cast from
// double to vtkIdType they would be undefined). Such a cell or point is then drawn in no pass,
// rather than read back as id 0 where the id passes draw nothing.
vtkIdType SelectionId(vtkDataArray* ids, vtkIdType tuple)
{
  const double id = ids->GetComponent(tuple, 0);
  return id >= 0.0 && id < 281474976710656.0 ? static_cast<vtkIdType>(id) : -1;
}

// The 24-bit value vtkHardwareSelector reads back from a colour it handed out.
unsigned int ColorCode(const float color[3])
{
  unsigned int code = 0;
  for (int c = 2; c >= 0; --c)
  {
    const long byte = std::lround(double(color[c]) * 255.0);
    code = (code << 8) | static_cast<unsigned int>(byte < 0 ? 0 : (byte > 255 ? 255 : byte));
  }
  return code;
}
} // namespace

void vtkScanlinePolyDataMapper::RenderSelectionPass(
  vtkRenderer* renderer, vtkActor* actor, vtkHardwareSelector* selector)
{
  const bool pointPicking =
    selector->GetFieldAssociation() == vtkDataObject::FIELD_ASSOCIATION_POINTS;
  if (!this->DrawInWindow || !vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow()) ||
    (!pointPicking && selector->GetFieldAssociation() != vtkDataObject::FIELD_ASSOCIATION_CELLS))
  {
    return;
  }
  if (!this->Static && this->GetInputAlgorithm())
  {
    this->GetInputAlgorithm()->Update();
  }
  int size[2], origin[2];
  renderer->GetTiledSizeAndOrigin(&size[0], &size[1], &origin[0], &origin[1]);
  if (size[0] <= 0 || size[1] <= 0)
  {
    return;
  }
  this->InvokeEvent(vtkCommand::StartEvent, nullptr);
  const bool rendered = this->Render(renderer, actor, size, true);
  this->InvokeEvent(vtkCommand::EndEvent, nullptr);
  const unsigned int* ids = rendered ? this->Bridge->GetTriangleIds() : nullptr;
  vtkDataArray* depth = this->Image->GetPointData()->GetArray("Depth");
  const vtkIdType pixels = vtkIdType(size[0]) * size[1];
  if (!ids || !vtkFloatArray::SafeDownCast(depth) || depth->GetNumberOfTuples() != pixels)
  {
    return;
  }

  // What the pass draws, as VTK 9.2's vtkHardwareSelector decodes it (24 bits a pass): the prop
  // colour it hands out, the composite index and the cell id as they are (the actor pass says
  // which pixels hold anything), the process id + 1.
  selector->BeginRenderProp(); // sets the prop's colour (actor pass) or process id + 1
  const int pass = selector->GetCurrentPass();
  const unsigned int propCode = ColorCode(selector->GetPropColorValue());
  const bool byProcessArray = pass == vtkHardwareSelector::PROCESS_PASS &&
    selector->GetUseProcessIdFromData() && this->ProcessIdArrayName;
  const bool drawn = pass == vtkHardwareSelector::ACTOR_PASS ||
    pass == vtkHardwareSelector::COMPOSITE_INDEX_PASS ||
    pass == vtkHardwareSelector::PROCESS_PASS ||
    (pointPicking ? pass == vtkHardwareSelector::POINT_ID_LOW24 ||
          pass == vtkHardwareSelector::POINT_ID_HIGH24
                  : pass == vtkHardwareSelector::CELL_ID_LOW24 ||
          pass == vtkHardwareSelector::CELL_ID_HIGH24);
  const bool composite =
    vtkCompositeDataSet::SafeDownCast(this->GetInputDataObject(0, 0)) != nullptr;
  // The process pass's code for a process id from the data (-1: none, the prop's code then), and
  // an id pass's 24 bits of an id, low or high.
  auto processCode = [propCode](double process) -> long long
  { return process >= 0.0 && process < double(0xffffff) ? (long long)(process) + 1 : propCode; };
  auto idCode = [](vtkIdType id, bool high) -> long long
  { return (long long)((high ? id >> 24 : id) & 0xffffff); };
  // The window-depth conversion of this view, for the codes' depth and the points' claims.
  vtkMatrix4x4* projection =
    renderer->GetActiveCamera()->GetProjectionTransformMatrix(double(size[0]) / size[1], -1.0, 1.0);
  double zNdc[4] = { projection->GetElement(2, 2), projection->GetElement(2, 3),
    projection->GetElement(3, 2), projection->GetElement(3, 3) };

  // The arrays each leaf offers, looked up once a pass.
  struct LeafArrays
  {
    vtkPolyData* Data = nullptr;
    vtkDataArray* CellIds = nullptr;
    vtkDataArray* PointIds = nullptr;
    vtkDataArray* Composite = nullptr;
    vtkDataArray* CellProcess = nullptr;
    vtkDataArray* PointProcess = nullptr;
  };
  const auto& leaves = this->Bridge->GetSourceLeaves();
  std::vector<LeafArrays> arrays(leaves.size());
  for (std::size_t k = 0; k < leaves.size(); ++k)
  {
    vtkPolyData* data = leaves[k].Data;
    if (!data)
    {
      continue;
    }
    const vtkIdType cells = data->GetNumberOfCells();
    arrays[k].Data = data;
    arrays[k].CellIds = SelectionArray(data->GetCellData(), this->CellIdArrayName, cells);
    arrays[k].PointIds =
      SelectionArray(data->GetPointData(), this->PointIdArrayName, data->GetNumberOfPoints());
    arrays[k].Composite =
      SelectionArray(data->GetCellData(), this->CompositeIdArrayName, cells, true);
    arrays[k].CellProcess = SelectionArray(data->GetCellData(), this->ProcessIdArrayName, cells);
    arrays[k].PointProcess =
      SelectionArray(data->GetPointData(), this->ProcessIdArrayName, data->GetNumberOfPoints());
  }

  const std::vector<vtkIdType>& triangleCells = this->Bridge->GetTriangleCells();
  vtkNew<vtkIdList> cellPoints;
  vtkIdType maxCell = -1;
  // The code of a triangle, worked out once per run of pixels showing it; -1: not drawn.
  auto codeOf = [&](unsigned int triangle) -> long long
  {
    if (triangle >= triangleCells.size() || leaves.empty())
    {
      return -1;
    }
    const std::size_t leaf = this->Bridge->LeafOf(triangle);
    const LeafArrays& a = arrays[leaf];
    const vtkIdType cell =
      a.CellIds ? SelectionId(a.CellIds, triangleCells[triangle]) : triangleCells[triangle];
    if (cell < 0)
    {
      return -1; // drawn in no pass
    }
    maxCell = std::max(maxCell, cell);
    switch (pass)
    {
      case vtkHardwareSelector::ACTOR_PASS:
        return propCode;
      case vtkHardwareSelector::COMPOSITE_INDEX_PASS:
      {
        const double index = a.Composite ? a.Composite->GetComponent(triangleCells[triangle], 0)
                                         : double(composite ? leaves[leaf].FlatIndex : 1u);
        return index >= 0.0 && index <= double(0xffffff) ? (long long)(index) : -1;
      }
      case vtkHardwareSelector::PROCESS_PASS:
      {
        if (!byProcessArray)
        {
          return propCode;
        }
        double process = -1.0;
        if (a.CellProcess)
        {
          process = a.CellProcess->GetComponent(triangleCells[triangle], 0);
        }
        else if (a.PointProcess)
        {
          a.Data->GetCellPoints(triangleCells[triangle], cellPoints);
          if (cellPoints->GetNumberOfIds() > 0)
          {
            process = a.PointProcess->GetComponent(cellPoints->GetId(0), 0);
          }
        }
        return processCode(process);
      }
      case vtkHardwareSelector::CELL_ID_LOW24:
      case vtkHardwareSelector::CELL_ID_HIGH24:
        return idCode(cell, pass == vtkHardwareSelector::CELL_ID_HIGH24);
      default:
        return -1;
    }
  };

  vtkFloatArray* codes =
    vtkFloatArray::SafeDownCast(this->SelectionImage->GetPointData()->GetArray("Intensity"));
  vtkUnsignedCharArray* mask =
    vtkUnsignedCharArray::SafeDownCast(this->SelectionImage->GetPointData()->GetArray("Mask"));
  if (!codes || !mask)
  {
    vtkNew<vtkFloatArray> newCodes;
    newCodes->SetName("Intensity");
    vtkNew<vtkUnsignedCharArray> newMask;
    newMask->SetName("Mask");
    this->SelectionImage->GetPointData()->AddArray(newCodes);
    this->SelectionImage->GetPointData()->AddArray(newMask);
    codes = newCodes;
    mask = newMask;
  }
  codes->SetNumberOfTuples(pixels);
  mask->SetNumberOfTuples(pixels);
  float* codeOut = codes->GetPointer(0);
  unsigned char* maskOut = mask->GetPointer(0);
  if (pointPicking)
  {
    // VTK 9.2's vtkOpenGLPolyDataMapper (vtkCompositePolyDataMapper2 likewise) draws every
    // pass of a point selection, the actor, composite and process passes too, as GL_POINTS:
    // RenderPieceDraw sets the point size to GetPointPickingPrimitiveSize(), 6 pixels for the
    // points of polygons and strips (2 for verts, 4 for lines, which this mapper does not draw).
    // vtkOpenGLHardwareSelector::BeginSelection first renders the scene normally ("render
    // normally to set the zbuffer") and keeps that depth (PreserveDepthBufferOn); the points
    // are depth-tested against it (GL_LEQUAL) without writing depth (RenderPieceStart:
    // glDepthMask(GL_FALSE)), so the point drawn last shows where several pass. What lets a
    // point pass over its own surface is GetCoincidentParameters' "hardware picking always
    // offset due to saved zbuffer": offset -= 2, which the fragment shader of VTK 9.2 applies
    // as gl_FragDepth = gl_FragCoord.z + cFactor * cscale + 1.0 * cOffset / 65000 (cscale, the
    // depth slope, is 0 over a point): a point is moved 2/65000 of the depth range towards
    // the camera. So a pixel of a point's 6 x 6 square shows the point if its window depth less
    // 2/65000 is not behind the surface's there. The surface here is this frame's Depth, the one
    // BeginSelection's render composited; the CPU decides which point each pixel shows, and
    // the codes are drawn at the points' shifted depths, depth-tested but not written, so that
    // other actors still hide them as they hide VTK's.
    const int pointSize = 6;
    const double windowShift = 2.0 / 65000.0;
    if (!this->Points)
    {
      this->Points.reset(new PointSelection);
      this->Points->Depth->SetName("Depth");
    }
    PointSelection& selection = *this->Points;
    std::vector<double> key = this->IdsKey;
    key.insert(key.end(), zNdc, zNdc + 4);
    if (key != selection.Key)
    {
      this->Bridge->ClaimPoints(vtkFloatArray::SafeDownCast(depth)->GetPointer(0), size[0], size[1],
        zNdc, windowShift, pointSize, selection.Claims, selection.Points);
      selection.Key = key;
    }
    // Each shown point's code once: what VTK's ProcessSelectorPixelBuffers reports for it, its
    // PointIdArrayName value or its id, its process id from the point data; and the maximum
    // point id as VTK's UpdateMaximumPointCellIds takes it (the points' count, the array's
    // range), which decides whether the high 24 bits need a pass.
    std::vector<long long> pointCodes(selection.Points.size(), -1);
    vtkIdType maxPoint = -1;
    for (const auto& leaf : arrays)
    {
      if (leaf.Data)
      {
        maxPoint = std::max(maxPoint, leaf.Data->GetNumberOfPoints() - 1);
        if (leaf.PointIds)
        {
          // Within the ids the passes carry (see SelectionId): a cast beyond would be undefined.
          const double top = std::min(leaf.PointIds->GetRange()[1], 281474976710655.0);
          maxPoint = std::max(maxPoint, top >= 0.0 ? static_cast<vtkIdType>(top) : vtkIdType(-1));
        }
      }
    }
    for (std::size_t k = 0; k < selection.Points.size(); ++k)
    {
      const auto& shown = selection.Points[k];
      const LeafArrays& a = arrays[shown.Leaf];
      const vtkIdType point = a.PointIds ? SelectionId(a.PointIds, shown.Point) : shown.Point;
      if (point < 0)
      {
        continue; // drawn in no pass (pointCodes[k] stays -1)
      }
      switch (pass)
      {
        case vtkHardwareSelector::ACTOR_PASS:
          pointCodes[k] = propCode;
          break;
        case vtkHardwareSelector::COMPOSITE_INDEX_PASS:
          pointCodes[k] = composite ? leaves[shown.Leaf].FlatIndex : 1u;
          break;
        case vtkHardwareSelector::PROCESS_PASS:
        {
          pointCodes[k] = processCode(
            byProcessArray && a.PointProcess ? a.PointProcess->GetComponent(shown.Point, 0) : -1.0);
          break;
        }
        case vtkHardwareSelector::POINT_ID_LOW24:
        case vtkHardwareSelector::POINT_ID_HIGH24:
          pointCodes[k] = idCode(point, pass == vtkHardwareSelector::POINT_ID_HIGH24);
          break;
        default:
          break;
      }
    }
    selection.Depth->SetNumberOfTuples(pixels);
    float* depthOut = selection.Depth->GetPointer(0);
    for (vtkIdType p = 0; p < pixels; ++p)
    {
      const std::uint32_t claim = selection.Claims[std::size_t(p)];
      const long long code = claim == scanshade::RenderBridge::kNoClaim ? -1 : pointCodes[claim];
      codeOut[p] = code >= 0 ? static_cast<float>(code) : 0.0f;
      maskOut[p] = code >= 0;
      depthOut[p] =
        code >= 0 ? selection.Points[claim].Depth : std::numeric_limits<float>::infinity();
    }
    selection.Depth->Modified();
    depth = selection.Depth;
    if (maxPoint >= 0)
    {
      selector->UpdateMaximumPointId(maxPoint);
    }
  }
  else
  {
    unsigned int lastTriangle = 0xffffffffu;
    long long lastCode = -1;
    for (vtkIdType p = 0; p < pixels; ++p)
    {
      const unsigned int triangle = ids[p];
      if (triangle != lastTriangle)
      {
        lastTriangle = triangle;
        lastCode = triangle == 0xffffffffu ? -1 : codeOf(triangle);
      }
      codeOut[p] = lastCode >= 0 ? static_cast<float>(lastCode) : 0.0f; // below 2^24: exact
      maskOut[p] = lastCode >= 0;
    }
  }
  if (maxCell >= 0)
  {
    selector->UpdateMaximumCellId(maxCell);
  }
  codes->Modified();
  mask->Modified();
  if (drawn)
  {
    this->SelectionImage->SetDimensions(size[0], size[1], 1);
    // The frame's own depth, shared; for a point selection the points' own.
    this->SelectionImage->GetPointData()->AddArray(depth);
    this->SelectionCompositor->SetDepthWrites(!pointPicking);
    this->SelectionCompositor->Draw(renderer, this->SelectionImage, zNdc);
    // Let go of the frame's depth: held here, it would keep the next frame from rendering into
    // its own arrays (the bridge never writes an array someone else holds), and cost a copy.
    this->SelectionImage->GetPointData()->RemoveArray("Depth");
  }
  selector->EndRenderProp();
}

void vtkScanlinePolyDataMapper::RenderPiece(vtkRenderer* renderer, vtkActor* actor)
{
  if (!this->GetInputDataObject(0, 0))
  {
    vtkErrorMacro(<< "No input!");
    return;
  }
  if (vtkHardwareSelector* selector = renderer->GetSelector())
  {
    // Hardware selection draws ids, not colours.
    this->RenderSelectionPass(renderer, actor, selector);
    return;
  }
  this->Points.reset(); // a point selection's buffers are not kept past it
  this->InvokeEvent(vtkCommand::StartEvent, nullptr);
  vtkImageData* image = this->RenderImage(renderer, actor);
  this->InvokeEvent(vtkCommand::EndEvent, nullptr);
  const bool live = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow()) != nullptr;
  if (this->DrawInWindow && live && image->GetNumberOfPoints() > 0)
  {
    int* dimensions = image->GetDimensions();
    vtkMatrix4x4* projection = renderer->GetActiveCamera()->GetProjectionTransformMatrix(
      double(dimensions[0]) / dimensions[1], -1.0, 1.0);
    double coefficients[4] = { projection->GetElement(2, 2), projection->GetElement(2, 3),
      projection->GetElement(3, 2), projection->GetElement(3, 3) };
    this->Compositor->Draw(renderer, image, coefficients);
  }
}

double vtkScanlinePolyDataMapper::GetLastRenderMilliseconds() const
{
  return this->Bridge->GetStats().TotalMs;
}

void vtkScanlinePolyDataMapper::GetLastStageMilliseconds(double milliseconds[4]) const
{
  scanshade::GetStageMilliseconds(this->Bridge->GetStats(), milliseconds);
}

vtkIdType vtkScanlinePolyDataMapper::GetLastNumberOfShadedPixels() const
{
  return static_cast<vtkIdType>(this->Bridge->GetStats().PixelsShaded);
}

std::string vtkScanlinePolyDataMapper::GetLastKernel() const
{
  return this->Bridge->GetStats().Kernel;
}

void vtkScanlinePolyDataMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Compositor->ReleaseGraphicsResources(window);
  this->SelectionCompositor->ReleaseGraphicsResources(window);
  this->Superclass::ReleaseGraphicsResources(window);
}

void vtkScanlinePolyDataMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ImageSize: " << this->ImageSize[0] << " x " << this->ImageSize[1] << "\n";
  os << indent << "PerspectiveCorrect: " << this->PerspectiveCorrect << "\n";
  os << indent << "AttenuationMode: " << this->AttenuationMode << "\n";
  os << indent << "AttenuationK: " << this->AttenuationK << "\n";
  os << indent << "NormalsSource: " << this->NormalsSource << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "Splitting: " << this->Splitting << "\n";
  os << indent << "RegionArrayName: " << (this->RegionArrayName ? this->RegionArrayName : "(none)")
     << "\n";
  os << indent << "ClampIntensity: " << this->ClampIntensity << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "DrawInWindow: " << this->DrawInWindow << "\n";
  os << indent
     << "CompositeDataDisplayAttributes: " << (this->CompositeAttributes ? "set" : "(none)")
     << "\n";
  os << indent << "BumpMap: " << (this->BumpMap ? "set" : "(none)") << "\n";
  os << indent << "BumpScale: " << this->BumpScale << "\n";
  os << indent << "BumpArrayName: " << (this->BumpArrayName ? this->BumpArrayName : "(none)")
     << "\n";
  for (const auto& name : { std::make_pair("PointIdArrayName", this->PointIdArrayName),
         std::make_pair("CellIdArrayName", this->CellIdArrayName),
         std::make_pair("CompositeIdArrayName", this->CompositeIdArrayName),
         std::make_pair("ProcessIdArrayName", this->ProcessIdArrayName) })
  {
    os << indent << name.first << ": " << (name.second ? name.second : "(none)") << "\n";
  }
}
