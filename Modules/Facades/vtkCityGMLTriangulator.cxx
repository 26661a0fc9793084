// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCityGMLTriangulator.h"

#include "PolygonTriangulation.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkContourTriangulator.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolygon.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkCityGMLTriangulator);

int vtkCityGMLTriangulator::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  auto* ring = vtkIntArray::SafeDownCast(input->GetCellData()->GetArray("RingIndex"));
  auto* polygonIndex = vtkIdTypeArray::SafeDownCast(input->GetCellData()->GetArray("PolygonIndex"));

  vtkNew<vtkCellArray> tris;
  // 32-bit ids where every triangle's fit (at most n - 2 + 2 h triangles a
  // ring of n points with h holes): half the cell array of a city.
  if (3 * (input->GetNumberOfPoints() + 2 * input->GetNumberOfCells()) <
    std::numeric_limits<vtkTypeInt32>::max())
    tris->Use32BitStorage();
  output->GetCellData()->CopyAllocate(input->GetCellData(), input->GetNumberOfCells() * 2);
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normal");
  normals->SetNumberOfComponents(3);
  vtkNew<vtkIdList> ids, triIds;
  vtkNew<vtkPolygon> polygon;
  const vtkIdType numCells = input->GetNumberOfCells();
  int skipped = 0, overLimits = 0, crossing = 0, simplified = 0;
  vtkIdType simplifiedFrom = 0, simplifiedTo = 0;
  std::vector<std::vector<vtkIdType>> rings;
  std::vector<std::array<vtkIdType, 3>> big;
  // Progress about every 1 % of the cells; a cancel (AbortExecute) stops
  // there and leaves the output empty.
  const vtkIdType step = std::max<vtkIdType>(1, numCells / 100);
  vtkIdType nextReport = step;
  for (vtkIdType c = 0; c < numCells;)
  {
    if (c >= nextReport)
    {
      nextReport = c + step;
      this->UpdateProgress(static_cast<double>(c) / numCells);
      if (this->GetAbortExecute())
      {
        output->Initialize();
        return 1;
      }
    }
    // This polygon's cells: the exterior ring and the interior rings after it.
    vtkIdType end = c + 1;
    while (ring && polygonIndex && end < numCells && ring->GetValue(end) > 0 &&
      polygonIndex->GetValue(end) == polygonIndex->GetValue(c))
      ++end;
    // Crafted polygons beyond the limits are left out before any work on them.
    vtkIdType total = 0;
    for (vtkIdType r = c; r < end; ++r)
    {
      vtkIdType size;
      const vtkIdType* unused;
      input->GetCellPoints(r, size, unused);
      total += size;
    }
    if (total > this->MaximumPolygonPoints || end - c > this->MaximumRings)
    {
      ++overLimits;
      c = end;
      continue;
    }
    input->GetCellPoints(c, ids);
    const vtkIdType n = ids->GetNumberOfIds();
    polygon->Initialize(static_cast<int>(n), ids->GetPointer(0), input->GetPoints());
    double normal[3];
    vtkPolygon::ComputeNormal(input->GetPoints(), static_cast<int>(n), ids->GetPointer(0), normal);
    const vtkIdType before = tris->GetNumberOfCells();
    bool done = false;
    if (total > this->LargePolygonPoints)
    {
      rings.assign(static_cast<std::size_t>(end - c), {});
      for (vtkIdType r = c; r < end; ++r)
      {
        vtkIdType size;
        const vtkIdType* pts;
        input->GetCellPoints(r, size, pts);
        rings[r - c].assign(pts, pts + size);
      }
      big.clear();
      if (this->SimplifyTolerance > 0)
      {
        // Drawn within the tolerance with fewer points: what the panorama
        // draws per triangle is cheap, what it does per pair of one
        // polygon's triangles is not. Whole where the simpler rings cross.
        std::vector<std::vector<vtkIdType>> simple;
        vtkIdType kept = 0;
        for (const auto& ring : rings)
        {
          simple.push_back(
            urbanlens::SimplifyRing(input->GetPoints(), ring, this->SimplifyTolerance));
          kept += static_cast<vtkIdType>(simple.back().size());
        }
        if (kept < total)
        {
          done = urbanlens::TriangulateLargePolygon(input->GetPoints(), simple, normal, big);
          if (done)
          {
            ++simplified;
            simplifiedFrom += total;
            simplifiedTo += kept;
          }
          else
            big.clear();
        }
      }
      if (!done)
        done = urbanlens::TriangulateLargePolygon(input->GetPoints(), rings, normal, big);
      for (const auto& t : big)
        tris->InsertNextCell({ t[0], t[1], t[2] });
      // Ear clipping, which takes crossing rings, only where it stays quick.
      if (!done && total > EarClippingPoints)
      {
        ++crossing;
        c = end;
        continue;
      }
    }
    if (!done && end == c + 1)
    {
      if (n == 3)
      {
        tris->InsertNextCell(ids);
      }
      else if (polygon->Triangulate(triIds))
      {
        for (vtkIdType k = 0; k + 2 < triIds->GetNumberOfIds(); k += 3)
        {
          tris->InsertNextCell({ ids->GetId(triIds->GetId(k)), ids->GetId(triIds->GetId(k + 1)),
            ids->GetId(triIds->GetId(k + 2)) });
        }
      }
    }
    else if (!done)
    {
      // Polygon with holes: the contour triangulator wants the rings as lines.
      vtkNew<vtkPolyData> contours;
      contours->SetPoints(input->GetPoints());
      vtkNew<vtkCellArray> lines;
      for (vtkIdType r = c; r < end; ++r)
      {
        input->GetCellPoints(r, ids);
        const vtkIdType m = ids->GetNumberOfIds();
        for (vtkIdType i = 0; i < m; ++i)
          lines->InsertNextCell({ ids->GetId(i), ids->GetId((i + 1) % m) });
      }
      contours->SetLines(lines);
      vtkContourTriangulator::TriangulateContours(
        contours, 0, lines->GetNumberOfCells(), tris, normal);
    }
    const vtkIdType made = tris->GetNumberOfCells() - before;
    if (made == 0)
      ++skipped;
    for (vtkIdType k = 0; k < made; ++k)
    {
      output->GetCellData()->CopyData(input->GetCellData(), c, before + k);
      normals->InsertNextTuple(normal);
    }
    c = end;
  }
  auto* file = vtkStringArray::SafeDownCast(input->GetFieldData()->GetAbstractArray("FileName"));
  const std::string prefix =
    file && file->GetNumberOfValues() ? file->GetValue(0) + ": " : std::string();
  if (skipped)
    vtkWarningMacro(<< prefix << skipped
                    << " polygon(s) could not be triangulated (degenerate) and were left out");
  if (simplified)
    vtkWarningMacro(<< prefix << simplified << " polygon(s) of more than "
                    << this->LargePolygonPoints << " points drawn with fewer points, within "
                    << this->SimplifyTolerance << " m of their rings (" << simplifiedFrom
                    << " points -> " << simplifiedTo << "; SimplifyTolerance)");
  if (crossing)
    vtkWarningMacro(<< prefix << crossing << " polygon(s) with more than " << EarClippingPoints
                    << " points whose rings cross were left out");
  if (overLimits)
    vtkWarningMacro(<< prefix << overLimits << " polygon(s) with more than "
                    << this->MaximumPolygonPoints << " points or " << this->MaximumRings
                    << " rings were left out (MaximumPolygonPoints, "
                    << "MaximumRings)");
  output->SetPoints(input->GetPoints());
  output->GetPointData()->PassData(input->GetPointData());
  output->SetPolys(tris);
  output->GetCellData()->AddArray(normals);
  output->GetFieldData()->PassData(input->GetFieldData());
  return 1;
}

void vtkCityGMLTriangulator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "LargePolygonPoints: " << this->LargePolygonPoints << "\n";
  os << indent << "SimplifyTolerance: " << this->SimplifyTolerance << "\n";
  os << indent << "MaximumPolygonPoints: " << this->MaximumPolygonPoints << "\n";
  os << indent << "MaximumRings: " << this->MaximumRings << "\n";
}
