// SPDX-License-Identifier: BSD-3-Clause
#include "UrbanLensCityOutput.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUrbanLensCRS.h"

#include <algorithm>
#include <cmath>

namespace
{
using urbanlens_io::BuildingAttribute;
using urbanlens_io::ParsedCity;
using urbanlens_io::Polygon;
using urbanlens_io::Ring;
using urbanlens_io::TextureTarget;

// One cell per ring with its cell arrays, points, texture coordinates.
// buildingMap: output BuildingIndex of each file building (-1: not output).
void WriteCells(const ParsedCity& city, const std::string& file, bool idArrays, vtkPolyData* output,
  std::vector<std::string>& errors, std::vector<int>& buildingMap, vtkStringArray* buildingIds)
{
  const std::vector<Polygon>& polys = city.Polygons;
  vtkIdType numRings = 0, numPoints = 0;
  for (const Polygon& p : polys)
  {
    for (const Ring& r : p.Rings)
    {
      numRings += r.Coords.empty() ? 0 : 1;
      numPoints += static_cast<vtkIdType>(r.Coords.size() / 3);
    }
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(numPoints);
  vtkNew<vtkCellArray> cells;
  cells->AllocateExact(numRings, numPoints);

  auto makeString = [&](const char* name) -> vtkStringArray* {
    if (!idArrays)
      return nullptr;
    vtkNew<vtkStringArray> a;
    a->SetName(name);
    a->SetNumberOfValues(numRings);
    output->GetCellData()->AddArray(a);
    return a.GetPointer();
  };
  vtkNew<vtkUnsignedCharArray> surfaceType;
  surfaceType->SetName("SurfaceType");
  surfaceType->SetNumberOfValues(numRings);
  vtkNew<vtkIntArray> buildingIndex;
  buildingIndex->SetName("BuildingIndex");
  buildingIndex->SetNumberOfValues(numRings);
  vtkNew<vtkIdTypeArray> polygonIndex;
  polygonIndex->SetName("PolygonIndex");
  polygonIndex->SetNumberOfValues(numRings);
  vtkNew<vtkIntArray> ringIndex;
  ringIndex->SetName("RingIndex");
  ringIndex->SetNumberOfValues(numRings);
  vtkNew<vtkUnsignedCharArray> lod;
  lod->SetName("LOD");
  lod->SetNumberOfValues(numRings);
  vtkNew<vtkIntArray> textureIndex;
  textureIndex->SetName("TextureIndex");
  textureIndex->SetNumberOfValues(numRings);
  vtkStringArray* surfaceId = makeString("SurfaceId");
  vtkStringArray* surfaceGmlId = makeString("SurfaceGmlId");
  vtkNew<vtkUnsignedCharArray> derived;
  derived->SetName("SurfaceDerived");
  derived->SetNumberOfValues(numRings);
  vtkStringArray* polygonId = makeString("PolygonId");
  vtkStringArray* buildingId = makeString("BuildingId");
  vtkStringArray* partId = makeString("BuildingPartId");
  vtkNew<vtkUnsignedCharArray> materialColor;
  materialColor->SetName("MaterialColor"); // RGBA; alpha 0 where no X3DMaterial applies
  materialColor->SetNumberOfComponents(4);
  materialColor->SetNumberOfTuples(numRings);
  bool anyMaterial = false;
  vtkNew<vtkFloatArray> tcoords;
  tcoords->SetName("TCoords");
  tcoords->SetNumberOfComponents(2);
  // Allocated at the first textured ring: most city files have none, and at
  // 100 000 buildings the zeros were 29 MB at the reader's peak.
  bool anyTexture = false;

  // Output building indices follow the file order of the buildings kept.
  buildingMap.assign(city.BuildingIds.size(), -1);
  buildingIds->SetName("BuildingIds");
  for (const Polygon& p : polys)
  {
    if (buildingMap[p.Building] < 0)
    {
      buildingMap[p.Building] =
        static_cast<int>(buildingIds->InsertNextValue(city.BuildingIds[p.Building]));
    }
  }

  vtkIdType pointId = 0, cellId = 0;
  std::vector<vtkIdType> ids;
  for (std::size_t pi = 0; pi < polys.size(); ++pi)
  {
    const Polygon& p = polys[pi];
    for (std::size_t ri = 0; ri < p.Rings.size(); ++ri)
    {
      const Ring& r = p.Rings[ri];
      if (r.Coords.empty())
      {
        continue;
      }
      const std::size_t n = r.Coords.size() / 3;
      ids.resize(n);
      for (std::size_t i = 0; i < n; ++i)
      {
        points->SetPoint(pointId, &r.Coords[3 * i]);
        ids[i] = pointId++;
      }
      int tex = -1;
      // (No look-up, no hash of the id, in a file without textures.)
      auto texIt = r.Id.empty() || city.RingTextures.empty() ? city.RingTextures.end()
                                                             : city.RingTextures.find(r.Id);
      if (texIt != city.RingTextures.end())
      {
        const TextureTarget& t = texIt->second;
        const int sourceCount = static_cast<int>(t.UV.size() / 2);
        if (r.SourceIndex.back() < sourceCount)
        {
          tex = t.Image;
          anyTexture = true;
          if (tcoords->GetNumberOfTuples() != numPoints)
          {
            tcoords->SetNumberOfTuples(numPoints);
            tcoords->Fill(0.0);
          }
          for (std::size_t i = 0; i < n; ++i)
          {
            const int s = r.SourceIndex[i];
            tcoords->SetTypedTuple(ids[i], &t.UV[2 * s]);
          }
        }
        else
        {
          errors.push_back(file + ": texture coordinates of ring '" + r.Id + "' have " +
            std::to_string(sourceCount) + " points, the ring more; texture ignored");
        }
      }
      cells->InsertNextCell(static_cast<vtkIdType>(n), ids.data());
      surfaceType->SetValue(cellId, static_cast<unsigned char>(p.SurfaceType));
      if (idArrays)
      {
        surfaceId->SetValue(cellId, p.SurfaceId);
        surfaceGmlId->SetValue(cellId, p.Surface >= 0 ? city.Surfaces[p.Surface].GmlId : p.Id);
        polygonId->SetValue(cellId, p.Id);
        buildingId->SetValue(cellId, city.BuildingIds[p.Building]);
        partId->SetValue(cellId, p.PartId);
      }
      derived->SetValue(cellId, p.Derived ? 1 : 0);
      buildingIndex->SetValue(cellId, buildingMap[p.Building]);
      polygonIndex->SetValue(cellId, static_cast<vtkIdType>(pi));
      ringIndex->SetValue(cellId, static_cast<int>(ri));
      lod->SetValue(cellId, static_cast<unsigned char>(p.LOD));
      textureIndex->SetValue(cellId, tex);
      unsigned char rgba[4] = { 0, 0, 0, 0 };
      static const std::string none;
      const std::string& surfaceGml = p.Surface >= 0 ? city.Surfaces[p.Surface].GmlId : none;
      for (const std::string* key : { &p.Id, &surfaceGml, &p.Container })
      {
        if (city.Materials.empty())
          break;
        auto m = key->empty() ? city.Materials.end() : city.Materials.find(*key);
        if (m != city.Materials.end())
        {
          for (int k = 0; k < 3; ++k)
            rgba[k] = static_cast<unsigned char>(
              std::lround(255.0f * std::min(1.0f, std::max(0.0f, m->second[k]))));
          rgba[3] = 255;
          anyMaterial = true;
          break;
        }
      }
      materialColor->SetTypedTuple(cellId, rgba);
      ++cellId;
    }
  }
  output->SetPoints(points);
  output->SetPolys(cells);
  vtkCellData* cd = output->GetCellData();
  cd->AddArray(surfaceType);
  cd->AddArray(buildingIndex);
  cd->AddArray(polygonIndex);
  cd->AddArray(ringIndex);
  cd->AddArray(lod);
  cd->AddArray(textureIndex);
  cd->AddArray(derived);
  cd->SetScalars(surfaceType);
  if (anyMaterial)
    cd->AddArray(materialColor);
  if (anyTexture)
  {
    output->GetPointData()->SetTCoords(tcoords);
  }
}

// Everything a downstream filter needs to go back to the CRS, and the buildings' LoD and
// attributes.
void WriteFieldData(const ParsedCity& city, const urbanlens_io::OutputFrame& frame,
  const std::vector<int>& buildingMap, vtkStringArray* buildingIds, vtkPolyData* output)
{
  const std::vector<Polygon>& polys = city.Polygons;
  vtkFieldData* fd = output->GetFieldData();
  auto addString = [fd](const char* name, const std::string& value) {
    vtkNew<vtkStringArray> a;
    a->SetName(name);
    a->InsertNextValue(value);
    fd->AddArray(a);
  };
  auto addInt = [fd](const char* name, int value) {
    vtkNew<vtkIntArray> a;
    a->SetName(name);
    a->InsertNextValue(value);
    fd->AddArray(a);
  };
  auto addVec = [fd](const char* name, const double v[3]) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->SetNumberOfComponents(3);
    a->InsertNextTuple(v);
    fd->AddArray(a);
  };
  addString("FileName", frame.FileName);
  addString("CityGMLVersion", frame.Version);
  addString("SrsName", frame.SrsName);
  addString("FileSrsName", city.SrsName);
  addString("CRSDescription", frame.CRS->GetDescription());
  addString("CRSKind", vtkUrbanLensCRS::KindToString(frame.CRS->GetKind()));
  addInt("EPSG", frame.CRS->GetEPSG());
  addInt("VerticalEPSG", frame.CRS->GetVerticalEPSG());
  addVec("Origin", frame.Origin);
  addVec("UnitFactor",
    frame.Unit); // metres per CRS unit along x, y, z: local = (crs - Origin) * UnitFactor
  addVec("OriginLatLonHeight", frame.OriginLatLonHeight);
  addString("LocalFrame", frame.Geographic ? "enu" : "shifted");
  fd->AddArray(buildingIds);
  {
    // The LoD each output building was read from (its parts may differ: the highest).
    vtkNew<vtkIntArray> buildingLod;
    buildingLod->SetName("BuildingLOD");
    buildingLod->SetNumberOfValues(buildingIds->GetNumberOfValues());
    buildingLod->Fill(-1);
    for (const Polygon& p : polys)
    {
      const int b = buildingMap[p.Building];
      buildingLod->SetValue(b, std::max(buildingLod->GetValue(b), p.LOD));
    }
    fd->AddArray(buildingLod);
  }
  {
    // One row per attribute of an output building (its parts' included).
    vtkNew<vtkIntArray> index;
    index->SetName("BuildingAttributeIndex");
    vtkNew<vtkStringArray> name, value;
    name->SetName("BuildingAttributeName");
    value->SetName("BuildingAttributeValue");
    for (const BuildingAttribute& a : city.Attributes)
    {
      const int b = a.Building >= 0 ? buildingMap[a.Building] : -1;
      if (b < 0)
        continue;
      index->InsertNextValue(b);
      name->InsertNextValue(a.Name);
      value->InsertNextValue(a.Value);
    }
    fd->AddArray(index);
    fd->AddArray(name);
    fd->AddArray(value);
  }
  vtkNew<vtkStringArray> textures;
  textures->SetName("TextureFiles");
  std::string dir(frame.FileName);
  std::size_t slash = dir.find_last_of('/');
  dir = slash == std::string::npos ? std::string() : dir.substr(0, slash + 1);
  for (const std::string& image : city.Images)
  {
    textures->InsertNextValue(!image.empty() && image[0] == '/' ? image : dir + image);
  }
  fd->AddArray(textures);
}
}

namespace urbanlens_io
{
void WriteOutput(const ParsedCity& city, const OutputFrame& frame, vtkPolyData* output,
  std::vector<std::string>& errors)
{
  std::vector<int> buildingMap;
  vtkNew<vtkStringArray> buildingIds;
  WriteCells(city, frame.FileName, frame.CellIdArrays, output, errors, buildingMap, buildingIds);
  WriteFieldData(city, frame, buildingMap, buildingIds, output);
}
}
