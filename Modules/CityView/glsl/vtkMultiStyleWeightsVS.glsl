// SPDX-License-Identifier: BSD-3-Clause
// The vertex part of the style weights (Pan et al. 2013, Eq. 2 and 3): the
// model position goes on to the fragment shader, where Eq. 2 is evaluated
// per fragment (it is not linear in position, so weights interpolated from
// the vertices would draw lines on a long wall whose ends are far from the
// focus although it passes right by it); and the building's row of the
// per-building table, which is constant over a building (landmarks,
// per-building composition, the rank metric). Inserted into VTK's polydata
// vertex shader by vtkMultiStylePass. During a focus transition the row of
// the previous focus's table goes along too. MS_METRIC and MS_PREV_METRIC
// are #defines of the pass (each setting a shader of its own).
in float styleBuildingIndex;
out vec3 msPositionVSOutput;
// Constant over a building, so flat: no interpolation set up per triangle
// (on a software rasteriser a varying's plane equations cost per triangle
// and per pixel). The ground's rows (its nearest building) are its
// provoking vertex's.
flat out vec4 msRowVSOutput; // f_p, f_n, f_l of the building; w = 1 where they apply
flat out vec4 msPrevRowVSOutput;

uniform int msMetric;      // 0 3D, 1 ground, 2 city block, 3 rank
uniform int msPerBuilding; // 1: every vertex takes its building's weights
uniform sampler2D msBuildingTable; // RGBA: f_p, f_n, f_l, landmark
uniform int msTableWidth;
uniform int msBuildingCount; // rows of the table: larger indices have no building
uniform int msPrevMetric;
uniform int msPrevPerBuilding;
uniform sampler2D msPrevBuildingTable;
uniform int msPrevBuildingCount;

vec4 msBuildingRowOf(float buildingIndex, sampler2D table, int metric, int perBuilding, int count)
{
  // -1: no building (-1 must not round to building 0); -2 - k: no building,
  // the nearest building is k (the ground, which follows it under the rank
  // metric, where a distance in metres means nothing).
  int b = buildingIndex > -0.5 ? int(buildingIndex + 0.5) : -1;
  int nearest = buildingIndex < -1.5 ? int(-buildingIndex - 1.5) : -1;
  if (b < 0 && metric == 3)
    b = nearest;
  if (b >= 0 && b < count)
  {
    vec4 row = texelFetch(table, ivec2(b % msTableWidth, b / msTableWidth), 0);
    if (row.a > 0.5 || perBuilding == 1 || metric == 3)
      return vec4(row.rgb, 1.0);
  }
  if (metric == 3) // a point with no building to rank: all lines
    return vec4(0.0, 0.0, 1.0, 1.0);
  return vec4(0.0);
}

vec4 msBuildingRow(float buildingIndex)
{
  return msBuildingRowOf(buildingIndex, msBuildingTable, MS_METRIC, msPerBuilding, msBuildingCount);
}

vec4 msPrevBuildingRow(float buildingIndex)
{
  return msBuildingRowOf(
    buildingIndex, msPrevBuildingTable, MS_PREV_METRIC, msPrevPerBuilding, msPrevBuildingCount);
}
