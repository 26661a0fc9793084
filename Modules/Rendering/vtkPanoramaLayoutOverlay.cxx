// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPanoramaLayoutOverlay.h"

#include "UrbanLensMCOPCameraTable.h"
#include "vtkPanoramaLayoutMarks.h"
#include "vtkPanoramaViewport.h"

#include "vtkCellArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTable.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

vtkStandardNewMacro(vtkPanoramaLayoutOverlay);

void vtkPanoramaLayoutOverlay::Clear()
{
  this->Ticks.clear();
  this->Labels.clear();
  this->Modified();
}

bool vtkPanoramaLayoutOverlay::Build(vtkTable* rig)
{
  this->Clear();
  auto* rows =
    rig ? vtkIntArray::SafeDownCast(rig->GetFieldData()->GetArray("LayoutRows")) : nullptr;
  std::vector<UrbanLensMCOPCameraTable::Camera> cameras;
  std::string error;
  if (!rows || rows->GetNumberOfComponents() != 6 ||
    !UrbanLensMCOPCameraTable::Read(rig, cameras, error))
    return false;
  std::map<int, int> seenOfKind;
  for (vtkIdType r = 0; r < rows->GetNumberOfTuples(); ++r)
  {
    int row[6];
    rows->GetTypedTuple(r, row);
    const int ring = row[0], kind = row[1], y0 = row[2], first = row[4], last = row[5];
    const bool ringStart = r == 0 || rows->GetComponent(r - 1, 0) != ring;
    // Ordinals count every ring of a kind, shown or not (as the CLI's marks do for shown ones).
    const int ordinal = ringStart ? ++seenOfKind[kind] : seenOfKind[kind];
    // The gap below this row: down to the next lower row's top (or the panorama's bottom).
    int gapBottom = 0;
    for (vtkIdType s = 0; s < rows->GetNumberOfTuples(); ++s)
      if (rows->GetComponent(s, 3) <= y0)
        gapBottom = std::max(gapBottom, static_cast<int>(rows->GetComponent(s, 3)));
    const int gap = y0 - gapBottom;
    if (ring < 0 || gap < 3 || first < 0 || last >= static_cast<int>(cameras.size()) ||
      first > last)
      continue;
    const double tick = std::max(2, gap / 3);
    std::set<int> done;
    for (int c = first; c <= last; ++c)
    {
      const UrbanLensMCOPCameraTable::Camera& cam = cameras[c];
      for (int x : { cam.ViewportX0, cam.ViewportX1 })
        if (done.insert(x).second)
        {
          Tick t;
          t.X = x;
          t.Top = y0;
          t.Bottom = y0 - tick;
          t.GapBottom = gapBottom;
          t.Row = static_cast<int>(r);
          t.Camera = c;
          this->Ticks.push_back(t);
        }
      Label n;
      n.Text = std::to_string(cam.FacadeIndex);
      if (cam.FacadeCount > 1)
        n.Text += "-" + std::to_string(cam.FacadeIndex + cam.FacadeCount - 1);
      n.X0 = cam.ViewportX0;
      n.X1 = cam.ViewportX1;
      n.Top = y0 - tick;
      n.Gap = gap - tick;
      n.RowHeight = row[3] - y0;
      n.Row = static_cast<int>(r);
      n.Camera = c;
      this->Labels.push_back(n);
    }
    if (ringStart)
    {
      Label l;
      l.Text = vtkPanoramaLayoutMarks::RingLabel(kind, ordinal);
      l.Ring = true;
      l.X0 = cameras[first].ViewportX0;
      l.X1 = cameras[last].ViewportX1;
      l.Top = y0 - tick;
      l.Gap = gap - tick;
      l.RowHeight = row[3] - y0;
      l.Row = static_cast<int>(r);
      l.Camera = first;
      this->Labels.push_back(l);
    }
  }
  return true;
}

bool vtkPanoramaLayoutOverlay::Place(
  vtkPanoramaViewport* viewport, vtkPolyData* ticks, std::vector<Placed>& labels) const
{
  labels.clear();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble(); // display positions exact to the mapping
  vtkNew<vtkCellArray> lines;
  const int* size = viewport ? viewport->GetViewportSize() : nullptr;
  const int* panorama = viewport ? viewport->GetPanoramaSize() : nullptr;
  const bool ready = size && size[0] > 0 && size[1] > 0 && panorama[0] > 0 && panorama[1] > 0;
  if (ready)
  {
    for (const Tick& t : this->Ticks)
    {
      double x0, y0, x1, y1, gx, gy;
      viewport->PanoramaToDisplay(t.X, t.Top, x0, y0);
      viewport->PanoramaToDisplay(t.X, t.Bottom, x1, y1);
      viewport->PanoramaToDisplay(t.X, t.GapBottom, gx, gy);
      y1 = y0 - std::max(y0 - y1, std::min(this->MinimumTickLength, y0 - gy));
      if (x0 < -1 || x0 > size[0] + 1 || std::max(y0, y1) < 0 || std::min(y0, y1) > size[1])
        continue;
      const vtkIdType a = points->InsertNextPoint(x0, y0, 0);
      const vtkIdType b = points->InsertNextPoint(x1, y1, 0);
      const vtkIdType cell[2] = { a, b };
      lines->InsertNextCell(2, cell);
    }
    const double scale = viewport->GetScale();
    // Where each row's ring label ends on screen: façade numbers keep clear of it.
    std::map<int, double> ringEnd;
    auto fontFor = [&](const Label& l) {
      if (l.RowHeight * scale < 3 * this->MinimumFontSize)
        return 0;
      const int f = static_cast<int>(std::floor(l.Gap * scale)) - 2;
      return std::max(this->MinimumFontSize, std::min(this->MaximumFontSize, f));
    };
    auto width = [](const std::string& s, int font) { return 0.6 * font * s.size() + 2; };
    for (int pass = 0; pass < 2; ++pass)
      for (const Label& l : this->Labels)
      {
        if (l.Ring != (pass == 0) || (l.Ring && !this->RingLabels) ||
          (!l.Ring && !this->FacadeNumbers))
          continue;
        const int font = fontFor(l);
        if (font == 0)
          continue;
        double x0, y, x1, unused;
        viewport->PanoramaToDisplay(l.X0, l.Top, x0, y);
        viewport->PanoramaToDisplay(l.X1, l.Top, x1, unused);
        const double w = width(l.Text, font);
        Placed p;
        p.Text = l.Text;
        p.Ring = l.Ring;
        p.Camera = l.Camera;
        p.FontSize = font;
        p.Y = y - 1;
        if (l.Ring)
        {
          p.X = x0 + 3;
          ringEnd[l.Row] = p.X + w + 4;
        }
        else
        {
          auto end = ringEnd.find(l.Row);
          if (x1 - x0 - 2 < w || (end != ringEnd.end() && x0 < end->second))
            continue;
          p.X = 0.5 * (x0 + x1 - w) + 1;
        }
        if (p.X > size[0] || p.X + w < 0 || p.Y < 0 || p.Y - font > size[1])
          continue;
        labels.push_back(p);
      }
  }
  if (ticks)
  {
    ticks->Initialize();
    ticks->SetPoints(points);
    ticks->SetLines(lines);
  }
  return ready && !this->Ticks.empty();
}

void vtkPanoramaLayoutOverlay::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Ticks: " << this->Ticks.size() << "\n";
  os << indent << "Labels: " << this->Labels.size() << "\n";
  os << indent << "FacadeNumbers: " << (this->FacadeNumbers ? "On" : "Off") << "\n";
  os << indent << "RingLabels: " << (this->RingLabels ? "On" : "Off") << "\n";
  os << indent << "MaximumFontSize: " << this->MaximumFontSize << "\n";
  os << indent << "MinimumFontSize: " << this->MinimumFontSize << "\n";
  os << indent << "MinimumTickLength: " << this->MinimumTickLength << "\n";
}
