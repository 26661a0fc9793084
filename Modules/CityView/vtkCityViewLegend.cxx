// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCityViewLegend.h"

#include "vtkActor2D.h"
#include "vtkCellArray.h"
#include "vtkFocusStyleWeights.h"
#include "vtkMultiStylePass.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper2D.h"
#include "vtkProperty2D.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkTextRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUrbanLensPalette.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

vtkStandardNewMacro(vtkCityViewLegend);

namespace
{
constexpr int Rows = 4;
using Color = std::array<double, 3>;

std::string Number(double v)
{
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string Buildings(int n, const char* one, const char* many)
{
  return n == 1 ? std::string(one) : std::string(many) + " " + std::to_string(n);
}
}

struct vtkCityViewLegend::Internals
{
  vtkFocusStyleWeights* Weights = nullptr;
  vtkMultiStylePass* Pass = nullptr;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkPolyData> Shapes;  // the box and the swatches
  vtkNew<vtkPolyData> Strokes; // the outline and the line style's strokes, over them
  vtkNew<vtkActor2D> ShapeActor;
  vtkNew<vtkActor2D> StrokeActor;
  vtkNew<vtkTextActor> Title;
  vtkSmartPointer<vtkTextActor> Row[Rows];
  std::string TitleText;
  std::string RowText[Rows];
  Color Left[Rows], Right[Rows];
  bool StrokeRow[Rows] = { false, false, false, false };
  int Box[4] = { 0, 0, 0, 0 };
};

vtkCityViewLegend::vtkCityViewLegend()
  : Internal(new Internals)
{
  Internals& in = *this->Internal;
  in.Renderer->SetLayer(1);
  in.Renderer->InteractiveOff();
  in.Renderer->PreserveColorBufferOn();
  in.Renderer->PreserveDepthBufferOff();
  for (auto pair : { std::make_pair(in.Shapes.Get(), in.ShapeActor.Get()),
         std::make_pair(in.Strokes.Get(), in.StrokeActor.Get()) })
  {
    vtkNew<vtkPolyDataMapper2D> mapper;
    mapper->SetInputData(pair.first);
    mapper->SetColorModeToDirectScalars();
    mapper->ScalarVisibilityOn();
    pair.second->SetMapper(mapper);
    in.Renderer->AddActor2D(pair.second);
  }
  in.Renderer->AddActor2D(in.Title);
  for (auto& row : in.Row)
  {
    row = vtkSmartPointer<vtkTextActor>::New();
    in.Renderer->AddActor2D(row);
  }
}

vtkCityViewLegend::~vtkCityViewLegend()
{
  delete this->Internal;
}

void vtkCityViewLegend::SetWeights(vtkFocusStyleWeights* weights)
{
  this->Internal->Weights = weights;
  this->Modified();
}

void vtkCityViewLegend::SetPass(vtkMultiStylePass* pass)
{
  this->Internal->Pass = pass;
  this->Modified();
}

vtkRenderer* vtkCityViewLegend::GetRenderer()
{
  return this->Internal->Renderer;
}

void vtkCityViewLegend::Install(vtkRenderWindow* window)
{
  if (!window)
    return;
  window->SetNumberOfLayers(std::max(window->GetNumberOfLayers(), 2));
  if (!window->HasRenderer(this->Internal->Renderer))
    window->AddRenderer(this->Internal->Renderer);
  this->Update();
}

void vtkCityViewLegend::Uninstall(vtkRenderWindow* window)
{
  if (window && window->HasRenderer(this->Internal->Renderer))
    window->RemoveRenderer(this->Internal->Renderer);
}

void vtkCityViewLegend::Update()
{
  Internals& in = *this->Internal;
  const int metric = in.Weights ? in.Weights->GetMetric() : vtkFocusStyleWeights::Ground2D;
  if (metric == vtkFocusStyleWeights::BuildingRank)
  {
    // Ranks 1 .. n0 are Phong (the focus is the first), the next n1 blend to
    // Gooch, the next n2 to lines (vtkFocusStyleWeights' d = rank / n).
    int n[3] = { 3, 10, 30 };
    if (in.Weights)
      in.Weights->GetRankZones(n);
    in.TitleText = "Buildings by rank of distance from a focus";
    in.RowText[0] = "Phong: " + Buildings(n[0], "the focus building", "the nearest");
    in.RowText[1] = "Phong to Gooch: " + Buildings(n[1], "the next building", "the next");
    in.RowText[2] = "Gooch to lines: " + Buildings(n[2], "the next building", "the next");
    in.RowText[3] = "Lines: all other buildings";
  }
  else
  {
    double d[3] = { 30.0, 90.0, 200.0 };
    if (in.Weights)
      in.Weights->GetZones(d);
    const char* kind = metric == vtkFocusStyleWeights::Euclidean3D ? "3D distance"
      : metric == vtkFocusStyleWeights::CityBlock2D                ? "City-block distance"
                                                                   : "Ground distance";
    in.TitleText = std::string(kind) + " from a focus";
    in.RowText[0] = "Phong: up to " + Number(d[0]) + " m";
    in.RowText[1] = "Phong to Gooch: " + Number(d[0]) + " to " + Number(d[1]) + " m";
    in.RowText[2] = "Gooch to lines: " + Number(d[1]) + " to " + Number(d[2]) + " m";
    in.RowText[3] = "Lines: beyond " + Number(d[2]) + " m";
  }

  // The swatches: the zone colours the pass draws under ZoneView, or samples
  // of the styles: Phong as the lit wall colour, Gooch as the middle of its
  // cool-to-warm ramp on that colour, lines as paper with a stroke.
  Color zone[3];
  for (int s = 0; s < 3; ++s)
    vtkMultiStylePass::GetZoneColor(s, zone[s].data());
  Color style[3];
  vtkUrbanLensPalette::GetSurfaceColor(1, style[0].data()); // the reader's WallSurface
  double cool[3] = { 0.0, 0.0, 0.55 }, warm[3] = { 0.45, 0.45, 0.0 };
  double alpha = 0.25, beta = 0.5, paper[3] = { 0.97, 0.97, 0.95 };
  if (in.Pass)
  {
    in.Pass->GetCoolColor(cool);
    in.Pass->GetWarmColor(warm);
    alpha = in.Pass->GetGoochAlpha();
    beta = in.Pass->GetGoochBeta();
    in.Pass->GetPaperColor(paper);
  }
  for (int k = 0; k < 3; ++k)
  {
    const double c = cool[k] + alpha * style[0][k], w = warm[k] + beta * style[0][k];
    style[1][k] = std::min(std::max(0.5 * (c + w), 0.0), 1.0);
    style[2][k] = paper[k];
  }
  const bool zoneView = in.Pass && in.Pass->GetZoneView();
  const Color* c = zoneView ? zone : style;
  const int from[Rows] = { 0, 0, 1, 2 }, to[Rows] = { 0, 1, 2, 2 };
  for (int r = 0; r < Rows; ++r)
  {
    in.Left[r] = c[from[r]];
    in.Right[r] = c[to[r]];
    in.StrokeRow[r] = !zoneView && to[r] == 2;
  }
  this->Layout();
}

void vtkCityViewLegend::Layout()
{
  Internals& in = *this->Internal;
  vtkRenderWindow* window = in.Renderer->GetRenderWindow();
  const int dpi = window ? window->GetDPI() : 72;
  double line[3] = { 0.12, 0.12, 0.14 }, paper[3] = { 0.97, 0.97, 0.95 };
  if (in.Pass)
  {
    in.Pass->GetLineColor(line);
    in.Pass->GetPaperColor(paper);
  }
  auto style = [&](vtkTextActor* actor, const std::string& text, bool bold) {
    vtkTextProperty* p = actor->GetTextProperty();
    p->SetFontFamilyToArial();
    p->SetFontSize(this->FontSize);
    p->SetBold(bold);
    p->SetColor(line);
    p->SetJustificationToLeft();
    p->SetVerticalJustificationToBottom();
    actor->SetInput(text.c_str());
  };
  style(in.Title, in.TitleText, true);
  for (int r = 0; r < Rows; ++r)
    style(in.Row[r], in.RowText[r], false);

  // Pixel layout from the lower left corner: rows bottom up (lines last
  // at the bottom), the title above them.
  const double scale = dpi / 72.0;
  const int font = static_cast<int>(std::lround(this->FontSize * scale));
  const int pad = std::max(4, font / 2), rowH = static_cast<int>(std::lround(1.6 * font));
  const int sw = 3 * font, sh = font;
  vtkTextRenderer* tr = vtkTextRenderer::GetInstance();
  int textW = 0;
  auto width = [&](vtkTextActor* a, const std::string& t) {
    int bb[4] = { 0, 0, 0, 0 };
    if (tr && tr->GetBoundingBox(a->GetTextProperty(), t, bb, dpi))
      textW = std::max(textW, bb[1] - bb[0] + 1);
  };
  width(in.Title, in.TitleText);
  for (int r = 0; r < Rows; ++r)
    width(in.Row[r], in.RowText[r]);
  const int x0 = this->Margin, y0 = this->Margin;
  const int x1 = x0 + pad + std::max(sw + pad + textW, textW) + pad;
  const int y1 = y0 + pad + Rows * rowH + rowH + pad;
  // Pixels x0 .. x1 - 1 and y0 .. y1 - 1: quads cover pixels up to their
  // far edge, lines run through pixel centres.
  in.Box[0] = x0;
  in.Box[1] = y0;
  in.Box[2] = x1 - 1;
  in.Box[3] = y1 - 1;

  vtkNew<vtkPoints> points, strokePoints;
  vtkNew<vtkCellArray> polys, lines;
  vtkNew<vtkUnsignedCharArray> colors, strokeColors;
  colors->SetNumberOfComponents(4);
  strokeColors->SetNumberOfComponents(4);
  auto add = [](vtkPoints* p, vtkUnsignedCharArray* c, double x, double y, const double* rgb,
               double a) {
    const unsigned char v[4] = { static_cast<unsigned char>(std::lround(255.0 * rgb[0])),
      static_cast<unsigned char>(std::lround(255.0 * rgb[1])),
      static_cast<unsigned char>(std::lround(255.0 * rgb[2])),
      static_cast<unsigned char>(std::lround(255.0 * a)) };
    c->InsertNextTypedTuple(v);
    return p->InsertNextPoint(x, y, 0.0);
  };
  auto quad = [&](int qx0, int qy0, int qx1, int qy1, const double* l, const double* r, double a) {
    const vtkIdType ids[4] = { add(points, colors, qx0, qy0, l, a),
      add(points, colors, qx1, qy0, r, a), add(points, colors, qx1, qy1, r, a),
      add(points, colors, qx0, qy1, l, a) };
    polys->InsertNextCell(4, ids);
  };
  auto stroke = [&](double sx0, double sy0, double sx1, double sy1, double a0, double a1) {
    const vtkIdType ids[2] = { add(strokePoints, strokeColors, sx0, sy0, line, a0),
      add(strokePoints, strokeColors, sx1, sy1, line, a1) };
    lines->InsertNextCell(2, ids);
  };
  quad(x0, y0, x1, y1, paper, paper, 0.9);
  // The outline as four one-pixel quads: they cover exactly the pixels the
  // box does (a line primitive lands half a pixel off by the rasteriser's rules).
  quad(x0, y0, x1, y0 + 1, line, line, 1.0);
  quad(x0, y1 - 1, x1, y1, line, line, 1.0);
  quad(x0, y0, x0 + 1, y1, line, line, 1.0);
  quad(x1 - 1, y0, x1, y1, line, line, 1.0);
  for (int r = 0; r < Rows; ++r)
  {
    // Row 0 (Phong) on top, row 3 (lines) at the bottom.
    const int ry = y0 + pad + (Rows - 1 - r) * rowH;
    const int sy = ry + (rowH - sh) / 2;
    quad(x0 + pad, sy, x0 + pad + sw, sy + sh, in.Left[r].data(), in.Right[r].data(), 1.0);
    if (in.StrokeRow[r])
    {
      // The line style's stroke, fading in where the row blends into it.
      const double a0 = in.Left[r] == in.Right[r] ? 1.0 : 0.0, my = sy + sh / 2 + 0.5;
      stroke(x0 + pad, my, x0 + pad + sw, my, a0, 1.0);
    }
    in.Row[r]->SetPosition(x0 + pad + sw + pad, ry + (rowH - font) / 2);
  }
  in.Title->SetPosition(x0 + pad, y0 + pad + Rows * rowH + (rowH - font) / 2);
  in.Shapes->SetPoints(points);
  in.Shapes->SetPolys(polys);
  in.Shapes->GetPointData()->SetScalars(colors);
  in.Strokes->SetPoints(strokePoints);
  in.Strokes->SetLines(lines);
  in.Strokes->GetPointData()->SetScalars(strokeColors);
  in.StrokeActor->GetProperty()->SetLineWidth(1.5f);
}

std::string vtkCityViewLegend::GetTitle() const
{
  return this->Internal->TitleText;
}

std::string vtkCityViewLegend::GetRowText(int row) const
{
  return row >= 0 && row < Rows ? this->Internal->RowText[row] : std::string();
}

void vtkCityViewLegend::GetSwatchColors(int row, double left[3], double right[3]) const
{
  const int r = std::min(std::max(row, 0), Rows - 1);
  std::copy(this->Internal->Left[r].begin(), this->Internal->Left[r].end(), left);
  std::copy(this->Internal->Right[r].begin(), this->Internal->Right[r].end(), right);
}

void vtkCityViewLegend::GetBox(int box[4]) const
{
  std::copy(this->Internal->Box, this->Internal->Box + 4, box);
}

void vtkCityViewLegend::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FontSize: " << this->FontSize << "\n";
  os << indent << "Margin: " << this->Margin << "\n";
  os << indent << "Weights: " << this->Internal->Weights << "\n";
  os << indent << "Pass: " << this->Internal->Pass << "\n";
  os << indent << "Title: " << this->Internal->TitleText << "\n";
}
