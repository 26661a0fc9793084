// SPDX-License-Identifier: BSD-3-Clause
// Labels drawn over the overview (ring labels, façade numbers, measured
// values) kept inside the panorama's part of it: a label placed by its
// anchor is shifted in by as much as it sticks out, so that "outer ring" at
// the bottom row or "68.50 m" at the top edge are read whole.
#ifndef OverviewLabels_h
#define OverviewLabels_h

class vtkTextActor;
class vtkViewport;

namespace OverviewLabels
{
/** The label's box in display pixels: its display position plus its text's box there. */
void DisplayBounds(vtkTextActor* label, vtkViewport* viewport, double bounds[4]);
/**
 * Moves `label` (placed by SetDisplayPosition) into [0, width] x [0, height]
 * by as much as it sticks out; where it is larger than that, its left and
 * top edges are kept in.
 */
void KeepInside(vtkTextActor* label, vtkViewport* viewport, int width, int height);
}

#endif
