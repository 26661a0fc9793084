// SPDX-License-Identifier: BSD-3-Clause
//VTK::System::Dec
//URBANLENS::Variant
// vtkPanoramaPass, the one draw: colour (plain, photograph or thematic)
// and the two G-buffers (SURFACES: and the surface numbers). Variants by
// preprocessor (PHOTOS, THEMATIC one of THEMATIC_OFF, THEMATIC_FACADE_RASTERS,
// THEMATIC_ARRAY, THEMATIC_PANORAMA_RASTER, SURFACES),
// not by uniform branches: a software rasterizer pays for every branch of
// every fragment.
in vec4 positionDepth;
flat in vec4 normalCamera;
flat in vec3 shade;
in vec2 uv;
flat in float layer;
uniform sampler2DArray photos;
uniform sampler2D thematicFrames;
uniform sampler2DArray thematicValues;
uniform sampler2D colorTable;
uniform vec2 thematicRange;
uniform sampler2D panoramaRaster;
// The tile's bottom-left pixel in the panorama (0, 0 without tiles).
uniform ivec2 tileOrigin;
in float value;
#if SURFACES
flat in float surface;
#endif
//VTK::Output::Dec
#if THEMATIC != THEMATIC_OFF
// A thematic value through the colour table; NaN (no data) as grey stripes,
// unlike any colour map.
vec3 ThematicColor(float v)
{
  if (isnan(v))
  {
    return mod(floor((gl_FragCoord.x + gl_FragCoord.y + float(tileOrigin.x + tileOrigin.y)) / 4.0), 2.0) < 1.0 ? vec3(0.42) : vec3(0.62);
  }
  float t = clamp((v - thematicRange.x) / (thematicRange.y - thematicRange.x), 0.0, 1.0);
  return texelFetch(colorTable, ivec2(int(t * 255.0 + 0.5), 0), 0).rgb;
}
#endif
void main()
{
  vec3 base = shade;
#if PHOTOS
  if (layer >= 0.0)
  {
    // Photographs already carry their light: shown as they are (wrap mode).
    base = texture(photos, vec3(fract(uv), layer)).rgb;
  }
#endif
#if THEMATIC == THEMATIC_ARRAY || THEMATIC == THEMATIC_PANORAMA_RASTER
#if THEMATIC == THEMATIC_ARRAY
  // A VTK array of the geometry, interpolated like any scalar.
  float thematicValue = value;
#else
  // One raster in panorama space: pixel for pixel.
  float thematicValue = texelFetch(panoramaRaster, ivec2(gl_FragCoord.xy) + tileOrigin, 0).r;
#endif
  base = ThematicColor(thematicValue);
#endif
#if THEMATIC == THEMATIC_FACADE_RASTERS
  {
    // The façade raster under this pixel, in the façade's own (u, v) frame,
    // where the pixel lies on the façade's plane (not a roof behind it).
    int c = int(normalCamera.w + 0.5);
    vec4 f0 = texelFetch(thematicFrames, ivec2(0, c), 0);
    vec4 f1 = texelFetch(thematicFrames, ivec2(1, c), 0);
    vec4 f2 = texelFetch(thematicFrames, ivec2(2, c), 0);
    vec4 f3 = texelFetch(thematicFrames, ivec2(3, c), 0);
    if (f2.w >= 0.0)
    {
      vec3 d = positionDepth.xyz - f0.xyz;
      float u = dot(d, f1.xyz);
      float v = dot(d, f2.xyz);
      float off = abs(dot(d, cross(f1.xyz, f2.xyz)));
      if (off < max(f3.z, 0.05) && u >= -1e-3 && u <= f0.w + 1e-3 && v >= -1e-3 && v <= f1.w + 1e-3)
      {
        ivec2 cell = ivec2(clamp(floor(u / f0.w * f3.x), 0.0, f3.x - 1.0), clamp(floor(v / f1.w * f3.y), 0.0, f3.y - 1.0));
        base = ThematicColor(texelFetch(thematicValues, ivec3(cell, int(f2.w + 0.5)), 0).r);
      }
    }
  }
#endif
  gl_FragData[0] = vec4(base, 1.0);
  gl_FragData[1] = vec4(positionDepth.xyz, normalCamera.w);
  gl_FragData[2] = vec4(normalCamera.xyz, positionDepth.w);
#if SURFACES
  gl_FragData[3] = vec4(surface, 0.0, 0.0, 1.0);
#endif
}
