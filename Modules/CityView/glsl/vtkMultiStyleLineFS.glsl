// SPDX-License-Identifier: BSD-3-Clause
// Crease lines with partial visibility (Pan et al. 2013, Sec. 5): the line
// fragment is compared with the scene depth in a (2R+1)^2 neighbourhood, each
// comparison weighted by a Gaussian, so a line half hidden behind a building
// fades instead of flickering on and off; the result is weighted by the
// line style's proportion f_l. Inserted into VTK's polydata fragment shader
// of the crease lines by vtkMultiStylePass, behind vtkMultiStyleWeightsFS.glsl.
uniform sampler2D msSceneDepth;
uniform vec2 msViewportOrigin;
uniform ivec2 msViewportSize;
uniform float msNear;
uniform float msFar;
uniform int msParallel;
uniform int msRadius;
uniform float msKernel[289]; // Gaussian weights of the (2R+1)^2 neighbourhood, summing to 1
uniform float msDepthTolerance; // relative to the eye distance
uniform float msDepthOffset;    // metres
uniform vec3 msLineColor;
uniform int msZoneView;

float msEyeDepth(float z)
{
  if (msParallel == 1)
    return msNear + z * (msFar - msNear);
  float ndc = 2.0 * z - 1.0;
  return 2.0 * msNear * msFar / (msFar + msNear - ndc * (msFar - msNear));
}

// Window depth of an eye distance (the inverse of msEyeDepth).
float msWindowDepth(float ze)
{
  if (msParallel == 1)
    return (ze - msNear) / (msFar - msNear);
  float ndc = (msFar + msNear - 2.0 * msNear * msFar / ze) / (msFar - msNear);
  return 0.5 * (ndc + 1.0);
}

// 1 where no scene sample at pixel q is nearer than the threshold: the
// comparison is made in window depth, converted once per fragment.
float msInFront(ivec2 q, float threshold)
{
  q = clamp(q, ivec2(0), msViewportSize - ivec2(1));
  return texelFetch(msSceneDepth, q, 0).r >= threshold ? 1.0 : 0.0;
}

float msLineVisibility()
{
  ivec2 centre = ivec2(gl_FragCoord.xy - msViewportOrigin);
  float zl = msEyeDepth(gl_FragCoord.z);
  // A sample hides the line when it is nearer than the line by more than the
  // tolerance (the lines lie on the surfaces' edges).
  float threshold = msWindowDepth(max(zl - (msDepthTolerance * zl + msDepthOffset), msNear));
  // The centre and the four corners first: where they agree, the whole
  // neighbourhood does too (but for occluders thinner than it), and most
  // line fragments are far from an occluder's edge.
  int r = msRadius;
  float agree = msInFront(centre, threshold) + msInFront(centre + ivec2(-r, -r), threshold) +
    msInFront(centre + ivec2(r, -r), threshold) + msInFront(centre + ivec2(-r, r), threshold) +
    msInFront(centre + ivec2(r, r), threshold);
  if (agree == 0.0 || agree == 5.0)
    return agree / 5.0;
  float seen = 0.0;
  int k = 0;
  for (int dy = -r; dy <= r; ++dy)
  {
    for (int dx = -r; dx <= r; ++dx)
    {
      seen += msKernel[k] * msInFront(centre + ivec2(dx, dy), threshold);
      ++k;
    }
  }
  return seen;
}
