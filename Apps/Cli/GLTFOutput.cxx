// SPDX-License-Identifier: BSD-3-Clause
#include "GLTFOutput.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCityGMLBuildingReader.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUrbanLensPalette.h"

// Debian's libtinygltf-dev is a compiled library: the header alone, no
// TINYGLTF_IMPLEMENTATION here.
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <sstream>
#include <unordered_map>
#include <vector>

namespace
{
// glTF's base colour is linear; the palette's bytes are the sRGB the
// panorama shows.
double LinearOf(unsigned char byte)
{
  const double c = byte / 255.0;
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

template<typename T>
std::size_t Append(std::vector<unsigned char>& buffer, const std::vector<T>& values)
{
  const std::size_t offset = buffer.size();
  buffer.resize(offset + values.size() * sizeof(T));
  std::memcpy(buffer.data() + offset, values.data(), values.size() * sizeof(T));
  return offset;
}

int AddView(tinygltf::Model& model, std::size_t offset, std::size_t length, int target)
{
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = offset;
  view.byteLength = length;
  view.target = target;
  model.bufferViews.push_back(view);
  return static_cast<int>(model.bufferViews.size()) - 1;
}

// One building's triangles of one surface type, with their own points.
struct Primitive
{
  std::vector<float> Positions;
  std::vector<std::uint32_t> Indices;
  std::unordered_map<vtkIdType, std::uint32_t> Remap;
};
}

bool EncodeGLTF(vtkPolyData* triangles, bool binary, std::string& bytes, std::string& error)
{
  vtkDataArray* buildingIndex = triangles->GetCellData()->GetArray("BuildingIndex");
  vtkDataArray* surfaceType = triangles->GetCellData()->GetArray("SurfaceType");
  auto* ids =
    vtkStringArray::SafeDownCast(triangles->GetFieldData()->GetAbstractArray("BuildingIds"));
  if (!buildingIndex || !surfaceType || !ids)
  {
    error = "the model has no BuildingIndex, SurfaceType or BuildingIds array";
    return false;
  }
  const vtkIdType buildings = ids->GetNumberOfValues();
  // (building, surface type) -> its primitive, in building then type order.
  std::map<std::pair<vtkIdType, int>, Primitive> primitives;
  vtkCellArray* polys = triangles->GetPolys();
  vtkIdType npts;
  const vtkIdType* pts;
  vtkIdType cell = triangles->GetNumberOfVerts() + triangles->GetNumberOfLines();
  double p[3];
  for (polys->InitTraversal(); polys->GetNextCell(npts, pts); ++cell)
  {
    if (npts != 3)
      continue; // the triangulator makes only triangles
    const auto b = static_cast<vtkIdType>(buildingIndex->GetTuple1(cell));
    if (b < 0 || b >= buildings)
      continue;
    const int type = static_cast<int>(surfaceType->GetTuple1(cell));
    Primitive& primitive = primitives[{ b, type }];
    for (int k = 0; k < 3; ++k)
    {
      auto found = primitive.Remap.find(pts[k]);
      if (found == primitive.Remap.end())
      {
        const auto index = static_cast<std::uint32_t>(primitive.Positions.size() / 3);
        found = primitive.Remap.emplace(pts[k], index).first;
        triangles->GetPoint(pts[k], p);
        primitive.Positions.insert(primitive.Positions.end(),
          { static_cast<float>(p[0]), static_cast<float>(p[2]), static_cast<float>(-p[1]) });
      }
      primitive.Indices.push_back(found->second);
    }
  }
  if (primitives.empty())
  {
    error = "the model has no triangles to export";
    return false;
  }

  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "UrbanLens";
  model.buffers.resize(1);
  std::vector<unsigned char>& buffer = model.buffers[0].data;
  // One material per surface type that occurs, named as the reader names it.
  std::map<int, int> materialOf;
  for (const auto& entry : primitives)
    materialOf.emplace(entry.first.second, 0);
  for (auto& entry : materialOf)
  {
    unsigned char rgb[3];
    vtkUrbanLensPalette::GetSurfaceColor(entry.first, rgb);
    tinygltf::Material material;
    material.name = vtkCityGMLBuildingReader::GetSurfaceTypeName(entry.first);
    material.pbrMetallicRoughness.baseColorFactor = { LinearOf(rgb[0]), LinearOf(rgb[1]),
      LinearOf(rgb[2]), 1.0 };
    material.pbrMetallicRoughness.metallicFactor = 0.0;
    material.pbrMetallicRoughness.roughnessFactor = 1.0;
    // CityGML rings are wound either way: no face may vanish from behind.
    material.doubleSided = true;
    entry.second = static_cast<int>(model.materials.size());
    model.materials.push_back(material);
  }

  model.meshes.resize(buildings);
  for (const auto& entry : primitives)
  {
    const Primitive& primitive = entry.second;
    float low[3] = { std::numeric_limits<float>::max(), std::numeric_limits<float>::max(),
      std::numeric_limits<float>::max() };
    float high[3] = { -low[0], -low[1], -low[2] };
    for (std::size_t i = 0; i < primitive.Positions.size(); ++i)
    {
      low[i % 3] = std::min(low[i % 3], primitive.Positions[i]);
      high[i % 3] = std::max(high[i % 3], primitive.Positions[i]);
    }
    tinygltf::Accessor positions;
    positions.bufferView = AddView(model, Append(buffer, primitive.Positions),
      primitive.Positions.size() * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER);
    positions.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    positions.type = TINYGLTF_TYPE_VEC3;
    positions.count = primitive.Positions.size() / 3;
    positions.minValues = { low[0], low[1], low[2] };
    positions.maxValues = { high[0], high[1], high[2] };
    model.accessors.push_back(positions);
    tinygltf::Accessor indices;
    indices.bufferView = AddView(model, Append(buffer, primitive.Indices),
      primitive.Indices.size() * sizeof(std::uint32_t), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    indices.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    indices.type = TINYGLTF_TYPE_SCALAR;
    indices.count = primitive.Indices.size();
    model.accessors.push_back(indices);
    tinygltf::Primitive triangleList;
    triangleList.attributes["POSITION"] = static_cast<int>(model.accessors.size()) - 2;
    triangleList.indices = static_cast<int>(model.accessors.size()) - 1;
    triangleList.material = materialOf[entry.first.second];
    triangleList.mode = TINYGLTF_MODE_TRIANGLES;
    model.meshes[entry.first.first].primitives.push_back(triangleList);
  }

  tinygltf::Scene scene;
  for (vtkIdType b = 0; b < buildings; ++b)
  {
    tinygltf::Node node;
    node.name = ids->GetValue(b);
    // A building whose polygons all degenerated keeps its node, without mesh
    // (glTF forbids a mesh without primitives).
    if (!model.meshes[b].primitives.empty())
    {
      model.meshes[b].name = node.name;
      node.mesh = static_cast<int>(b);
    }
    scene.nodes.push_back(static_cast<int>(model.nodes.size()));
    model.nodes.push_back(node);
  }
  // Meshes are indexed by building: drop the empty ones, renumbering nodes.
  std::vector<int> newIndex(model.meshes.size(), -1);
  std::vector<tinygltf::Mesh> kept;
  for (std::size_t m = 0; m < model.meshes.size(); ++m)
    if (!model.meshes[m].primitives.empty())
    {
      newIndex[m] = static_cast<int>(kept.size());
      kept.push_back(model.meshes[m]);
    }
  model.meshes = kept;
  for (tinygltf::Node& node : model.nodes)
    if (node.mesh >= 0)
      node.mesh = newIndex[node.mesh];
  model.scenes.push_back(scene);
  model.defaultScene = 0;

  std::ostringstream out;
  tinygltf::TinyGLTF gltf;
  if (!gltf.WriteGltfSceneToStream(&model, out, false, binary))
  {
    error = "cannot encode the glTF";
    return false;
  }
  bytes = out.str();
  return true;
}
