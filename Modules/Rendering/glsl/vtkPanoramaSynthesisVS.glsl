// SPDX-License-Identifier: BSD-3-Clause
//VTK::System::Dec
//URBANLENS::Variant
// vtkPanoramaPass, the one draw: every vertex belongs to one camera (its
// id is an attribute) and is projected by that camera's orthographic
// view-projection, fetched from the `cameras` texture (one row per camera:
// three rows of the world -> clip matrix, then viewport NDC x0, x1, near,
// far, then viewport NDC y0, y1), then squeezed into the camera's
// rectangle of the panorama (vtkMCOPCameraTable).
// Variants: GPU_CLIP (1 = the GPU clips to the camera's window), SURFACES
// (1 = the thematic surface's number goes to the fourth target).
in vec3 vertexMC;
in vec3 normalMC;
in vec4 colorMC;
in float cameraMC;
in vec2 uvMC;
in float layerMC;
in float valueMC;
#if SURFACES
in float surfaceMC;
flat out float surface;
#endif
uniform sampler2D cameras;
// The tile rendered: (x scale, y scale, x offset, y offset) from the whole
// panorama's normalized device coordinates to the tile's.
uniform vec4 tileMap;
out vec2 uv;
flat out float layer;
out float value;
// Few varyings: llvmpipe sets up every one for every triangle, and the
// triangles are many (one per camera that sees them).
out vec4 positionDepth; // world position, distance along the view
flat out vec4 normalCamera; // normal turned to the camera, camera id
flat out vec3 shade; // the face's lit colour (flat faces, directional lights)
void main()
{
  // A neighbour's vertex carries the camera id plus a quarter
  // (urbanlens::NeighbourCameraMark): it goes to the far half of the depth
  // range, the camera's own building to the near half, so that the own
  // building wins wherever both cover a pixel.
  int c = int(cameraMC + 0.5);
  bool neighbour = cameraMC - float(c) > 0.125;
  vec4 r0 = texelFetch(cameras, ivec2(0, c), 0);
  vec4 r1 = texelFetch(cameras, ivec2(1, c), 0);
  vec4 r2 = texelFetch(cameras, ivec2(2, c), 0);
  vec4 vp = texelFetch(cameras, ivec2(3, c), 0);
  vec2 vy = texelFetch(cameras, ivec2(4, c), 0).xy;
  vec4 p = vec4(vertexMC, 1.0);
  vec3 clip = vec3(dot(r0, p), dot(r1, p), dot(r2, p));
#if GPU_CLIP
  // Keep the camera's window only. (Culled geometry comes clipped to it:
  // a shader that merely writes gl_ClipDistance sends every triangle down
  // llvmpipe's clipping pipeline, enabled or not.)
  gl_ClipDistance[0] = clip.x + 1.0;
  gl_ClipDistance[1] = 1.0 - clip.x;
  // Rows of cameras lie one above the other: the window's top and bottom too.
  gl_ClipDistance[2] = clip.y + 1.0;
  gl_ClipDistance[3] = 1.0 - clip.y;
  // Near and far: the halved depth below no longer leaves the clip volume.
  gl_ClipDistance[4] = clip.z + 1.0;
  gl_ClipDistance[5] = 1.0 - clip.z;
#else
  // Clipped on the CPU, a corner on the window's edge may still come out a
  // rounding error beyond it, and llvmpipe would clip its whole batch.
  clip.xy = clamp(clip.xy, -1.0, 1.0);
#endif
  // Squeeze the camera's window into its rectangle. (Scale and offset, not
  // mix: a full-height camera keeps clip.y to the bit.)
  float y = clip.y * (0.5 * (vy.y - vy.x)) + 0.5 * (vy.y + vy.x);
  // A gap between the halves: rounding beyond near or far (depth clamping
  // keeps it) cannot bring the two together.
  float z = clamp(0.4995 * clip.z, -0.4995, 0.4995) + (neighbour ? 0.5005 : -0.5005);
  gl_Position = vec4(vec2(mix(vp.x, vp.y, 0.5 * (clip.x + 1.0)), y) * tileMap.xy + tileMap.zw, z, 1.0);
  positionDepth = vec4(vertexMC, 0.5 * (clip.z * (vp.w - vp.z) + vp.w + vp.z));
  vec3 viewDirection = normalize(r2.xyz);
  vec3 n = dot(normalMC, viewDirection) > 0.0 ? -normalMC : normalMC;
  normalCamera = vec4(n, float(c));
  // Head light (each façade is seen frontally, so it alone would give every
  // wall the same shade) plus a fixed sky light from the south-west, which
  // tells façades of different orientation apart.
  const vec3 sky = vec3(-0.48, -0.64, 0.6);
  shade = colorMC.rgb * (0.3 + 0.4 * max(dot(n, -viewDirection), 0.0) + 0.3 * max(dot(n, sky), 0.0));
  uv = uvMC;
  layer = layerMC;
  value = valueMC;
#if SURFACES
  surface = surfaceMC;
#endif
}
