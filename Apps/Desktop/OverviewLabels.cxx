// SPDX-License-Identifier: BSD-3-Clause
#include "OverviewLabels.h"

#include "vtkCoordinate.h"
#include "vtkTextActor.h"
#include "vtkViewport.h"

#include <cmath>

void OverviewLabels::DisplayBounds(vtkTextActor* label, vtkViewport* viewport, double bounds[4])
{
  // The text's box is relative to the label's position (its justification applied).
  label->GetBoundingBox(viewport, bounds);
  const double* at = label->GetPositionCoordinate()->GetValue();
  bounds[0] += at[0];
  bounds[1] += at[0];
  bounds[2] += at[1];
  bounds[3] += at[1];
}

void OverviewLabels::KeepInside(vtkTextActor* label, vtkViewport* viewport, int width, int height)
{
  double b[4];
  DisplayBounds(label, viewport, b);
  double dx = 0, dy = 0;
  if (b[1] > width)
    dx = width - b[1];
  if (b[0] + dx < 0)
    dx = -b[0];
  if (b[2] < 0)
    dy = -b[2];
  if (b[3] + dy > height)
    dy = height - b[3];
  if (dx == 0 && dy == 0)
    return;
  const double* at = label->GetPositionCoordinate()->GetValue();
  // Whole pixels, rounded inwards.
  const int x = static_cast<int>(dx < 0 ? std::floor(at[0] + dx) : std::ceil(at[0] + dx));
  const int y = static_cast<int>(dy < 0 ? std::floor(at[1] + dy) : std::ceil(at[1] + dy));
  label->SetDisplayPosition(x, y);
}
