// SPDX-License-Identifier: BSD-3-Clause
// `urbanlens export -o OUT.glb|OUT.gltf`: the city as glTF 2.0 for viewers
// outside VTK (f3d, Blender, browsers).
#ifndef GLTFOutput_h
#define GLTFOutput_h

#include <string>

class vtkPolyData;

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

#endif
