// SPDX-License-Identifier: BSD-3-Clause
// Style weights of a vertex (Pan et al. 2013, Eq. 2 and 3) from its distance
// to the focus points, or from its building's row of the per-building table
// (landmarks, per-building composition, rank metric). Declarations and
// functions inserted into VTK's polydata vertex shader by vtkMultiStylePass;
// the C++ oracle is vtkFocusStyleWeights.
in float styleBuildingIndex;
out vec3 msWeightsVSOutput;

uniform vec3 msFocus[16];
uniform int msFocusCount;
uniform int msMetric;      // 0 3D, 1 ground, 2 city block, 3 rank
uniform int msPerBuilding; // 1: every vertex takes its building's weights
uniform int msMultiFocus;  // 0 nearest focus, 1 inverse-distance weights
uniform vec3 msZones;      // d0 < d1 < d2
uniform sampler2D msBuildingTable; // RGBA: f_p, f_n, f_l, landmark
uniform int msTableWidth;
uniform int msBuildingCount; // rows of the table: larger indices have no building
uniform int msFixed;       // 1: every vertex takes msFixedWeights
uniform vec3 msFixedWeights;

vec3 msZoneWeights(float d)
{
  if (d <= msZones.x)
    return vec3(1.0, 0.0, 0.0);
  if (d <= msZones.y)
  {
    float t = (d - msZones.x) / (msZones.y - msZones.x);
    return vec3(1.0 - t, t, 0.0);
  }
  if (d <= msZones.z)
  {
    float t = (d - msZones.y) / (msZones.z - msZones.y);
    return vec3(0.0, 1.0 - t, t);
  }
  return vec3(0.0, 0.0, 1.0);
}

float msDistance(vec3 p, vec3 f)
{
  vec3 d = p - f;
  if (msMetric == 1)
    return length(d.xy);
  if (msMetric == 2)
    return abs(d.x) + abs(d.y);
  return length(d);
}

vec3 msStyleWeights(vec3 p, float buildingIndex)
{
  if (msFixed == 1)
    return msFixedWeights;
  // -1 (no building, e.g. the ground) must not round to building 0.
  int b = buildingIndex > -0.5 ? int(buildingIndex + 0.5) : -1;
  if (b >= 0 && b < msBuildingCount)
  {
    vec4 row = texelFetch(msBuildingTable, ivec2(b % msTableWidth, b / msTableWidth), 0);
    if (row.a > 0.5 || msPerBuilding == 1 || msMetric == 3)
      return row.rgb;
  }
  if (msFocusCount <= 0)
    return vec3(0.0, 0.0, 1.0);
  if (msMultiFocus == 0)
  {
    float d = msDistance(p, msFocus[0]);
    for (int i = 1; i < msFocusCount; ++i)
      d = min(d, msDistance(p, msFocus[i]));
    return msZoneWeights(d);
  }
  vec3 sum = vec3(0.0);
  float total = 0.0;
  for (int i = 0; i < msFocusCount; ++i)
  {
    float d = msDistance(p, msFocus[i]);
    if (d <= 0.0)
      return msZoneWeights(0.0);
    sum += msZoneWeights(d) / d;
    total += 1.0 / d;
  }
  return sum / total;
}
