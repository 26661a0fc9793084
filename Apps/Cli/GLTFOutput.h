// SPDX-License-Identifier: BSD-3-Clause
// `urbanlens export -o OUT.glb|OUT.gltf`: the city as glTF 2.0 for viewers
// outside VTK (f3d, Blender, browsers).
#ifndef GLTFOutput_h
#define GLTFOutput_h

#include <string>

class vtkDataArray;
class vtkPolyData;

/**
 * How the city view shades the surfaces (vtkMultiStylePass), for glTF's
 * per-vertex colours: each vertex gets, in the view's display colours,
 * f_p·base + f_n·Gooch(kd, n, light) + f_l·paper, with (f_p, f_n, f_l) its
 * StyleWeights (vtkFocusStyleWeights), base the surface's colour (the X3D
 * material's, else the palette's), kd = Diffuse·base the colour Gooch's
 * tones mix (VTK's diffuse colour), n the face normal turned towards Eye
 * (VTK shades two-sided faces by the side the camera sees) and
 * Gooch = clamp(t·(Warm + Beta·kd) + (1 - t)·(Cool + Alpha·kd)),
 * t = (1 + n·Light) / 2. Written linear, as glTF's COLOR_0 is.
 */
struct GLTFCityViewColours
{
  vtkDataArray* Weights = nullptr; // StyleWeights, 3 components per point of the triangles
  double Light[3] = { 0, 0, 1 };   // unit vector towards the key light, local frame
  double Eye[3] = { 0, 0, 0 };     // the camera's position, local frame
  double Cool[3] = { 0, 0, 0 }, Warm[3] = { 0, 0, 0 }, Paper[3] = { 1, 1, 1 };
  double Alpha = 0, Beta = 0, Diffuse = 1;
};

/**
 * The glTF 2.0 encoding of `triangles` (vtkCityGMLTriangulator's output of
 * the reader: cell arrays BuildingIndex and SurfaceType, field array
 * BuildingIds): one node per building, named by its gml:id, holding one mesh
 * with one triangle primitive per surface type, whose material has the
 * panorama's colour for that type (vtkUrbanLensPalette, converted to glTF's
 * linear base colour). Coordinates are the reader's local metres with glTF's
 * y up: (x, y, z) -> (x, z, -y). `binary` gives the .glb container, else the
 * .gltf JSON with its buffer inline (base64), one file either way. False with
 * `error` (one line) where there is nothing to encode.
 */
bool EncodeGLTF(vtkPolyData* triangles, bool binary, std::string& bytes, std::string& error);

/**
 * The same scene, coloured as the city view shades it: every primitive
 * gets the attributes COLOR_0 and NORMAL (n of GLTFCityViewColours, so
 * that viewers light the faces the way the colours were made for), its
 * material white (COLOR_0 is the colour; the surface type still names it).
 * The view's crease lines are no glTF surfaces and are not written.
 */
bool EncodeGLTF(vtkPolyData* triangles, const GLTFCityViewColours& colours, bool binary,
  std::string& bytes, std::string& error);

#endif
