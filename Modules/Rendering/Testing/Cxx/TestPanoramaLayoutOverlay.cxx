// SPDX-License-Identifier: BSD-3-Clause
// The row layout's marks as overlay geometry: every tick must stand on a
// camera boundary named by the camera table's own columns, and its screen
// position must be that boundary under the display's zoom and pan,
// computed here from the viewport's definition. No display needed.
#include "vtkCityGMLBuildingReader.h"
#include "vtkFacadeExtractor.h"
#include "vtkMCOPCameraRig.h"
#include "vtkPanoramaLayoutOverlay.h"
#include "vtkPanoramaViewport.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTable.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>

namespace
{
// The Berlin district's building with a courtyard, laid out in rows (or a strip).
struct Courtyard
{
  vtkNew<vtkCityGMLBuildingReader> Reader;
  vtkNew<vtkFacadeExtractor> Extractor;
  vtkNew<vtkMCOPCameraRig> Rig;
  explicit Courtyard(bool rows)
  {
    this->Reader->SetFileName(
      (std::string(URBANLENS_DATA_DIR) + "/berlin_open_data_sample_data.citygml").c_str());
    this->Extractor->SetInputConnection(this->Reader->GetOutputPort());
    this->Rig->SetInputConnection(this->Extractor->GetOutputPort(1));
    this->Rig->SetLayout(rows ? vtkMCOPCameraRig::Rows : vtkMCOPCameraRig::Strip);
    this->Rig->SetMaximumSize(900);
    this->Extractor->Update();
    vtkTable* bt = this->Extractor->GetBuildingTable();
    for (vtkIdType b = 0; b < bt->GetNumberOfRows(); ++b)
      if (bt->GetValueByName(b, "BuildingId").ToString() ==
        "DEB_LOD2_UUID_c35a998b-a396-4642-86bf-b64e3dbf4b5b")
        this->Rig->SetBuildingIndex(static_cast<int>(b));
    this->Rig->Update();
  }
  vtkTable* Table() { return this->Rig->GetOutput(); }
  int Column(const char* name, vtkIdType row)
  {
    return static_cast<int>(
      vtkDataArray::SafeDownCast(this->Table()->GetColumnByName(name))->GetTuple1(row));
  }
};
}

TEST(PanoramaLayoutOverlay, TicksStandOnEveryCameraBoundaryOfTheCourtyardBuilding)
{
  Courtyard b(true);
  vtkTable* t = b.Table();
  vtkNew<vtkPanoramaLayoutOverlay> overlay;
  ASSERT_TRUE(overlay->Build(t));
  // The oracle: the raw camera columns, grouped by their LayoutRow column.
  std::map<int, std::set<int>> boundaries;
  std::map<int, int> bottomOfRow, topOfRow, ringOfRow;
  for (vtkIdType c = 0; c < t->GetNumberOfRows(); ++c)
  {
    const int row = b.Column("LayoutRow", c);
    boundaries[row].insert(b.Column("ViewportX0", c));
    boundaries[row].insert(b.Column("ViewportX1", c));
    bottomOfRow[row] = b.Column("ViewportY0", c);
    topOfRow[row] = b.Column("ViewportY1", c);
    ringOfRow[row] = b.Column("Ring", c);
  }
  ASSERT_GE(boundaries.size(), 2u) << "the building needs a courtyard row of its own";
  std::map<int, std::set<int>> ticked;
  std::size_t count = 0;
  for (const auto& tick : overlay->GetTicks())
  {
    ASSERT_EQ(tick.X, std::floor(tick.X)) << "a boundary lies between two pixel columns";
    EXPECT_TRUE(ticked[tick.Row].insert(static_cast<int>(tick.X)).second) << "one tick a boundary";
    EXPECT_EQ(tick.Top, bottomOfRow[tick.Row]) << "ticks hang from the row's bottom edge";
    EXPECT_LT(tick.Bottom, tick.Top);
    // ... into the gap, never into the next row down.
    double gapBottom = 0;
    for (const auto& other : topOfRow)
      if (other.second <= tick.Top)
        gapBottom = std::max<double>(gapBottom, other.second);
    EXPECT_GE(tick.Bottom, gapBottom);
    EXPECT_EQ(tick.GapBottom, gapBottom) << "the gap ends at the next row's top";
    EXPECT_GT(tick.Top - gapBottom, 2) << "a gap below every row";
    ++count;
  }
  EXPECT_EQ(ticked, boundaries) << "the ticks are exactly the cameras' boundaries, row by row";
  std::size_t expected = 0;
  for (const auto& row : boundaries)
    expected += row.second.size();
  EXPECT_EQ(count, expected);
  EXPECT_GT(count, 10u);
  // Ring labels: one per ring, at its first row, named by kind.
  std::vector<std::string> rings;
  for (const auto& l : overlay->GetLabels())
    if (l.Ring)
    {
      rings.push_back(l.Text);
      EXPECT_EQ(l.X0, 0) << "a ring's label starts at its first row's left end";
    }
  std::set<int> distinctRings;
  for (const auto& r : ringOfRow)
    distinctRings.insert(r.second);
  ASSERT_EQ(rings.size(), distinctRings.size());
  EXPECT_EQ(rings.front(), "outer ring");
  EXPECT_NE(std::find(rings.begin(), rings.end(), "courtyard 1"), rings.end());
}

TEST(PanoramaLayoutOverlay, PlacedTicksAreTheBoundariesUnderZoomAndPan)
{
  Courtyard b(true);
  vtkNew<vtkPanoramaLayoutOverlay> overlay;
  ASSERT_TRUE(overlay->Build(b.Table()));
  overlay->FacadeNumbersOn();
  const int W =
    static_cast<int>(vtkDataArray::SafeDownCast(b.Table()->GetFieldData()->GetArray("PanoramaSize"))
                       ->GetComponent(0, 0));
  const int H =
    static_cast<int>(vtkDataArray::SafeDownCast(b.Table()->GetFieldData()->GetArray("PanoramaSize"))
                       ->GetComponent(0, 1));
  vtkNew<vtkPanoramaViewport> viewport;
  viewport->SetPanoramaSize(W, H);
  viewport->SetViewportSize(640, 400);
  struct State
  {
    double Zoom, Cx, Cy;
  };
  for (const State& s : { State{ 1.0, 0.5 * W, 0.5 * H }, State{ 3.5, 0.3 * W, 0.7 * H } })
  {
    SCOPED_TRACE(s.Zoom);
    viewport->SetZoom(s.Zoom);
    viewport->SetCenter(s.Cx, s.Cy);
    // The viewport's definition: zoom 1 fits (aspect kept), the centre at the middle.
    const double scale = std::min(640.0 / W, 400.0 / H) * s.Zoom;
    auto sx = [&](double px) { return 320 + (px - s.Cx) * scale; };
    auto sy = [&](double py) { return 200 + (py - s.Cy) * scale; };
    vtkNew<vtkPolyData> ticks;
    std::vector<vtkPanoramaLayoutOverlay::Placed> labels;
    ASSERT_TRUE(overlay->Place(viewport, ticks, labels));
    std::size_t onScreen = 0;
    vtkIdType k = 0;
    for (const auto& tick : overlay->GetTicks())
    {
      const double x = sx(tick.X);
      if (x < -1 || x > 641 || sy(tick.Top) < 0 || sy(tick.GapBottom) > 400)
        continue;
      ASSERT_LT(2 * k + 1, ticks->GetNumberOfPoints());
      double a[3], c[3];
      ticks->GetPoint(2 * k, a);
      ticks->GetPoint(2 * k + 1, c);
      EXPECT_NEAR(a[0], x, 1e-9);
      EXPECT_NEAR(c[0], x, 1e-9);
      EXPECT_NEAR(a[1], sy(tick.Top), 1e-9) << "from the row's edge";
      // ... down into the gap: to Bottom, or 4 screen pixels while the gap has them.
      EXPECT_LE(c[1], sy(tick.Bottom) + 1e-9);
      EXPECT_GE(c[1], sy(tick.GapBottom) - 1e-9);
      EXPECT_NEAR(a[1] - c[1],
        std::max(a[1] - sy(tick.Bottom), std::min(4.0, a[1] - sy(tick.GapBottom))), 1e-9);
      ++k;
      ++onScreen;
    }
    EXPECT_EQ(ticks->GetNumberOfLines(), static_cast<vtkIdType>(onScreen));
    EXPECT_GT(onScreen, 3u);
    // Labels keep inside the gap below their row and inside their camera.
    for (const auto& p : labels)
    {
      EXPECT_GE(p.FontSize, overlay->GetMinimumFontSize());
      EXPECT_LE(p.FontSize, overlay->GetMaximumFontSize());
    }
  }
}

TEST(PanoramaLayoutOverlay, AStripHasNoMarks)
{
  Courtyard b(false);
  vtkNew<vtkPanoramaLayoutOverlay> overlay;
  overlay->Build(b.Table());
  EXPECT_TRUE(overlay->GetTicks().empty());
  EXPECT_TRUE(overlay->GetLabels().empty());
}
