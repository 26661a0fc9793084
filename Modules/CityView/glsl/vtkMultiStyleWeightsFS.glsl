// SPDX-License-Identifier: BSD-3-Clause
// Style weights of a fragment (Pan et al. 2013, Eq. 2 and 3) from the
// distance of its interpolated model position to the focus points, or its
// building's row of the per-building table where that applies (see
// vtkMultiStyleWeightsVS.glsl). Inserted into VTK's polydata fragment
// shaders of the surfaces and the lines by vtkMultiStylePass; the C++
// oracle is urbanlens::CombineFoci (FocusZones.cxx).
in vec3 msPositionVSOutput;
in vec4 msRowVSOutput;

uniform vec3 msFocus[16];
uniform int msFocusCount;
uniform int msMetric;     // 0 3D, 1 ground, 2 city block, 3 rank
uniform int msMultiFocus; // 0 nearest focus, 1 inverse distance beyond d0, 2 the paper's Eq. 3
uniform vec3 msZones;     // d0 < d1 < d2
uniform int msFixed;      // 1: every fragment takes msFixedWeights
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

vec3 msStyleWeights()
{
  if (msFixed == 1)
    return msFixedWeights;
  if (msRowVSOutput.w > 0.5)
    return msRowVSOutput.xyz;
  if (msFocusCount <= 0)
    return vec3(0.0, 0.0, 1.0);
  vec3 p = msPositionVSOutput;
  if (msMultiFocus == 0)
  {
    float d = msDistance(p, msFocus[0]);
    for (int i = 1; i < msFocusCount; ++i)
      d = min(d, msDistance(p, msFocus[i]));
    return msZoneWeights(d);
  }
  vec3 sum = vec3(0.0);
  if (msMultiFocus == 2)
  {
    float total = 0.0;
    for (int i = 0; i < msFocusCount; ++i)
      total += msDistance(p, msFocus[i]);
    for (int i = 0; i < msFocusCount; ++i)
    {
      float d = msDistance(p, msFocus[i]);
      float w = total > 0.0 ? d / total : 1.0 / float(msFocusCount);
      sum += w * msZoneWeights(d);
    }
    return sum;
  }
  float total = 0.0;
  for (int i = 0; i < msFocusCount; ++i)
  {
    float d = msDistance(p, msFocus[i]);
    float e = d - msZones.x; // the distance beyond this focus's Phong zone
    if (e <= 0.0)            // inside d0 of this focus: fully Phong (Eq. 2)
      return vec3(1.0, 0.0, 0.0);
    sum += msZoneWeights(d) / e;
    total += 1.0 / e;
  }
  return sum / total;
}
