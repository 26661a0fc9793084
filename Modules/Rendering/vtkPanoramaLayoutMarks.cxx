// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPanoramaLayoutMarks.h"

#include "UrbanLensMCOPCameraTable.h"

#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkTable.h"
#include "vtkTextProperty.h"
#include "vtkTextRenderer.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <map>

vtkStandardNewMacro(vtkPanoramaLayoutMarks);

std::string vtkPanoramaLayoutMarks::RingLabel(int kind, int ordinal)
{
  if (kind == 1)
    return "courtyard " + std::to_string(ordinal);
  if (kind == 2)
    return "part " + std::to_string(ordinal + 1); // the outer ring is part 1
  return "outer ring";
}

bool vtkPanoramaLayoutMarks::Draw(vtkImageData* image, vtkTable* rig) const
{
  int dims[3], width, height, piece[6];
  image->GetDimensions(dims);
  image->GetExtent(piece);
  auto* color = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetArray("Color"));
  auto* rows = vtkIntArray::SafeDownCast(rig->GetFieldData()->GetArray("LayoutRows"));
  std::vector<UrbanLensMCOPCameraTable::Camera> cameras;
  std::string error;
  if (!color || color->GetNumberOfComponents() != 4 || !rows ||
    rows->GetNumberOfComponents() != 6 ||
    !UrbanLensMCOPCameraTable::GetPanoramaSize(rig, width, height) ||
    !UrbanLensMCOPCameraTable::Read(rig, cameras, error))
    return false;
  // The whole panorama, or a tile of it (its extent in the panorama's
  // pixels): what falls outside the tile is left for the tiles it is in.
  // A tile says which panorama it belongs to (vtkMCOPPanorama's output
  // carries the rig's PanoramaSize); an image without it must be whole.
  auto* own = vtkIntArray::SafeDownCast(image->GetFieldData()->GetArray("PanoramaSize"));
  const bool whole = dims[0] == width && dims[1] == height && piece[0] == 0 && piece[2] == 0;
  if (own ? own->GetNumberOfValues() < 2 || own->GetValue(0) != width || own->GetValue(1) != height
          : !whole)
    return false;
  if (piece[0] < 0 || piece[2] < 0 || piece[1] >= width || piece[3] >= height ||
    piece[1] < piece[0] || piece[3] < piece[2] ||
    color->GetNumberOfTuples() != static_cast<vtkIdType>(dims[0]) * dims[1])
    return false;
  unsigned char* rgba = color->GetPointer(0);
  const unsigned char ink[3] = { 60, 60, 60 };
  auto put = [&](int x, int y, const unsigned char* c, double alpha) {
    if (x < piece[0] || y < piece[2] || x > piece[1] || y > piece[3])
      return;
    unsigned char* p = rgba + 4 * (static_cast<vtkIdType>(y - piece[2]) * dims[0] + (x - piece[0]));
    // The gaps are background (alpha 0): what is drawn there shows.
    for (int k = 0; k < 3; ++k)
      p[k] = static_cast<unsigned char>((p[3] ? p[k] : 255) * (1 - alpha) + alpha * c[k] + 0.5);
    p[3] = std::max<unsigned char>(p[3], static_cast<unsigned char>(255 * alpha + 0.5));
  };
  vtkTextRenderer* text = vtkTextRenderer::GetInstance();
  vtkNew<vtkTextProperty> font;
  font->SetFontFamilyToArial();
  font->SetColor(ink[0] / 255.0, ink[1] / 255.0, ink[2] / 255.0);
  // The text's own image, pasted with its alpha at (x, top - its height).
  auto write = [&](const std::string& s, int x, int top, int size, int room) {
    if (!text || size < 6)
      return 0;
    font->SetFontSize(size);
    vtkNew<vtkImageData> glyphs;
    int extent[2];
    if (!text->RenderString(font, s, glyphs, extent, 72) || extent[0] > room)
      return 0;
    int g[3];
    glyphs->GetDimensions(g);
    auto* px = vtkUnsignedCharArray::SafeDownCast(glyphs->GetPointData()->GetScalars());
    if (!px || px->GetNumberOfComponents() != 4)
      return 0;
    for (int j = 0; j < extent[1] && j < g[1]; ++j)
      for (int i = 0; i < extent[0] && i < g[0]; ++i)
      {
        const unsigned char* q = px->GetPointer(4 * (static_cast<vtkIdType>(j) * g[0] + i));
        put(x + i, top - extent[1] + j, q, q[3] / 255.0);
      }
    return extent[0];
  };
  std::map<int, int> seenOfKind;
  for (vtkIdType r = 0; r < rows->GetNumberOfTuples(); ++r)
  {
    int row[6];
    rows->GetTypedTuple(r, row);
    const int ring = row[0], kind = row[1], y0 = row[2], first = row[4], last = row[5];
    // The gap below this row: down to the next row's top (or the image's bottom).
    int gapBottom = 0;
    for (vtkIdType s = 0; s < rows->GetNumberOfTuples(); ++s)
      if (rows->GetComponent(s, 3) <= y0)
        gapBottom = std::max(gapBottom, static_cast<int>(rows->GetComponent(s, 3)));
    const int gap = y0 - gapBottom;
    if (ring < 0 || gap < 3 || first < 0 || last >= static_cast<int>(cameras.size()))
      continue;
    // A gap the tile does not reach (with a gap's height to spare for
    // glyphs reaching below it): nothing of this row's marks to draw.
    if (y0 <= piece[2] || gapBottom - gap > piece[3])
      continue;
    const int tick = std::max(2, gap / 3);
    const int textSize = gap - tick - 1;
    // The ring's label where its first row begins; façade numbers keep clear of it.
    int labelEnd = -1;
    const bool ringStart = r == 0 || rows->GetComponent(r - 1, 0) != ring;
    if (this->RingLabels && ringStart)
    {
      const int ordinal = ++seenOfKind[kind];
      const int drawn =
        write(RingLabel(kind, ordinal), cameras[first].ViewportX0 + 3, y0 - tick, textSize, width);
      if (drawn > 0)
        labelEnd = cameras[first].ViewportX0 + 3 + drawn + 4;
    }
    for (int c = first; c <= last; ++c)
    {
      const UrbanLensMCOPCameraTable::Camera& cam = cameras[c];
      for (int x : { cam.ViewportX0, cam.ViewportX1 - 1 })
        for (int y = y0 - tick; y < y0; ++y)
          put(x, y, ink, 1.0);
      if (!this->FacadeNumbers || cam.ViewportX0 < labelEnd || !text || textSize < 6 ||
        cam.ViewportX1 <= piece[0] || cam.ViewportX0 > piece[1])
        continue;
      std::string n = std::to_string(cam.FacadeIndex);
      if (cam.FacadeCount > 1)
        n += "-" + std::to_string(cam.FacadeIndex + cam.FacadeCount - 1);
      font->SetFontSize(textSize);
      int box[4] = { 0, 0, 0, 0 };
      const int room = cam.ViewportX1 - cam.ViewportX0 - 2;
      if (text->GetBoundingBox(font, n, box, 72) && box[1] - box[0] + 1 <= room)
        write(n, (cam.ViewportX0 + cam.ViewportX1 - (box[1] - box[0] + 1)) / 2, y0 - tick, textSize,
          room);
    }
  }
  color->Modified();
  return true;
}

void vtkPanoramaLayoutMarks::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FacadeNumbers: " << (this->FacadeNumbers ? "On" : "Off") << "\n";
  os << indent << "RingLabels: " << (this->RingLabels ? "On" : "Off") << "\n";
}
