// SPDX-License-Identifier: BSD-3-Clause
// Style weights of a fragment (Pan et al. 2013, Eq. 2 and 3) from the
// distance of its interpolated model position to the focus points, or its
// building's row of the per-building table where that applies (see
// vtkMultiStyleWeightsVS.glsl). Inserted into VTK's polydata fragment
// shaders of the surfaces and the lines by vtkMultiStylePass; the C++
// oracle is urbanlens::CombineFoci (FocusZones.cxx). During a focus
// transition (msTransition < 1) the weights of the previous focus settings
// (msPrev*) blend into the new ones: Eq. 1 is linear in the weights, so the
// picture blends as the weights do, per fragment.
in vec3 msPositionVSOutput;
flat in vec4 msRowVSOutput;
flat in vec4 msPrevRowVSOutput;

uniform vec3 msFocus[16];
uniform int msFocusCount;
uniform int msMetric;     // 0 3D, 1 ground, 2 city block, 3 rank
uniform int msMultiFocus; // 0 nearest focus, 1 inverse distance beyond d0, 2 the paper's Eq. 3
uniform vec3 msZones;     // d0 < d1 < d2
uniform int msFixed;      // 1: every fragment takes msFixedWeights
uniform vec3 msFixedWeights;
uniform vec3 msPrevFocus[16];
uniform int msPrevFocusCount;
uniform int msPrevMetric;
uniform int msPrevMultiFocus;
uniform vec3 msPrevZones;
uniform float msTransition; // 0: the previous focus, 1: the current one (no transition)

vec3 msZoneWeights(float d, vec3 zones)
{
  if (d <= zones.x)
    return vec3(1.0, 0.0, 0.0);
  if (d <= zones.y)
  {
    float t = (d - zones.x) / (zones.y - zones.x);
    return vec3(1.0 - t, t, 0.0);
  }
  if (d <= zones.z)
  {
    float t = (d - zones.y) / (zones.z - zones.y);
    return vec3(0.0, 1.0 - t, t);
  }
  return vec3(0.0, 0.0, 1.0);
}

float msDistance(vec3 p, vec3 f, int metric)
{
  vec3 d = p - f;
  if (metric == 1)
    return length(d.xy);
  if (metric == 2)
    return abs(d.x) + abs(d.y);
  return length(d);
}

// Focus i of the current (or, with `prev`, the previous) settings.
vec3 msFocusPoint(bool prev, int i)
{
  return prev ? msPrevFocus[i] : msFocus[i];
}

vec3 msWeightsOf(bool prev, vec4 row, int count, int metric, int multiFocus, vec3 zones)
{
  if (row.w > 0.5)
    return row.xyz;
  if (count <= 0)
    return vec3(0.0, 0.0, 1.0);
  vec3 p = msPositionVSOutput;
  if (multiFocus == 0)
  {
    float d = msDistance(p, msFocusPoint(prev, 0), metric);
    for (int i = 1; i < count; ++i)
      d = min(d, msDistance(p, msFocusPoint(prev, i), metric));
    return msZoneWeights(d, zones);
  }
  vec3 sum = vec3(0.0);
  if (multiFocus == 2)
  {
    float total = 0.0;
    for (int i = 0; i < count; ++i)
      total += msDistance(p, msFocusPoint(prev, i), metric);
    for (int i = 0; i < count; ++i)
    {
      float d = msDistance(p, msFocusPoint(prev, i), metric);
      float w = total > 0.0 ? d / total : 1.0 / float(count);
      sum += w * msZoneWeights(d, zones);
    }
    return sum;
  }
  float total = 0.0;
  for (int i = 0; i < count; ++i)
  {
    float d = msDistance(p, msFocusPoint(prev, i), metric);
    float e = d - zones.x; // the distance beyond this focus's Phong zone
    if (e <= 0.0)          // inside d0 of this focus: fully Phong (Eq. 2)
      return vec3(1.0, 0.0, 0.0);
    sum += msZoneWeights(d, zones) / e;
    total += 1.0 / e;
  }
  return sum / total;
}

// MS_FIXED, MS_TRANSITION, MS_METRIC, MS_MULTI_FOCUS, MS_PREV_METRIC and
// MS_PREV_MULTI_FOCUS are #defines of the pass: the settings as constants,
// so that the compiler drops the branches not taken (a software rasteriser
// runs both sides of a branch on a uniform for every fragment).
vec3 msStyleWeights()
{
#if MS_FIXED
  return msFixedWeights;
#else
  vec3 w = msWeightsOf(false, msRowVSOutput, msFocusCount, MS_METRIC, MS_MULTI_FOCUS, msZones);
#if MS_TRANSITION
  w = mix(msWeightsOf(true, msPrevRowVSOutput, msPrevFocusCount, MS_PREV_METRIC,
            MS_PREV_MULTI_FOCUS, msPrevZones),
    w, msTransition);
#endif
  return w;
#endif
}
