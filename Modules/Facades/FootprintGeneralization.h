// SPDX-License-Identifier: BSD-3-Clause
// Private to UrbanLens::Facades: the generalized camera path of
// vtkMCOPCameraRig (Pasewaldt et al. 2013, sec. 7). Consecutive façades of
// one ring whose base ends all lie within a tolerance of one straight line
// share a camera: nearly collinear walls, and walls shorter than the
// tolerance (steps, chamfers, pilasters), which barely leave that line.
#ifndef FootprintGeneralization_h
#define FootprintGeneralization_h

#include <array>
#include <vector>

namespace urbanlens
{
// A façade's base seen from above, left to right from outside.
struct FacadeBase
{
  std::array<double, 2> Start, End;
  int Ring = 0;
};

// Façades First .. First + Count - 1 under one camera, whose base line is
// Start -> End (the first façade's start, the last one's end).
struct FacadeGroup
{
  int First = 0, Count = 1;
  std::array<double, 2> Start, End;
};

/**
 * Greedy, in footprint order: a group grows while every base end of its
 * façades lies within `tolerance` (m) of the segment from its first start
 * to the candidate's end (so also within the camera's window), and that line runs the way the
 * façades face (the candidate's base is not against it). tolerance <= 0: one façade a group.
 */
std::vector<FacadeGroup> GroupFacades(const std::vector<FacadeBase>& bases, double tolerance);
}

#endif
