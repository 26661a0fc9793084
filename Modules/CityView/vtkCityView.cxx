// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCityView.h"

#include "FocusZones.h"

#include "vtkBuildingLevelOfDetail.h"
#include "vtkBuildingStyleGeometry.h"
#include "vtkCreaseLines.h"
#include "vtkFocusStyleWeights.h"
#include "vtkMultiStylePass.h"

#include "vtkActor.h"
#include "vtkAlgorithmOutput.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkLightKit.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataAlgorithm.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkStringArray.h"
#include "vtkTexture.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUrbanLensImageReader.h"
#include "vtkUrbanLensPalette.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <vector>

vtkStandardNewMacro(vtkCityView);

namespace
{
// Surface colours by type (the one palette, the panorama's), and the X3D
// material where the file has one.
class SurfaceColors : public vtkPolyDataAlgorithm
{
public:
  static SurfaceColors* New();
  vtkTypeMacro(SurfaceColors, vtkPolyDataAlgorithm);

protected:
  int RequestData(vtkInformation*, vtkInformationVector** in, vtkInformationVector* out) override
  {
    vtkPolyData* input = vtkPolyData::GetData(in[0]);
    vtkPolyData* output = vtkPolyData::GetData(out);
    output->ShallowCopy(input);
    vtkDataArray* types = input->GetCellData()->GetArray("SurfaceType");
    auto* material =
      vtkUnsignedCharArray::SafeDownCast(input->GetCellData()->GetArray("MaterialColor"));
    vtkNew<vtkUnsignedCharArray> colors;
    colors->SetName("StyleColor");
    colors->SetNumberOfComponents(3);
    colors->SetNumberOfTuples(input->GetNumberOfCells());
    for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
    {
      if (material && material->GetNumberOfComponents() == 4 &&
        material->GetTypedComponent(c, 3) > 0)
      {
        for (int k = 0; k < 3; ++k)
          colors->SetTypedComponent(c, k, material->GetTypedComponent(c, k));
        continue;
      }
      unsigned char rgb[3];
      vtkUrbanLensPalette::GetSurfaceColor(
        types ? static_cast<int>(types->GetComponent(c, 0)) : 0, rgb);
      for (int k = 0; k < 3; ++k)
        colors->SetTypedComponent(c, k, rgb[k]);
    }
    output->GetCellData()->AddArray(colors);
    return 1;
  }
};
vtkStandardNewMacro(SurfaceColors);

// The listed cells with their points, point data and cell data.
void CopySomeCells(vtkPolyData* input, vtkIdList* cells, vtkPolyData* output)
{
  vtkNew<vtkPoints> points;
  points->SetDataType(input->GetPoints() ? input->GetPoints()->GetDataType() : VTK_FLOAT);
  output->SetPoints(points);
  output->AllocateCopy(input);
  // CopyCells expects the attribute arrays allocated; it keeps which array
  // is the texture coordinates.
  output->GetPointData()->CopyAllocate(input->GetPointData());
  output->GetCellData()->CopyAllocate(input->GetCellData());
  output->CopyCells(input, cells);
}

// Cells whose photo texture is shown by a photo actor are left out here.
class WithoutPhotoCells : public vtkPolyDataAlgorithm
{
public:
  static WithoutPhotoCells* New();
  vtkTypeMacro(WithoutPhotoCells, vtkPolyDataAlgorithm);
  std::set<int> Shown; // texture indices with an actor
  void SetShown(const std::set<int>& shown)
  {
    if (shown != this->Shown)
    {
      this->Shown = shown;
      this->Modified();
    }
  }

protected:
  int RequestData(vtkInformation*, vtkInformationVector** in, vtkInformationVector* out) override
  {
    vtkPolyData* input = vtkPolyData::GetData(in[0]);
    vtkPolyData* output = vtkPolyData::GetData(out);
    auto* texture = vtkIntArray::SafeDownCast(input->GetCellData()->GetArray("TextureIndex"));
    if (this->Shown.empty() || !texture)
    {
      output->ShallowCopy(input);
      return 1;
    }
    vtkNew<vtkIdList> keep;
    for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
      if (!this->Shown.count(texture->GetValue(c)))
        keep->InsertNextId(c);
    output->GetFieldData()->PassData(input->GetFieldData());
    CopySomeCells(input, keep, output);
    return 1;
  }
};
vtkStandardNewMacro(WithoutPhotoCells);
}

struct vtkCityView::Internals
{
  vtkNew<vtkBuildingStyleGeometry> Geometry;
  vtkNew<vtkBuildingLevelOfDetail> Detail;
  vtkSmartPointer<vtkAlgorithmOutput> Triangles;
  bool ImportanceLOD = false;
  // Off, the drawn and lined city is the input itself: nothing in the
  // pipeline depends on the focus, so a focus change uploads no geometry.
  void Connect()
  {
    vtkAlgorithmOutput* drawn = this->ImportanceLOD && this->Triangles
      ? this->Detail->GetOutputPort()
      : this->Triangles.Get();
    this->Lines->SetInputConnection(drawn);
    // Lines in the surfaces: the surfaces drawn are the crease filter's
    // triangles with their own corners and edge marks.
    const bool surfaces = this->Pass->GetCreaseLineMode() == vtkMultiStylePass::LinesInSurfaces;
    this->Lines->SetGenerateSurfaceEdges(surfaces);
    // The joined line cells are drawn only as line primitives; in the
    // surfaces they would be a second copy of every crease (counted still).
    this->Lines->SetGenerateLines(!surfaces);
    this->Geometry->SetInputConnection(surfaces ? this->Lines->GetOutputPort(1) : drawn);
  }
  vtkNew<SurfaceColors> Colors;
  vtkNew<WithoutPhotoCells> Untextured;
  vtkNew<vtkCreaseLines> Lines;
  vtkNew<vtkFocusStyleWeights> Weights;
  vtkNew<vtkMultiStylePass> Pass;
  vtkNew<vtkPolyDataMapper> BuildingMapper;
  vtkNew<vtkPolyDataMapper> LineMapper;
  vtkNew<vtkActor> Buildings;
  vtkNew<vtkActor> LineActor;
  vtkNew<vtkPolyDataMapper> GroundMapper;
  vtkNew<vtkActor> Ground;
  vtkMTimeType GroundBuilt = 0;
  std::vector<vtkSmartPointer<vtkActor>> Photos;
  int MaximumTextures = 64;
  vtkRenderer* PhotoRenderer = nullptr;
  void BuildGround()
  {
    this->Geometry->Update();
    vtkPolyData* city = this->Geometry->GetOutput();
    if (this->GroundBuilt == city->GetMTime())
      return;
    this->GroundBuilt = city->GetMTime();
    double b[6];
    city->GetBounds(b);
    const double margin = 0.25 * std::max(b[1] - b[0], b[3] - b[2]);
    vtkNew<vtkPlaneSource> plane;
    plane->SetOrigin(b[0] - margin, b[2] - margin, b[4] - 0.05);
    plane->SetPoint1(b[1] + margin, b[2] - margin, b[4] - 0.05);
    plane->SetPoint2(b[0] - margin, b[3] + margin, b[4] - 0.05);
    plane->SetResolution(160, 160);
    plane->Update();
    auto ground = vtkSmartPointer<vtkPolyData>::New();
    ground->ShallowCopy(plane->GetOutput());
    // No building of its own: -2 - k names the building k whose footprint
    // box is nearest, which the rank metric ranks the ground by
    // (vtkMultiStyleWeightsVS.glsl; the CPU twin is FindNearestBuilding).
    std::vector<std::array<double, 4>> boxes;
    std::vector<int> boxBuilding;
    {
      auto* building = vtkIntArray::SafeDownCast(city->GetCellData()->GetArray("BuildingIndex"));
      std::map<int, std::array<double, 4>> byBuilding;
      vtkNew<vtkIdList> pts;
      for (vtkIdType c = 0; building && c < city->GetNumberOfCells(); ++c)
      {
        const int bi = building->GetValue(c);
        if (bi < 0)
          continue;
        auto it = byBuilding
                    .emplace(bi,
                      std::array<double, 4>{
                        VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX })
                    .first;
        city->GetCellPoints(c, pts);
        for (vtkIdType k = 0; k < pts->GetNumberOfIds(); ++k)
        {
          double x[3];
          city->GetPoint(pts->GetId(k), x);
          auto& box = it->second;
          box = { std::min(box[0], x[0]), std::max(box[1], x[0]), std::min(box[2], x[1]),
            std::max(box[3], x[1]) };
        }
      }
      for (const auto& entry : byBuilding)
      {
        boxBuilding.push_back(entry.first);
        boxes.push_back(entry.second);
      }
    }
    urbanlens::FootprintRanking ranking(boxes);
    vtkNew<vtkFloatArray> none;
    none->SetName("StyleBuildingIndex");
    none->SetNumberOfTuples(ground->GetNumberOfPoints());
    for (vtkIdType p = 0; p < ground->GetNumberOfPoints(); ++p)
    {
      double x[3];
      ground->GetPoint(p, x);
      const int t = ranking.Nearest(x[0], x[1]);
      none->SetValue(p, t >= 0 ? -2.0f - static_cast<float>(boxBuilding[t]) : -1.0f);
    }
    ground->GetPointData()->AddArray(none);
    ground->GetPointData()->SetNormals(nullptr);
    this->GroundMapper->SetInputData(ground);
  }
};

vtkCityView::vtkCityView()
  : Internal(new Internals)
{
  Internals& in = *this->Internal;
  in.Colors->SetInputConnection(in.Geometry->GetOutputPort());
  in.Untextured->SetInputConnection(in.Colors->GetOutputPort());
  in.BuildingMapper->SetInputConnection(in.Untextured->GetOutputPort());
  in.BuildingMapper->SetScalarModeToUseCellFieldData();
  in.BuildingMapper->SelectColorArray("StyleColor");
  in.BuildingMapper->SetColorModeToDirectScalars();
  in.BuildingMapper->ScalarVisibilityOn();
  vtkMultiStylePass::PrepareMapper(in.BuildingMapper);
  in.Buildings->SetMapper(in.BuildingMapper);
  in.Buildings->GetProperty()->SetInterpolationToPhong();
  in.Buildings->GetProperty()->SetAmbient(0.15);
  in.Buildings->GetProperty()->SetDiffuse(0.8);
  in.Buildings->GetProperty()->SetSpecular(0.15);
  in.Buildings->GetProperty()->SetSpecularPower(20.0);

  in.LineMapper->SetInputConnection(in.Lines->GetOutputPort());
  in.LineMapper->ScalarVisibilityOff();
  vtkMultiStylePass::PrepareMapper(in.LineMapper);
  in.LineActor->SetMapper(in.LineMapper);
  in.LineActor->GetProperty()->LightingOff();
  in.LineActor->PickableOff();

  in.GroundMapper->ScalarVisibilityOff();
  vtkMultiStylePass::PrepareMapper(in.GroundMapper);
  in.Ground->SetMapper(in.GroundMapper);
  in.Ground->GetProperty()->SetColor(0.8, 0.8, 0.78);
  in.Ground->PickableOff();
  in.Ground->VisibilityOff();

  in.Weights->ComputePointWeightsOff();
  in.Pass->SetFocusWeights(in.Weights);
  in.Pass->SetLineProp(in.LineActor);
  this->SetCreaseLineMode(vtkMultiStylePass::LinesInSurfaces);
}

void vtkCityView::SetCreaseLineMode(int mode)
{
  Internals& in = *this->Internal;
  in.Pass->SetCreaseLineMode(mode);
  in.Connect();
  this->Modified();
}

int vtkCityView::GetCreaseLineMode()
{
  return this->Internal->Pass->GetCreaseLineMode();
}

vtkCityView::~vtkCityView()
{
  delete this->Internal;
}

void vtkCityView::SetInputConnection(vtkAlgorithmOutput* triangles)
{
  Internals& in = *this->Internal;
  in.Triangles = triangles;
  // The zones always come from the detailed city, never from what is drawn (no loop).
  in.Weights->SetInputConnection(triangles);
  in.Detail->SetInputConnection(0, triangles);
  in.Detail->SetZonesConnection(in.Weights->GetOutputPort());
  in.Connect();
  this->Modified();
}

void vtkCityView::SetCoarseInputConnection(vtkAlgorithmOutput* coarse)
{
  this->Internal->Detail->SetCoarseConnection(coarse);
  this->Modified();
}

void vtkCityView::SetImportanceLOD(bool on)
{
  Internals& in = *this->Internal;
  if (in.ImportanceLOD == on)
    return;
  in.ImportanceLOD = on;
  in.Connect();
  this->Modified();
}

bool vtkCityView::GetImportanceLOD() const
{
  return this->Internal->ImportanceLOD;
}

vtkBuildingLevelOfDetail* vtkCityView::GetLevelOfDetail()
{
  return this->Internal->Detail;
}

vtkFocusStyleWeights* vtkCityView::GetWeights()
{
  return this->Internal->Weights;
}
vtkCreaseLines* vtkCityView::GetCreaseLines()
{
  return this->Internal->Lines;
}
vtkBuildingStyleGeometry* vtkCityView::GetStyleGeometry()
{
  return this->Internal->Geometry;
}
vtkMultiStylePass* vtkCityView::GetPass()
{
  return this->Internal->Pass;
}
vtkActor* vtkCityView::GetBuildingActor()
{
  return this->Internal->Buildings;
}
vtkActor* vtkCityView::GetLineActor()
{
  return this->Internal->LineActor;
}

void vtkCityView::SetLinesVisible(bool visible)
{
  this->Internal->LineActor->SetVisibility(visible);
}

void vtkCityView::SetGroundVisible(bool visible)
{
  if (visible)
    this->Internal->BuildGround();
  this->Internal->Ground->SetVisibility(visible);
}

vtkActor* vtkCityView::GetGroundActor()
{
  return this->Internal->Ground;
}

void vtkCityView::SetMaximumTextures(int n)
{
  this->Internal->MaximumTextures = std::max(0, n);
  this->Modified();
}

int vtkCityView::GetMaximumTextures() const
{
  return this->Internal->MaximumTextures;
}

int vtkCityView::GetNumberOfPhotoActors() const
{
  return static_cast<int>(this->Internal->Photos.size());
}

vtkActor* vtkCityView::GetPhotoActor(int i)
{
  return i >= 0 && i < this->GetNumberOfPhotoActors() ? this->Internal->Photos[i].Get() : nullptr;
}

void vtkCityView::Install(vtkRenderer* renderer)
{
  Internals& in = *this->Internal;
  // Photo actors: one per readable image, its cells taken out of the coloured actor.
  for (auto& a : in.Photos)
    if (in.PhotoRenderer)
      in.PhotoRenderer->RemoveActor(a);
  in.Photos.clear();
  in.Colors->Update();
  vtkPolyData* colored = in.Colors->GetOutput();
  auto* texture = vtkIntArray::SafeDownCast(colored->GetCellData()->GetArray("TextureIndex"));
  auto* files =
    vtkStringArray::SafeDownCast(colored->GetFieldData()->GetAbstractArray("TextureFiles"));
  std::set<int> shown;
  if (texture && files && colored->GetPointData()->GetTCoords())
  {
    std::map<int, vtkSmartPointer<vtkIdList>> cells;
    for (vtkIdType c = 0; c < colored->GetNumberOfCells(); ++c)
    {
      const int t = texture->GetValue(c);
      if (t < 0 || t >= files->GetNumberOfValues())
        continue;
      auto& list = cells[t];
      if (!list)
        list = vtkSmartPointer<vtkIdList>::New();
      list->InsertNextId(c);
    }
    int skipped = 0;
    for (const auto& entry : cells)
    {
      if (static_cast<int>(in.Photos.size()) >= in.MaximumTextures)
      {
        ++skipped;
        continue;
      }
      vtkNew<vtkImageData> image;
      std::string error;
      if (!vtkUrbanLensImageReader::ReadImage(
            files->GetValue(entry.first), image, error, 16LL << 20))
      {
        vtkWarningMacro(<< error << "; its surfaces keep their colours");
        continue;
      }
      vtkNew<vtkPolyData> part;
      CopySomeCells(colored, entry.second, part);
      vtkNew<vtkTexture> tex;
      tex->SetInputData(image);
      tex->InterpolateOn();
      tex->RepeatOn();
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputData(part);
      mapper->ScalarVisibilityOff();
      vtkMultiStylePass::PrepareMapper(mapper);
      auto actor = vtkSmartPointer<vtkActor>::New();
      actor->SetMapper(mapper);
      actor->SetTexture(tex);
      actor->GetProperty()->DeepCopy(in.Buildings->GetProperty());
      actor->GetProperty()->SetColor(1.0, 1.0, 1.0);
      in.Photos.push_back(actor);
      shown.insert(entry.first);
    }
    if (skipped)
      vtkWarningMacro(<< skipped << " photo textures beyond the first " << in.MaximumTextures
                      << " are shown as surface colours");
  }
  in.Untextured->SetShown(shown);
  in.PhotoRenderer = renderer;
  for (auto& a : in.Photos)
    renderer->AddActor(a);
  renderer->AddActor(in.Ground);
  renderer->AddActor(in.Buildings);
  renderer->AddActor(in.LineActor);
  renderer->SetPass(in.Pass);
  // A key light from the upper left and fill lights: a headlight alone
  // shades every wall facing the viewer alike and flattens the city.
  renderer->RemoveAllLights();
  vtkNew<vtkLightKit> lights;
  lights->SetKeyLightIntensity(0.85);
  lights->AddLightsToRenderer(renderer);
}

void vtkCityView::Uninstall(vtkRenderer* renderer)
{
  Internals& in = *this->Internal;
  renderer->RemoveActor(in.Ground);
  for (auto& a : in.Photos)
    renderer->RemoveActor(a);
  renderer->RemoveActor(in.Buildings);
  renderer->RemoveActor(in.LineActor);
  if (renderer->GetPass() == in.Pass.Get())
    renderer->SetPass(nullptr);
  renderer->RemoveAllLights();
}

bool vtkCityView::FocusCamera(const std::string& id, vtkCamera* current, vtkCamera* result)
{
  Internals& in = *this->Internal;
  in.Geometry->Update();
  vtkPolyData* data = in.Geometry->GetOutput();
  auto* ids = vtkStringArray::SafeDownCast(data->GetFieldData()->GetAbstractArray("BuildingIds"));
  auto* building = vtkIntArray::SafeDownCast(data->GetCellData()->GetArray("BuildingIndex"));
  if (!ids || !building)
    return false;
  const vtkIdType b = ids->LookupValue(id);
  if (b < 0)
    return false;
  double box[6] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX,
    VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  for (vtkIdType c = 0; c < data->GetNumberOfCells(); ++c)
  {
    if (building->GetValue(c) != b)
      continue;
    double cb[6];
    data->GetCellBounds(c, cb);
    for (int k = 0; k < 3; ++k)
    {
      box[2 * k] = std::min(box[2 * k], cb[2 * k]);
      box[2 * k + 1] = std::max(box[2 * k + 1], cb[2 * k + 1]);
    }
  }
  if (box[0] > box[1])
    return false;
  const double centre[3] = { 0.5 * (box[0] + box[1]), 0.5 * (box[2] + box[3]),
    0.5 * (box[4] + box[5]) };
  const double radius = 0.5 *
    std::sqrt((box[1] - box[0]) * (box[1] - box[0]) + (box[3] - box[2]) * (box[3] - box[2]) +
      (box[5] - box[4]) * (box[5] - box[4]));
  double direction[3];
  current->GetDirectionOfProjection(direction);
  // The box's bounding sphere fills about half of the view angle.
  const double halfAngle = vtkMath::RadiansFromDegrees(current->GetViewAngle()) / 2.0;
  const double distance = std::max(radius, 1.0) / std::sin(halfAngle) * 2.2;
  result->DeepCopy(current);
  result->SetFocalPoint(centre);
  result->SetPosition(centre[0] - distance * direction[0], centre[1] - distance * direction[1],
    centre[2] - distance * direction[2]);
  if (current->GetParallelProjection())
    result->SetParallelScale(std::max(radius, 1.0) * 1.5);
  return true;
}

void vtkCityView::LookAt(vtkRenderer* renderer, const double target[3], double azimuth,
  double elevation, double distance, double fitRadius)
{
  Internals& in = *this->Internal;
  in.Geometry->Update();
  double b[6];
  in.Geometry->GetOutput()->GetBounds(b);
  const double a = vtkMath::RadiansFromDegrees(azimuth), e = vtkMath::RadiansFromDegrees(elevation);
  // Unit vector from the target towards the camera.
  const double towards[3] = { std::sin(a) * std::cos(e), std::cos(a) * std::cos(e), std::sin(e) };
  vtkCamera* camera = renderer->GetActiveCamera();
  if (distance <= 0.0)
  {
    // Far enough that the bounding sphere of the city fits the view angle.
    double radius = 0.0;
    for (int i = 0; i < 8; ++i)
    {
      const double corner[3] = { b[i & 1], b[2 + ((i >> 1) & 1)], b[4 + ((i >> 2) & 1)] };
      radius = std::max(radius, std::sqrt(vtkMath::Distance2BetweenPoints(corner, target)));
    }
    if (fitRadius > 0.0)
      radius = std::min(radius, fitRadius);
    distance =
      std::max(radius, 1.0) / std::sin(vtkMath::RadiansFromDegrees(camera->GetViewAngle()) / 2.0);
    if (camera->GetParallelProjection())
      camera->SetParallelScale(radius);
  }
  camera->SetFocalPoint(target);
  camera->SetPosition(target[0] + distance * towards[0], target[1] + distance * towards[1],
    target[2] + distance * towards[2]);
  camera->SetViewUp(0.0, 0.0, 1.0);
  if (std::abs(elevation) > 89.9)
    camera->SetViewUp(-std::sin(a), -std::cos(a), 0.0);
  camera->OrthogonalizeViewUp();
  renderer->ResetCameraClippingRange();
}

void vtkCityView::FrameZone(
  vtkRenderer* renderer, const double centre[3], double radius, double azimuth, double elevation)
{
  Internals& in = *this->Internal;
  in.Geometry->Update();
  double b[6];
  in.Geometry->GetOutput()->GetBounds(b);
  const double a = vtkMath::RadiansFromDegrees(azimuth), e = vtkMath::RadiansFromDegrees(elevation);
  double towards[3] = { std::sin(a) * std::cos(e), std::cos(a) * std::cos(e), std::sin(e) };
  double up[3] = { 0.0, 0.0, 1.0 };
  if (std::abs(elevation) > 89.9)
    up[0] = -std::sin(a), up[1] = -std::cos(a), up[2] = 0.0;
  // The view's axes: right = up x towards, then up orthogonal to both.
  double right[3];
  vtkMath::Cross(up, towards, right);
  vtkMath::Normalize(right);
  vtkMath::Cross(towards, right, up);
  vtkCamera* camera = renderer->GetActiveCamera();
  const int* size = renderer->GetSize();
  const double aspect = size[1] > 0 ? static_cast<double>(size[0]) / size[1] : 1.0;
  const double tanV = std::tan(vtkMath::RadiansFromDegrees(camera->GetViewAngle()) / 2.0);
  const double tanH = tanV * aspect;
  // Beyond the city there is nothing to see: a zone larger than the city
  // around the centre frames the city (a single house is not a dot).
  double cityRadius = 0.0;
  for (int i = 0; i < 4; ++i)
    cityRadius =
      std::max(cityRadius, std::hypot(b[i & 1] - centre[0], b[2 + ((i >> 1) & 1)] - centre[1]));
  radius = std::max(std::min(radius, cityRadius), 1.0);
  // Every sample of the cylinder inside the frustum: a point at (x, y) in
  // the view plane and depth p.towards in front of the centre needs the
  // camera at least |x|/tan + p.towards away.
  double distance = 0.0, halfHeight = 0.0;
  const double zs[2] = { std::min(b[4], centre[2]) - centre[2],
    std::max(b[5], centre[2]) - centre[2] };
  for (int k = 0; k < 128; ++k)
    for (double dz : zs)
    {
      const double t = 2.0 * vtkMath::Pi() * k / 128;
      const double p[3] = { radius * std::cos(t), radius * std::sin(t), dz };
      const double x = vtkMath::Dot(p, right), y = vtkMath::Dot(p, up),
                   depth = vtkMath::Dot(p, towards);
      distance = std::max({ distance, depth + std::abs(x) / tanH, depth + std::abs(y) / tanV });
      halfHeight = std::max({ halfHeight, std::abs(y), std::abs(x) / aspect });
    }
  if (camera->GetParallelProjection())
    camera->SetParallelScale(halfHeight);
  camera->SetFocalPoint(centre);
  camera->SetPosition(centre[0] + distance * towards[0], centre[1] + distance * towards[1],
    centre[2] + distance * towards[2]);
  camera->SetViewUp(up);
  camera->OrthogonalizeViewUp();
  renderer->ResetCameraClippingRange();
}

void vtkCityView::ZoneCamera(vtkRenderer* renderer, const double centre[3], double radius,
  double azimuth, double elevation, vtkCamera* result)
{
  vtkNew<vtkCamera> saved;
  saved->DeepCopy(renderer->GetActiveCamera());
  this->FrameZone(renderer, centre, radius, azimuth, elevation);
  result->DeepCopy(renderer->GetActiveCamera());
  renderer->GetActiveCamera()->DeepCopy(saved);
  renderer->ResetCameraClippingRange();
}

double vtkCityView::CompassAzimuth(vtkCamera* camera)
{
  double eye[3], focal[3];
  camera->GetPosition(eye);
  camera->GetFocalPoint(focal);
  // Clockwise from north, of the eye as seen from the focal point.
  return vtkMath::DegreesFromRadians(std::atan2(eye[0] - focal[0], eye[1] - focal[1]));
}

void vtkCityView::InterpolateCamera(vtkCamera* from, vtkCamera* to, double t, vtkCamera* result)
{
  t = std::min(1.0, std::max(0.0, t));
  const double s = t * t * (3.0 - 2.0 * t);
  double p0[3], p1[3], f0[3], f1[3], u0[3], u1[3], p[3], f[3], u[3];
  from->GetPosition(p0);
  to->GetPosition(p1);
  from->GetFocalPoint(f0);
  to->GetFocalPoint(f1);
  from->GetViewUp(u0);
  to->GetViewUp(u1);
  for (int k = 0; k < 3; ++k)
  {
    p[k] = p0[k] + s * (p1[k] - p0[k]);
    f[k] = f0[k] + s * (f1[k] - f0[k]);
    u[k] = u0[k] + s * (u1[k] - u0[k]);
  }
  result->SetPosition(p);
  result->SetFocalPoint(f);
  result->SetViewUp(u);
  result->SetParallelScale(
    from->GetParallelScale() + s * (to->GetParallelScale() - from->GetParallelScale()));
  result->OrthogonalizeViewUp();
}

void vtkCityView::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  Internals& in = *this->Internal;
  os << indent << "Weights:\n";
  in.Weights->PrintSelf(os, indent.GetNextIndent());
  os << indent << "CreaseLines:\n";
  in.Lines->PrintSelf(os, indent.GetNextIndent());
  os << indent << "Pass:\n";
  in.Pass->PrintSelf(os, indent.GetNextIndent());
  os << indent << "LinesVisible: " << in.LineActor->GetVisibility() << "\n";
  os << indent << "ImportanceLOD: " << (in.ImportanceLOD ? "on" : "off") << "\n";
  os << indent << "LevelOfDetail:\n";
  in.Detail->PrintSelf(os, indent.GetNextIndent());
}
