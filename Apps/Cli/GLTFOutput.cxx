// SPDX-License-Identifier: BSD-3-Clause
#include "GLTFOutput.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCityGMLBuildingReader.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkMath.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"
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
#include <tuple>
#include <unordered_map>
#include <vector>

namespace
{
// glTF's base colour is linear; the palette's bytes are the sRGB the
// panorama shows.
double LinearOf(double c)
{
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

double LinearOf(unsigned char byte)
{
  return LinearOf(byte / 255.0);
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
  std::vector<float> Positions, Colors, Normals;
  std::vector<std::uint32_t> Indices;
  std::unordered_map<vtkIdType, std::uint32_t> Remap;
  // With per-face normals a point is one vertex per normal it gets.
  std::map<std::tuple<vtkIdType, long, long, long>, std::uint32_t> ShadedRemap;
};

// What the city view's pass shades a vertex (vtkMultiStyleSurfaceFS.glsl's
// msBlend, the Phong term being the unlit base colour), in display colours.
void CityViewColour(const GLTFCityViewColours& c, const double base[3], const double weights[3],
  const double n[3], double rgb[3])
{
  double w[3] = { weights[0], weights[1], weights[2] };
  const double sum = std::max(w[0] + w[1] + w[2], 1e-6);
  const double t = 0.5 * (1.0 + n[0] * c.Light[0] + n[1] * c.Light[1] + n[2] * c.Light[2]);
  for (int k = 0; k < 3; ++k)
  {
    const double kd = c.Diffuse * base[k];
    const double cool = c.Cool[k] + c.Alpha * kd, warm = c.Warm[k] + c.Beta * kd;
    const double gooch = std::min(1.0, std::max(0.0, t * warm + (1.0 - t) * cool));
    rgb[k] = (w[0] * base[k] + w[1] * gooch + w[2] * c.Paper[k]) / sum;
  }
}

bool Encode(vtkPolyData* triangles, const GLTFCityViewColours* colours, bool binary,
  std::string& bytes, std::string& error)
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
  auto* material =
    vtkUnsignedCharArray::SafeDownCast(triangles->GetCellData()->GetArray("MaterialColor"));
  if (colours &&
    (!colours->Weights || colours->Weights->GetNumberOfComponents() != 3 ||
      colours->Weights->GetNumberOfTuples() != triangles->GetNumberOfPoints()))
  {
    error = "the city view's style weights do not match the triangles";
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
    if (colours)
    {
      // The face's normal, turned to the side the view's camera sees.
      double q[3][3], n[3], centre[3] = { 0, 0, 0 }, e1[3], e2[3];
      for (int k = 0; k < 3; ++k)
      {
        triangles->GetPoint(pts[k], q[k]);
        for (int i = 0; i < 3; ++i)
          centre[i] += q[k][i] / 3.0;
      }
      vtkMath::Subtract(q[1], q[0], e1);
      vtkMath::Subtract(q[2], q[0], e2);
      vtkMath::Cross(e1, e2, n);
      if (vtkMath::Normalize(n) <= 0.0)
      {
        n[0] = n[1] = 0.0;
        n[2] = 1.0;
      }
      double toEye[3];
      vtkMath::Subtract(colours->Eye, centre, toEye);
      if (vtkMath::Dot(n, toEye) < 0.0)
        vtkMath::MultiplyScalar(n, -1.0);
      double base[3];
      unsigned char rgb[3];
      if (material && material->GetNumberOfComponents() == 4 &&
        material->GetTypedComponent(cell, 3) > 0)
        for (int i = 0; i < 3; ++i)
          rgb[i] = material->GetTypedComponent(cell, i);
      else
        vtkUrbanLensPalette::GetSurfaceColor(type, rgb);
      for (int i = 0; i < 3; ++i)
        base[i] = rgb[i] / 255.0;
      const auto key = [&](vtkIdType id) {
        return std::make_tuple(
          id, std::lround(n[0] * 1e6), std::lround(n[1] * 1e6), std::lround(n[2] * 1e6));
      };
      for (int k = 0; k < 3; ++k)
      {
        auto found = primitive.ShadedRemap.find(key(pts[k]));
        if (found == primitive.ShadedRemap.end())
        {
          const auto index = static_cast<std::uint32_t>(primitive.Positions.size() / 3);
          found = primitive.ShadedRemap.emplace(key(pts[k]), index).first;
          primitive.Positions.insert(primitive.Positions.end(),
            { static_cast<float>(q[k][0]), static_cast<float>(q[k][2]),
              static_cast<float>(-q[k][1]) });
          primitive.Normals.insert(primitive.Normals.end(),
            { static_cast<float>(n[0]), static_cast<float>(n[2]), static_cast<float>(-n[1]) });
          double weights[3], shaded[3];
          colours->Weights->GetTuple(pts[k], weights);
          CityViewColour(*colours, base, weights, n, shaded);
          for (int i = 0; i < 3; ++i)
            primitive.Colors.push_back(static_cast<float>(LinearOf(shaded[i])));
        }
        primitive.Indices.push_back(found->second);
      }
      continue;
    }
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
    // Coloured per vertex: COLOR_0 times a white factor.
    if (colours)
      material.pbrMetallicRoughness.baseColorFactor = { 1.0, 1.0, 1.0, 1.0 };
    else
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
    if (colours)
    {
      for (const auto& attribute : { std::make_pair("COLOR_0", &primitive.Colors),
             std::make_pair("NORMAL", &primitive.Normals) })
      {
        const std::vector<float>& values = *attribute.second;
        tinygltf::Accessor accessor;
        accessor.bufferView = AddView(model, Append(buffer, values), values.size() * sizeof(float),
          TINYGLTF_TARGET_ARRAY_BUFFER);
        accessor.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
        accessor.type = TINYGLTF_TYPE_VEC3;
        accessor.count = values.size() / 3;
        model.accessors.push_back(accessor);
        triangleList.attributes[attribute.first] = static_cast<int>(model.accessors.size()) - 1;
      }
    }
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
}

bool EncodeGLTF(vtkPolyData* triangles, bool binary, std::string& bytes, std::string& error)
{
  return Encode(triangles, nullptr, binary, bytes, error);
}

bool EncodeGLTF(vtkPolyData* triangles, const GLTFCityViewColours& colours, bool binary,
  std::string& bytes, std::string& error)
{
  return Encode(triangles, &colours, binary, bytes, error);
}
