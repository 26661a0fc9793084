// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPanoramaSceneBuilder.h"

#include "PanoramaGeometry.h"
#include "vtkPanoramaAppearance.h"

#include "UrbanLensMCOPCameraTable.h"

#include "vtkActor.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <unordered_map>

vtkStandardNewMacro(vtkPanoramaSceneBuilder);

namespace
{
// Surface numbers travel as floats (a vertex attribute, a float target):
// exact below 2^24, and past that they repeat (two surfaces 16.7 million
// apart could then share one).
float NextSurface(long long& count)
{
  return static_cast<float>(count++ % (1LL << 24));
}
}

using urbanlens::Camera;
using urbanlens::Cross;
using urbanlens::Dot;
using urbanlens::Triangle;
using urbanlens::Vec3;
using urbanlens::Vertex;

struct vtkPanoramaSceneBuilder::Internals
{
  std::vector<Camera> Cameras;
  std::vector<float> CameraTexels;
  std::vector<Vertex> Vertices;
};

namespace
{
vtkPolyData* InputOf(vtkProp* prop, vtkActor** actorOut = nullptr)
{
  vtkActor* actor = vtkActor::SafeDownCast(prop);
  auto* mapper = actor ? vtkPolyDataMapper::SafeDownCast(actor->GetMapper()) : nullptr;
  if (actorOut)
    *actorOut = actor;
  return mapper ? mapper->GetInput() : nullptr;
}

// The rig's cameras, and their view-projections packed for the shader.
// `neighbourTolerance` < 0: no neighbour rule (every building's triangles
// from the camera's near plane on).
bool ReadCameras(vtkTable* rig, int width, int height, double neighbourTolerance,
  std::vector<Camera>& cameras, std::vector<float>& texels, std::string& error)
{
  std::vector<UrbanLensMCOPCameraTable::Camera> table;
  if (!UrbanLensMCOPCameraTable::Read(rig, table, error))
    return false;
  // A merged camera's façades stand behind its line by up to the tolerance.
  vtkDataArray* generalize = rig->GetFieldData()->GetArray("GeneralizeTolerance");
  const double slack =
    generalize && generalize->GetNumberOfTuples() > 0 ? std::max(0.0, generalize->GetTuple1(0)) : 0;
  constexpr int texelsPerCamera = vtkPanoramaSceneBuilder::CameraTexels;
  const vtkIdType numCameras = static_cast<vtkIdType>(table.size());
  cameras.resize(numCameras);
  texels.assign(static_cast<std::size_t>(numCameras) * texelsPerCamera * 4, 0.0f);
  for (vtkIdType c = 0; c < numCameras; ++c)
  {
    const UrbanLensMCOPCameraTable::Camera& row = table[c];
    Camera& cam = cameras[c];
    std::copy(row.Position, row.Position + 3, cam.Pos.begin());
    std::copy(row.Direction, row.Direction + 3, cam.Dir.begin());
    std::copy(row.ViewUp, row.ViewUp + 3, cam.Up.begin());
    cam.Right = Cross(cam.Dir, cam.Up);
    cam.HalfW = 0.5 * row.WindowWidth;
    cam.HalfH = 0.5 * row.WindowHeight;
    cam.Near = row.ClipNear;
    cam.Far = row.ClipFar;
    cam.X0 = row.ViewportX0;
    cam.X1 = row.ViewportX1;
    cam.Y0 = row.ViewportY0;
    cam.Y1 = row.ViewportY1;
    if (neighbourTolerance >= 0)
    {
      // The façade plane's depth: the focal point lies on it.
      const Vec3 focal = { row.FocalPoint[0] - cam.Pos[0], row.FocalPoint[1] - cam.Pos[1],
        row.FocalPoint[2] - cam.Pos[2] };
      cam.Building = row.BuildingIndex;
      cam.NeighbourNear =
        Dot(focal, cam.Dir) + neighbourTolerance + (row.FacadeCount > 1 ? slack : 0.0);
    }
    float* t = &texels[static_cast<std::size_t>(c) * texelsPerCamera * 4];
    const double fn = cam.Far - cam.Near;
    for (int k = 0; k < 3; ++k)
    {
      t[k] = static_cast<float>(cam.Right[k] / cam.HalfW);
      t[4 + k] = static_cast<float>(cam.Up[k] / cam.HalfH);
      t[8 + k] = static_cast<float>(2.0 * cam.Dir[k] / fn);
    }
    t[3] = static_cast<float>(-Dot(cam.Right, cam.Pos) / cam.HalfW);
    t[7] = static_cast<float>(-Dot(cam.Up, cam.Pos) / cam.HalfH);
    t[11] = static_cast<float>(-2.0 * Dot(cam.Dir, cam.Pos) / fn - (cam.Far + cam.Near) / fn);
    t[12] = static_cast<float>(2.0 * cam.X0 / width - 1.0);
    t[13] = static_cast<float>(2.0 * cam.X1 / width - 1.0);
    t[14] = static_cast<float>(cam.Near);
    t[15] = static_cast<float>(cam.Far);
    t[16] = static_cast<float>(2.0 * cam.Y0 / height - 1.0);
    t[17] = static_cast<float>(2.0 * cam.Y1 / height - 1.0);
  }
  return true;
}
}

vtkPanoramaSceneBuilder::vtkPanoramaSceneBuilder()
  : Appearance(vtkPanoramaAppearance::New())
  , Internal(new Internals)
{}

vtkPanoramaSceneBuilder::~vtkPanoramaSceneBuilder()
{
  this->Appearance->Delete();
}

void vtkPanoramaSceneBuilder::SetThematicArray(const std::string& name)
{
  if (name != this->ThematicArray)
  {
    this->ThematicArray = name;
    this->Modified();
  }
}

const std::vector<Vertex>& vtkPanoramaSceneBuilder::GetVertices() const
{
  return this->Internal->Vertices;
}

std::size_t vtkPanoramaSceneBuilder::GetNumberOfVertices() const
{
  return this->Internal->Vertices.size();
}

const std::vector<float>& vtkPanoramaSceneBuilder::GetCameraTexels() const
{
  return this->Internal->CameraTexels;
}

int vtkPanoramaSceneBuilder::GetNumberOfCameras() const
{
  return static_cast<int>(this->Internal->Cameras.size());
}

vtkPanoramaSceneBuilder::InputStamp vtkPanoramaSceneBuilder::GetInputStamp(
  vtkTable* rig, vtkProp** props, int count) const
{
  InputStamp stamp;
  stamp.emplace_back(rig, rig ? rig->GetMTime() : 0);
  // The neighbour rule as a value (its tolerance to the micrometre): the
  // pass sets the culling mode itself, so the builder's own time would
  // change at every upload.
  stamp.emplace_back(this,
    static_cast<vtkMTimeType>(std::llround(this->NeighbourTolerance * 1e6)) * 2 +
      (this->NeighboursBehindFacade ? 1 : 0));
  for (int i = 0; i < count; ++i)
  {
    vtkActor* actor;
    vtkPolyData* pd = InputOf(props[i], &actor);
    if (pd)
    {
      stamp.emplace_back(actor, actor->GetMTime());
      stamp.emplace_back(pd, pd->GetMTime());
    }
  }
  return stamp;
}

bool vtkPanoramaSceneBuilder::Build(vtkTable* rig, vtkProp** props, int count)
{
  Internals& in = *this->Internal;
  this->Warnings.clear();
  this->ThematicArrayMissing = false;
  this->BuiltProps = 0;
  int width, height;
  if (!UrbanLensMCOPCameraTable::GetPanoramaSize(rig, width, height))
  {
    this->ErrorMessage = "the camera table has no PanoramaSize";
    return false;
  }
  if (!ReadCameras(rig, width, height,
        this->NeighboursBehindFacade ? this->NeighbourTolerance : -1.0, in.Cameras, in.CameraTexels,
        this->ErrorMessage))
    return false;

  std::vector<Triangle> tris;
  this->Appearance->ClearPhotos();
  long long surfaces = 0;
  std::unordered_map<long long, float> polygonNumber;
  for (int i = 0; i < count; ++i)
  {
    vtkActor* actor;
    vtkPolyData* pd = InputOf(props[i], &actor);
    if (!actor || !actor->GetVisibility())
      continue;
    if (!pd || !pd->GetPolys() || !pd->GetPoints())
      continue;
    ++this->BuiltProps;
    vtkMatrix4x4* m = actor->GetMatrix();
    const bool identity = m->IsIdentity();
    auto* types = vtkUnsignedCharArray::SafeDownCast(pd->GetCellData()->GetArray("SurfaceType"));
    vtkUnsignedCharArray* materials = this->Appearance->GetMaterials(pd);
    auto* normals = vtkDataArray::SafeDownCast(pd->GetCellData()->GetArray("Normal"));
    // The triangulator's PolygonIndex ties triangles to their polygon.
    vtkDataArray* polygonIndex = pd->GetCellData()->GetArray("PolygonIndex");
    // Whose surface it is: a camera sees its own building's first (Camera::NearFor).
    vtkDataArray* buildingIndex = pd->GetCellData()->GetArray("BuildingIndex");
    // Thematic surfaces, numbered across actors for the stylization's
    // surface edges (coplanar surfaces that meet: a window flush with its
    // wall). Without the reader's SurfaceId each polygon is one.
    auto* surfaceIds =
      vtkStringArray::SafeDownCast(pd->GetCellData()->GetAbstractArray("SurfaceId"));
    std::unordered_map<std::string, float> surfaceNumber;
    const long long polygonBase = static_cast<long long>(i) << 40; // actor i
    // Thematic values from a named point or cell array (first component).
    vtkDataArray* pointValues = nullptr;
    vtkDataArray* cellValues = nullptr;
    if (!this->ThematicArray.empty())
    {
      pointValues = pd->GetPointData()->GetArray(this->ThematicArray.c_str());
      if (!pointValues)
        cellValues = pd->GetCellData()->GetArray(this->ThematicArray.c_str());
      if (!pointValues && !cellValues)
        this->ThematicArrayMissing = true;
    }
    // A missing image is a warning and its surfaces keep their plain colour.
    auto* textureIndex = vtkIntArray::SafeDownCast(pd->GetCellData()->GetArray("TextureIndex"));
    vtkDataArray* tcoords = pd->GetPointData()->GetTCoords();
    const std::vector<int> layerOf = this->Appearance->AddPhotos(pd);
    const auto missing = std::count(layerOf.begin(), layerOf.end(), -1);
    if (missing)
    {
      auto* files =
        vtkStringArray::SafeDownCast(pd->GetFieldData()->GetAbstractArray("TextureFiles"));
      const auto first = std::find(layerOf.begin(), layerOf.end(), -1) - layerOf.begin();
      // The reader's own reason names the file and what is wrong with it.
      const std::string& why = this->Appearance->GetFirstMissingPhoto();
      this->Warnings.push_back(std::to_string(missing) + " of " + std::to_string(layerOf.size()) +
        " texture images could not be read (e.g. " + (why.empty() ? files->GetValue(first) : why) +
        "); those surfaces keep their plain colour");
    }
    unsigned char actorColor[4] = { 255, 255, 255, 255 };
    double rgb[3];
    actor->GetProperty()->GetDiffuseColor(rgb);
    for (int k = 0; k < 3; ++k)
      actorColor[k] = static_cast<unsigned char>(std::lround(255.0 * rgb[k]));
    const vtkIdType offset = pd->GetNumberOfVerts() + pd->GetNumberOfLines();
    vtkIdType cellId = offset;
    auto iter = vtk::TakeSmartPointer(pd->GetPolys()->NewIterator());
    for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell(), ++cellId)
    {
      vtkIdType n;
      const vtkIdType* ids;
      iter->GetCurrentCell(n, ids);
      if (n < 3)
        continue;
      const vtkIdType poly = cellId - offset;
      std::vector<Vec3> p(n);
      for (vtkIdType k = 0; k < n; ++k)
      {
        pd->GetPoint(ids[k], p[k].data());
        if (!identity)
        {
          double h[4] = { p[k][0], p[k][1], p[k][2], 1.0 };
          m->MultiplyPoint(h, h);
          p[k] = { h[0] / h[3], h[1] / h[3], h[2] / h[3] };
        }
      }
      Vec3 nrm = { 0, 0, 0 };
      if (normals && identity)
      {
        normals->GetTuple(poly, nrm.data());
      }
      else
      {
        const Vec3 a = { p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2] };
        const Vec3 b = { p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2] };
        nrm = Cross(a, b);
        const double l = std::sqrt(Dot(nrm, nrm));
        if (l > 0)
          nrm = { nrm[0] / l, nrm[1] / l, nrm[2] / l };
      }
      Triangle t;
      t.Building = buildingIndex ? static_cast<int>(buildingIndex->GetTuple1(poly)) : -1;
      t.Polygon =
        polygonBase + (polygonIndex ? static_cast<long long>(polygonIndex->GetTuple1(poly)) : poly);
      if (surfaceIds && poly < surfaceIds->GetNumberOfValues())
      {
        const auto found = surfaceNumber.emplace(surfaceIds->GetValue(poly), 0.0f);
        if (found.second)
          found.first->second = NextSurface(surfaces);
        t.Surface = found.first->second;
      }
      else
      {
        const auto found = polygonNumber.emplace(t.Polygon, 0.0f);
        if (found.second)
          found.first->second = NextSurface(surfaces);
        t.Surface = found.first->second;
      }
      vtkPanoramaAppearance::GetCellColor(materials, types, actorColor, poly, t.C);
      for (int k = 0; k < 3; ++k)
        t.N[k] = static_cast<float>(nrm[k]);
      t.Layer = -1;
      const int tex = textureIndex ? textureIndex->GetValue(poly) : -1;
      if (tex >= 0 && tex < static_cast<int>(layerOf.size()) && layerOf[tex] >= 0)
        t.Layer = static_cast<float>(layerOf[tex]);
      // Fan: the reader's polygons come triangulated (vtkCityGMLTriangulator);
      // other convex polygons are fine too.
      for (vtkIdType k = 1; k + 1 < n; ++k)
      {
        for (int c = 0; c < 3; ++c)
        {
          t.P[0][c] = static_cast<float>(p[0][c]);
          t.P[1][c] = static_cast<float>(p[k][c]);
          t.P[2][c] = static_cast<float>(p[k + 1][c]);
        }
        const vtkIdType corner[3] = { ids[0], ids[k], ids[k + 1] };
        for (int c = 0; c < 3; ++c)
          t.Value[c] = pointValues ? static_cast<float>(pointValues->GetComponent(corner[c], 0))
            : cellValues           ? static_cast<float>(cellValues->GetComponent(poly, 0))
                                   : std::numeric_limits<float>::quiet_NaN();
        if (t.Layer >= 0)
        {
          for (int c = 0; c < 3; ++c)
          {
            t.UV[c][0] = static_cast<float>(tcoords->GetComponent(corner[c], 0));
            t.UV[c][1] = static_cast<float>(tcoords->GetComponent(corner[c], 1));
          }
        }
        else
        {
          std::fill(&t.UV[0][0], &t.UV[0][0] + 6, 0.0f);
        }
        tris.push_back(t);
      }
    }
  }

  // Each camera gets the pieces of the triangles it can see.
  const urbanlens::Culling culling = this->Culling == NoCulling ? urbanlens::Culling::None
    : this->Culling == ClipCulling                              ? urbanlens::Culling::Clip
                                                                : urbanlens::Culling::Hidden;
  in.Vertices = urbanlens::AssignToCameras(
    tris, in.Cameras, height, culling, this->SpatialIndex, this->RowSpans);
  return true;
}

void vtkPanoramaSceneBuilder::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  static const char* names[] = { "None", "Clip", "Hidden" };
  os << indent << "Culling: " << names[this->Culling] << "\n";
  os << indent << "SpatialIndex: " << (this->SpatialIndex ? "On" : "Off") << "\n";
  os << indent << "RowSpans: " << (this->RowSpans ? "On" : "Off") << "\n";
  os << indent << "ThematicArray: " << this->ThematicArray << "\n";
  os << indent << "NeighboursBehindFacade: " << (this->NeighboursBehindFacade ? "On" : "Off")
     << "\n";
  os << indent << "NeighbourTolerance: " << this->NeighbourTolerance << " m\n";
  os << indent << "Appearance:\n";
  this->Appearance->PrintSelf(os, indent.GetNextIndent());
  os << indent << "Cameras: " << this->Internal->Cameras.size() << "\n";
  os << indent << "Vertices: " << this->Internal->Vertices.size() << "\n";
  os << indent << "BuiltProps: " << this->BuiltProps << "\n";
  os << indent << "ThematicArrayMissing: " << (this->ThematicArrayMissing ? "yes" : "no") << "\n";
}
