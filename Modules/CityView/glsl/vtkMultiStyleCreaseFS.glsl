// SPDX-License-Identifier: BSD-3-Clause
// Crease lines drawn inside the surfaces (the single-pass wireframe of
// Baerentzen et al. 2006, with barycentric distances): each triangle's
// corners carry, per edge, 1 at the opposite corner and 0 on the edge where
// the edge is a crease, and 1 everywhere where it is not (expanded by the
// vertex shader from vtkCreaseLines' port 1). Interpolated, a marked edge's value over its screen-space
// gradient is the fragment's distance in pixels to that edge; an unmarked
// edge's value has no gradient and is never near. No line primitives: the
// line is as visible as the surface it lies on, so the surface's own depth
// test hides it behind other buildings. The derivatives are taken at the
// top of main, in uniform control flow. Inserted into VTK's polydata
// fragment shader of styled surfaces by vtkMultiStylePass.
in vec3 msCreaseEdgeVSOutput;
uniform int msCreaseLines;     // 0: no lines (hidden, or another line mode)
uniform float msLineHalfWidth; // pixels from the edge on each face
uniform vec3 msLineColor;

// Share of the pixel the line covers: 1 within the half-width, a one-pixel
// ramp beyond it.
float msCreaseCoverage(vec3 gx, vec3 gy)
{
  if (msCreaseLines == 0)
    return 0.0;
  vec3 g = sqrt(gx * gx + gy * gy);
  vec3 d = msCreaseEdgeVSOutput / max(g, vec3(1e-12));
  float nearest = min(d.x, min(d.y, d.z));
  return clamp(msLineHalfWidth + 0.5 - nearest, 0.0, 1.0);
}
