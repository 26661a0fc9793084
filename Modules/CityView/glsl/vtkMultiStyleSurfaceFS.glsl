// SPDX-License-Identifier: BSD-3-Clause
// Blend of the three styles on building surfaces (Pan et al. 2013, Eq. 1):
// VTK's own Phong result, Gooch's cool-to-warm shading (Gooch et al. 1998)
// of the same diffuse colour, and the paper colour of the line style (the
// lines themselves are drawn afterwards). Inserted into VTK's polydata
// fragment shader by vtkMultiStylePass, after the lighting and textures,
// behind vtkMultiStyleWeightsFS.glsl.
uniform vec3 msCoolColor;
uniform vec3 msWarmColor;
uniform float msGoochAlpha;
uniform float msGoochBeta;
uniform vec3 msGoochLight; // towards Phong's key light, view coordinates
uniform vec3 msPaperColor;
uniform int msZoneView;    // 1: the zones' colours instead of the styles
uniform vec3 msZoneColor[3]; // Phong, Gooch, line zone (vtkMultiStylePass::GetZoneColor)

// The style weights of this fragment, normalised.
vec3 msNormalisedWeights()
{
  vec3 w = msStyleWeights();
  return w / max(w.x + w.y + w.z, 1e-6);
}

vec3 msBlend(vec3 phong, vec3 kd, vec3 n, vec3 w)
{
#if MS_ZONE_VIEW
  return w.x * msZoneColor[0] + w.y * msZoneColor[1] + w.z * msZoneColor[2];
#endif
  float t = 0.5 * (1.0 + dot(normalize(n), normalize(msGoochLight)));
  vec3 cool = msCoolColor + msGoochAlpha * kd;
  vec3 warm = msWarmColor + msGoochBeta * kd;
  vec3 gooch = clamp(t * warm + (1.0 - t) * cool, 0.0, 1.0);
  return w.x * phong + w.y * gooch + w.z * msPaperColor;
}
