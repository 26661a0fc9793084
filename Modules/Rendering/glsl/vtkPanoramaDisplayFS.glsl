// SPDX-License-Identifier: BSD-3-Clause
//VTK::System::Dec
//URBANLENS::Variant
// vtkPanoramaDisplayPass: shows the colour target in the viewport (zoomed
// and panned by `window`) and, on the GPU, marks which pixels' G-buffer
// positions lie inside the detail camera's view frustum (Pasewaldt et al.
// 2013, sec. 3.3): the rest is washed out. Variants: FRUSTUM, MARKERS.
in vec2 texCoord;
uniform sampler2D colorTexture;
uniform sampler2D positionTexture;
// The panorama's share of each texture (the pass's targets may be larger
// than the panorama they hold: kept from a larger one).
uniform vec2 colorScale;
uniform vec2 positionScale;
uniform vec4 window;
uniform vec3 background;
uniform mat4 frustum;
uniform vec3 frustumColor;
uniform int markerCount;
uniform vec4 markers[256]; // segments (x0, y0, x1, y1) in panorama pixels
uniform vec2 panoramaSize;
uniform float markerWidth; // in panorama pixels
//VTK::Output::Dec
void main()
{
  vec2 tc = window.xy + texCoord * window.zw;
  if (any(lessThan(tc, vec2(0.0))) || any(greaterThan(tc, vec2(1.0))))
  {
    gl_FragData[0] = vec4(background, 1.0);
    return;
  }
  vec4 color = texture(colorTexture, tc * colorScale);
  vec3 c = color.rgb;
#if FRUSTUM
  {
    // Pixels outside the frustum are washed out; those inside keep their
    // true colours, so that thematic values still read against the legend.
    // Background pixels (alpha 0) have no position.
    vec4 p = texture(positionTexture, tc * positionScale);
    if (color.a > 0.5)
    {
      vec4 q = frustum * vec4(p.xyz, 1.0);
      if (!(q.w > 0.0 && all(lessThanEqual(abs(q.xyz), vec3(q.w)))))
      {
        c = mix(c, frustumColor, 0.6);
      }
    }
  }
#endif
#if MARKERS
  // Measurement overlays: segments drawn over the panorama.
  vec2 px = tc * panoramaSize;
  for (int i = 0; i < markerCount; ++i)
  {
    vec2 a = markers[i].xy, b = markers[i].zw, ab = b - a;
    float t = dot(ab, ab) > 0.0 ? clamp(dot(px - a, ab) / dot(ab, ab), 0.0, 1.0) : 0.0;
    if (length(px - (a + t * ab)) <= markerWidth)
    {
      c = vec3(0.85, 0.1, 0.1);
    }
  }
#endif
  gl_FragData[0] = vec4(c, 1.0);
}
