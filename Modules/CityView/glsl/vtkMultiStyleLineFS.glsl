// Crease lines with partial visibility (Pan et al. 2013, Sec. 5): the line
// fragment is compared with the scene depth in a (2R+1)^2 neighbourhood, each
// comparison weighted by a Gaussian, so a line half hidden behind a building
// fades instead of flickering on and off; the result is weighted by the
// line style's proportion f_l. Inserted into VTK's polydata fragment shader
// of the crease lines by vtkMultiStylePass.
in vec3 msWeightsVSOutput;
uniform sampler2D msSceneDepth;
uniform vec2 msViewportOrigin;
uniform ivec2 msViewportSize;
uniform float msNear;
uniform float msFar;
uniform int msParallel;
uniform int msRadius;
uniform float msSigma;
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

float msLineVisibility()
{
  ivec2 centre = ivec2(gl_FragCoord.xy - msViewportOrigin);
  float zl = msEyeDepth(gl_FragCoord.z);
  float tolerance = msDepthTolerance * zl + msDepthOffset;
  float seen = 0.0;
  float total = 0.0;
  for (int dy = -msRadius; dy <= msRadius; ++dy)
  {
    for (int dx = -msRadius; dx <= msRadius; ++dx)
    {
      ivec2 q = clamp(centre + ivec2(dx, dy), ivec2(0), msViewportSize - ivec2(1));
      float zs = msEyeDepth(texelFetch(msSceneDepth, q, 0).r);
      float w = exp(-float(dx * dx + dy * dy) / (2.0 * msSigma * msSigma));
      seen += (zl <= zs + tolerance) ? w : 0.0;
      total += w;
    }
  }
  return seen / total;
}
