// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFacadeAtlas.h"

#include "FacadeColumns.h"

#include "vtkFacadeRasters.h"
#include "vtkThematicColorMap.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTable.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkFacadeAtlas);

vtkFacadeAtlas::vtkFacadeAtlas()
  : Atlas(vtkSmartPointer<vtkImageData>::New())
{}

vtkFacadeAtlas::~vtkFacadeAtlas() = default;

void vtkFacadeAtlas::SetFacadeTable(vtkTable* table)
{
  if (table != this->FacadeTable)
  {
    this->FacadeTable = table;
    this->Modified();
  }
}

vtkTable* vtkFacadeAtlas::GetFacadeTable()
{
  return this->FacadeTable;
}

void vtkFacadeAtlas::SetRasters(vtkFacadeRasters* rasters)
{
  if (rasters != this->Rasters)
  {
    this->Rasters = rasters;
    this->Modified();
  }
}

vtkFacadeRasters* vtkFacadeAtlas::GetRasters()
{
  return this->Rasters;
}

vtkImageData* vtkFacadeAtlas::GetAtlas()
{
  return this->Atlas;
}

int vtkFacadeAtlas::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* all = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  vtkTable* ft = this->FacadeTable;
  auto* fid = vtkIntArray::SafeDownCast(all->GetCellData()->GetArray("FacadeId"));
  auto* bid = vtkIntArray::SafeDownCast(all->GetCellData()->GetArray("BuildingIndex"));
  if (!ft || !fid || !bid || !urbanlens::FacadeColumns(ft).HasRectangle())
  {
    vtkErrorMacro(<< "needs the façade polygons (FacadeId, BuildingIndex) and the façade table "
                     "of vtkFacadeExtractor");
    return 0;
  }
  unsigned char table[1024];
  if (!vtkThematicColorMap::GetTable(this->ColorMap, table))
  {
    vtkErrorMacro(<< "unknown colour map '" << this->ColorMap << "'");
    return 0;
  }

  const double span =
    this->ValueRange[1] > this->ValueRange[0] ? this->ValueRange[1] - this->ValueRange[0] : 1e-12;
  // The tiles: one per façade of the building, in façade-table order.
  std::vector<vtkIdType> rows;
  for (vtkIdType r = 0; r < ft->GetNumberOfRows(); ++r)
    if (ft->GetValueByName(r, "BuildingIndex").ToInt() == this->BuildingIndex)
      rows.push_back(r);
  const int tile = this->TileSize;
  const int grid =
    std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(rows.size())))));
  const int size = tile * grid;
  vtkNew<vtkImageData> atlas;
  atlas->SetDimensions(size, size, 1);
  atlas->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
  unsigned char* px = static_cast<unsigned char*>(atlas->GetScalarPointer());
  for (std::size_t k = 0; k < rows.size(); ++k)
  {
    const auto* raster = this->Rasters ? this->Rasters->GetRasterOfFacade(rows[k]) : nullptr;
    const int tx = static_cast<int>(k) % grid, ty = static_cast<int>(k) / grid;
    for (int j = 0; j < tile; ++j)
      for (int i = 0; i < tile; ++i)
      {
        unsigned char* p = px + 4 * ((ty * tile + j) * size + tx * tile + i);
        float v = std::numeric_limits<float>::quiet_NaN();
        if (raster)
          v = raster->At(std::min(raster->Width - 1, i * raster->Width / tile),
            std::min(raster->Height - 1, j * raster->Height / tile));
        if (std::isnan(v))
        {
          const unsigned char g = ((i + j) / 4) % 2 ? 158 : 107; // no data: stripes
          p[0] = p[1] = p[2] = g;
        }
        else
        {
          // The shader's rule (vtkPanoramaPass): clamp((v - min) / (max - min)), nearest of 256
          // entries.
          const double t = (v - this->ValueRange[0]) / span;
          const int e = static_cast<int>(std::min(1.0, std::max(0.0, t)) * 255.0 + 0.5);
          std::copy(table + 4 * e, table + 4 * e + 3, p);
        }
        p[3] = 255;
      }
  }
  this->Atlas->ShallowCopy(atlas);

  // The building's façade polygons, each point at its place in its tile.
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkFloatArray> tc;
  tc->SetNumberOfComponents(2);
  tc->SetName("TCoords");
  const urbanlens::FacadeColumns placement(ft);
  for (vtkIdType c = 0; c < all->GetNumberOfCells(); ++c)
  {
    if (bid->GetValue(c) != this->BuildingIndex)
      continue;
    const vtkIdType row = fid->GetValue(c);
    const std::size_t k =
      static_cast<std::size_t>(std::find(rows.begin(), rows.end(), row) - rows.begin());
    const urbanlens::FacadeColumns::Rectangle f = placement.Of(row);
    vtkIdType n;
    const vtkIdType* ids;
    all->GetCellPoints(c, n, ids);
    std::vector<vtkIdType> out;
    for (vtkIdType i = 0; i < n; ++i)
    {
      double p[3];
      all->GetPoint(ids[i], p);
      double u = 0, v = 0;
      for (int a = 0; a < 3; ++a)
      {
        const double d = p[a] - f.Corner[a];
        u += d * f.Right[a];
        v += d * f.Up[a];
      }
      const double s =
        (static_cast<int>(k) % grid + std::min(1.0, std::max(0.0, u / f.Width))) * tile / size;
      const double t =
        (static_cast<int>(k) / grid + std::min(1.0, std::max(0.0, v / f.Height))) * tile / size;
      out.push_back(pts->InsertNextPoint(p));
      tc->InsertNextTuple2(s, t);
    }
    polys->InsertNextCell(static_cast<vtkIdType>(out.size()), out.data());
  }
  output->SetPoints(pts);
  output->SetPolys(polys);
  output->GetPointData()->SetTCoords(tc);
  return 1;
}

void vtkFacadeAtlas::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FacadeTable: " << this->FacadeTable.GetPointer() << "\n";
  os << indent << "Rasters: " << this->Rasters.GetPointer() << "\n";
  os << indent << "BuildingIndex: " << this->BuildingIndex << "\n";
  os << indent << "ColorMap: " << this->ColorMap << "\n";
  os << indent << "ValueRange: " << this->ValueRange[0] << " " << this->ValueRange[1] << "\n";
  os << indent << "TileSize: " << this->TileSize << "\n";
  int dims[3];
  this->Atlas->GetDimensions(dims);
  os << indent << "Atlas: " << dims[0] << " x " << dims[1] << "\n";
}
