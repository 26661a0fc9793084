// SPDX-License-Identifier: BSD-3-Clause
// Private to UrbanLens::Facades: where vtkMCOPCameraRig puts its cameras.
// Pure arithmetic on widths in metres, so that it can be checked alone;
// the placement it yields is written to the camera table
// (UrbanLensMCOPCameraTable), which everything else reads.
#ifndef MCOPLayout_h
#define MCOPLayout_h

#include <vector>

namespace urbanlens
{
// A camera to place: its window's width (m) and its footprint ring.
struct LayoutItem
{
  double Width = 0;
  int Ring = 0;
};

// One row of the layout: cameras First .. Last (inclusive) of one ring.
struct LayoutRow
{
  int Ring = 0;
  int First = 0, Last = 0;
  double Width = 0; // m
};

/**
 * The cameras in order, wrapped at camera boundaries into rows no wider
 * than `limit` (m; a camera wider than that gets a row of its own); a new
 * ring always starts a new row.
 */
std::vector<LayoutRow> WrapRows(const std::vector<LayoutItem>& items, double limit);

/**
 * The row limit whose wrapped layout, rows `height` m high plus `gap` m
 * between them, comes closest to width : height = `aspect` (compared as
 * a ratio, so 2:1 and 8:1 are equally far from 4:1). One row when nothing
 * wrapped is closer.
 */
double ChooseRowLimit(
  const std::vector<LayoutItem>& items, double height, double gap, double aspect);
}

#endif
