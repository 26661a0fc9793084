// SPDX-License-Identifier: BSD-3-Clause
//VTK::System::Dec
//URBANLENS::Variant
// vtkPanoramaStylization, one full-panorama quad per stage (STAGE):
// 1 edges from the G-buffers (SURFACES 1: also where the thematic surface
// changes), 2 XDoG's horizontal blur of the luminance
// (both Gaussians at once), 3 XDoG's vertical blur and soft threshold.
// Pixels are addressed with texelFetch: the output has the panorama's size.
in vec2 texCoord;
uniform sampler2D colorTexture;    // RGBA8, alpha 0 on background
uniform sampler2D positionTexture; // xyz, camera id
uniform sampler2D normalTexture;   // normal, depth
uniform sampler2D surfaceTexture;  // SURFACES: the surface number (r)
uniform sampler2D blurTexture;     // STAGE 3: both horizontal blurs (r, g)
uniform ivec2 size;
uniform float depthThreshold;
uniform float normalCosine;
uniform vec3 edgeColor;
uniform float sigma;
uniform float sigmaK;
uniform int radius;
uniform float sharpness;
uniform float epsilon;
uniform float phi;
uniform float colorMix;
//VTK::Output::Dec

float Luminance(vec3 c)
{
  return dot(c, vec3(0.299, 0.587, 0.114));
}

void main()
{
  // texCoord is at the pixel centre: (p + 0.5) / size.
  ivec2 p = ivec2(floor(texCoord * vec2(size)));
#if STAGE == 1
  vec4 c = texelFetch(colorTexture, p, 0);
  if (c.a == 0.0)
  {
    gl_FragData[0] = c;
    return;
  }
  // The float targets of background pixels are undefined: only covered
  // neighbours are compared.
  float camera = texelFetch(positionTexture, p, 0).w;
  vec4 nd = texelFetch(normalTexture, p, 0);
#if SURFACES
  float surface = texelFetch(surfaceTexture, p, 0).r;
#endif
  bool edge = false;
  for (int i = 0; i < 4; ++i)
  {
    ivec2 q = p + (i == 0 ? ivec2(1, 0) : i == 1 ? ivec2(-1, 0) : i == 2 ? ivec2(0, 1) : ivec2(0, -1));
    if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size)))
      continue;
    if (texelFetch(colorTexture, q, 0).a == 0.0 || texelFetch(positionTexture, q, 0).w != camera)
    {
      edge = true;
      break;
    }
    vec4 ndq = texelFetch(normalTexture, q, 0);
    if (abs(ndq.w - nd.w) > depthThreshold || dot(ndq.xyz, nd.xyz) < normalCosine)
    {
      edge = true;
      break;
    }
#if SURFACES
    if (texelFetch(surfaceTexture, q, 0).r != surface)
    {
      edge = true;
      break;
    }
#endif
  }
  gl_FragData[0] = edge ? vec4(edgeColor, c.a) : c;
#elif STAGE == 2
  float a = 0.0, b = 0.0, wa = 0.0, wb = 0.0;
  for (int x = -radius; x <= radius; ++x)
  {
    float l = Luminance(texelFetch(colorTexture, ivec2(clamp(p.x + x, 0, size.x - 1), p.y), 0).rgb);
    float ga = exp(-float(x * x) / (2.0 * sigma * sigma));
    float gb = exp(-float(x * x) / (2.0 * sigmaK * sigmaK));
    a += ga * l;
    b += gb * l;
    wa += ga;
    wb += gb;
  }
  gl_FragData[0] = vec4(a / wa, b / wb, 0.0, 1.0);
#elif STAGE == 3
  vec4 c = texelFetch(colorTexture, p, 0);
  if (c.a == 0.0)
  {
    gl_FragData[0] = c;
    return;
  }
  float a = 0.0, b = 0.0, wa = 0.0, wb = 0.0;
  for (int y = -radius; y <= radius; ++y)
  {
    vec2 h = texelFetch(blurTexture, ivec2(p.x, clamp(p.y + y, 0, size.y - 1)), 0).rg;
    float ga = exp(-float(y * y) / (2.0 * sigma * sigma));
    float gb = exp(-float(y * y) / (2.0 * sigmaK * sigmaK));
    a += ga * h.r;
    b += gb * h.g;
    wa += ga;
    wb += gb;
  }
  float s = (1.0 + sharpness) * (a / wa) - sharpness * (b / wb);
  float t = s >= epsilon ? 1.0 : 1.0 + tanh(phi * (s - epsilon));
  gl_FragData[0] = vec4(mix(vec3(t), c.rgb * t, colorMix), c.a);
#endif
}
