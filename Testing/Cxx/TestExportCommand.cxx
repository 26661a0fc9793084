// SPDX-License-Identifier: BSD-3-Clause
// `urbanlens export` and `panorama -o OUT.vti` read back by VTK's own XML
// readers: every array of the reader's output (or of the panorama) must come
// back, with the same values, in the layout each format promises.
#include "UrbanLensCli.h"

#include "vtkActor.h"
#include "vtkAlgorithmOutput.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCityGMLBuildingReader.h"
#include "vtkCityGMLTriangulator.h"
#include "vtkCityView.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkDataObjectTreeIterator.h"
#include "vtkFieldData.h"
#include "vtkFocusStyleWeights.h"
#include "vtkGLTFDocumentLoader.h"
#include "vtkGLTFReader.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkMultiStylePass.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStringArray.h"
#include "vtkUrbanLensPalette.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLMultiBlockDataReader.h"
#include "vtkXMLPartitionedDataSetCollectionReader.h"
#include "vtkXMLPolyDataReader.h"
#include "vtksys/Directory.hxx"
#include "vtksys/SystemTools.hxx"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

using namespace urbanlens_test;

namespace
{
const char* Berlin = "berlin_open_data_sample_data.citygml";
const char* Focus = "BLDG_0003000e002837ee"; // a building amid the Berlin sample

std::string Temp(const std::string& name)
{
  return std::string(URBANLENS_TEMP_DIR) + "/export_" + name;
}

// The model read in this process: the oracle the files are compared with.
vtkSmartPointer<vtkPolyData> ReadModel(const std::string& file)
{
  vtkNew<vtkCityGMLBuildingReader> reader;
  reader->SetFileName((std::string(URBANLENS_DATA_DIR) + "/" + file).c_str());
  reader->Update();
  return reader->GetOutput();
}

// Values (components, or strings) of the abstract arrays that differ; NaN equals NaN.
long long Differences(vtkAbstractArray* x, vtkAbstractArray* y, vtkIdType xOffset = 0)
{
  long long differ = 0;
  auto* sx = vtkStringArray::SafeDownCast(x);
  auto* sy = vtkStringArray::SafeDownCast(y);
  if (sx && sy)
  {
    for (vtkIdType i = 0; i < sy->GetNumberOfValues(); ++i)
      differ += sx->GetValue(i + xOffset) != sy->GetValue(i);
    return differ;
  }
  auto* dx = vtkDataArray::SafeDownCast(x);
  auto* dy = vtkDataArray::SafeDownCast(y);
  if (!dx || !dy)
    return y->GetNumberOfValues() + 1;
  for (vtkIdType i = 0; i < dy->GetNumberOfTuples(); ++i)
    for (int k = 0; k < dy->GetNumberOfComponents(); ++k)
    {
      const double u = dx->GetComponent(i + xOffset, k), v = dy->GetComponent(i, k);
      differ += !(u == v || (std::isnan(u) && std::isnan(v)));
    }
  return differ;
}

// Every point, cell and field array of `expected` is in `piece` with the same
// type, components and values; `piece` holds expected's cells from
// `firstCell` on (the reader writes a building's cells and points together).
void ExpectArrays(vtkPolyData* expected, vtkPolyData* piece, vtkIdType firstCell,
  vtkIdType firstPoint, const std::string& where)
{
  struct Set
  {
    vtkFieldData* Expected;
    vtkFieldData* Got;
    vtkIdType Offset;
    const char* Kind;
  };
  for (const Set& set :
    { Set{ expected->GetPointData(), piece->GetPointData(), firstPoint, "point" },
      Set{ expected->GetCellData(), piece->GetCellData(), firstCell, "cell" },
      Set{ expected->GetFieldData(), piece->GetFieldData(), 0, "field" } })
  {
    // The Berlin file has no texture coordinates: no point array to compare.
    if (std::string(set.Kind) != "point")
      ASSERT_GT(set.Expected->GetNumberOfArrays(), 0) << where << ": " << set.Kind;
    for (int a = 0; a < set.Expected->GetNumberOfArrays(); ++a)
    {
      vtkAbstractArray* x = set.Expected->GetAbstractArray(a);
      vtkAbstractArray* y = set.Got->GetAbstractArray(x->GetName());
      ASSERT_NE(y, nullptr) << where << ": no " << set.Kind << " array " << x->GetName();
      EXPECT_EQ(x->GetDataType(), y->GetDataType()) << where << ": " << x->GetName();
      EXPECT_EQ(x->GetNumberOfComponents(), y->GetNumberOfComponents())
        << where << ": " << x->GetName();
      if (std::string(set.Kind) == "field")
        EXPECT_EQ(x->GetNumberOfTuples(), y->GetNumberOfTuples()) << where << ": " << x->GetName();
      EXPECT_EQ(Differences(x, y, set.Offset), 0) << where << ": " << x->GetName();
    }
  }
  // The geometry itself: the points of each cell, in order.
  double p[3], q[3];
  long long moved = 0;
  for (vtkIdType i = 0; i < piece->GetNumberOfPoints(); ++i)
  {
    expected->GetPoint(i + firstPoint, p);
    piece->GetPoint(i, q);
    moved += p[0] != q[0] || p[1] != q[1] || p[2] != q[2];
  }
  EXPECT_EQ(moved, 0) << where;
}

// The reader keeps each building's cells (and their own points) together, in
// building order: the first cell and point of building b in the whole model.
void FirstOf(vtkPolyData* model, vtkIdType building, vtkIdType& cell, vtkIdType& point)
{
  vtkDataArray* index = model->GetCellData()->GetArray("BuildingIndex");
  cell = 0;
  while (cell < model->GetNumberOfCells() && index->GetTuple1(cell) < building)
    ++cell;
  point = model->GetCell(cell)->GetPointId(0);
}

TEST(ExportCli, PolyDataKeepsEveryArray)
{
  const std::string out = Temp("berlin.vtp");
  std::remove(out.c_str());
  const Result r = Urbanlens("export " + Data(Berlin) + " -o '" + out + "'");
  ASSERT_EQ(r.Code, 0) << r.Err;
  vtkSmartPointer<vtkPolyData> model = ReadModel(Berlin);
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(out.c_str());
  reader->Update();
  vtkPolyData* back = reader->GetOutput();
  ASSERT_EQ(back->GetNumberOfCells(), model->GetNumberOfCells());
  ASSERT_EQ(back->GetNumberOfPoints(), model->GetNumberOfPoints());
  ASSERT_GT(model->GetNumberOfCells(), 1000);
  ExpectArrays(model, back, 0, 0, out);
}

// One block or partition per building, named by its gml:id, holding exactly
// that building's cells with every array.
void ExpectOnePiecePerBuilding(vtkPolyData* model, unsigned int pieces,
  const std::function<vtkPolyData*(unsigned int)>& piece,
  const std::function<std::string(unsigned int)>& name, const std::string& where)
{
  auto* ids = vtkStringArray::SafeDownCast(model->GetFieldData()->GetAbstractArray("BuildingIds"));
  ASSERT_NE(ids, nullptr);
  ASSERT_EQ(pieces, 61u) << where;
  ASSERT_EQ(static_cast<vtkIdType>(pieces), ids->GetNumberOfValues()) << where;
  vtkIdType cells = 0;
  for (unsigned int b = 0; b < pieces; ++b)
  {
    vtkPolyData* p = piece(b);
    ASSERT_NE(p, nullptr) << where << " piece " << b;
    EXPECT_EQ(name(b), ids->GetValue(b)) << where << " piece " << b;
    ASSERT_GT(p->GetNumberOfCells(), 0) << where << " piece " << b;
    vtkDataArray* index = p->GetCellData()->GetArray("BuildingIndex");
    ASSERT_NE(index, nullptr);
    for (vtkIdType c = 0; c < p->GetNumberOfCells(); ++c)
      ASSERT_EQ(index->GetTuple1(c), b) << where << " piece " << b << " cell " << c;
    vtkIdType firstCell, firstPoint;
    FirstOf(model, b, firstCell, firstPoint);
    ExpectArrays(model, p, firstCell, firstPoint, where + " piece " + std::to_string(b));
    cells += p->GetNumberOfCells();
  }
  EXPECT_EQ(cells, model->GetNumberOfCells()) << where;
}

TEST(ExportCli, MultiBlockHasOneNamedBlockPerBuilding)
{
  const std::string out = Temp("berlin_blocks.vtm");
  const Result r = Urbanlens("export " + Data(Berlin) + " -o '" + out + "'");
  ASSERT_EQ(r.Code, 0) << r.Err;
  vtkNew<vtkXMLMultiBlockDataReader> reader;
  reader->SetFileName(out.c_str());
  reader->Update();
  auto* blocks = vtkMultiBlockDataSet::SafeDownCast(reader->GetOutputDataObject(0));
  ASSERT_NE(blocks, nullptr);
  vtkSmartPointer<vtkPolyData> model = ReadModel(Berlin);
  ExpectOnePiecePerBuilding(
    model, blocks->GetNumberOfBlocks(),
    [&](unsigned int b) { return vtkPolyData::SafeDownCast(blocks->GetBlock(b)); },
    [&](unsigned int b) {
      const char* n = blocks->GetMetaData(b)->Get(vtkCompositeDataSet::NAME());
      return std::string(n ? n : "");
    },
    out);
}

TEST(ExportCli, PartitionedCollectionHasOneNamedPartitionPerBuilding)
{
  const std::string out = Temp("berlin_partitions.vtpc");
  const Result r = Urbanlens("export " + Data(Berlin) + " -o '" + out + "'");
  ASSERT_EQ(r.Code, 0) << r.Err;
  vtkNew<vtkXMLPartitionedDataSetCollectionReader> reader;
  reader->SetFileName(out.c_str());
  reader->Update();
  auto* collection = vtkPartitionedDataSetCollection::SafeDownCast(reader->GetOutputDataObject(0));
  ASSERT_NE(collection, nullptr);
  vtkSmartPointer<vtkPolyData> model = ReadModel(Berlin);
  ExpectOnePiecePerBuilding(
    model, collection->GetNumberOfPartitionedDataSets(),
    [&](unsigned int b) { return vtkPolyData::SafeDownCast(collection->GetPartition(b, 0)); },
    [&](unsigned int b) {
      const char* n = collection->HasMetaData(b)
        ? collection->GetMetaData(b)->Get(vtkCompositeDataSet::NAME())
        : nullptr;
      return std::string(n ? n : "");
    },
    out);
}

TEST(ExportCli, UnknownFormatsAreOneLineErrorsAndWriteNothing)
{
  for (const std::string& command :
    { std::string("export ") + Data(Berlin), std::string("panorama ") + Data("CityGML_v2.gml") })
  {
    const std::string out = Temp("model.obj");
    std::remove(out.c_str());
    const Result r = Urbanlens(command + " -o '" + out + "'");
    EXPECT_EQ(r.Code, 2) << command << "\n" << r.Err;
    EXPECT_NE(r.Err.find(out + ": unknown output format '.obj'"), std::string::npos) << r.Err;
    EXPECT_EQ(std::count(r.Err.begin(), r.Err.end(), '\n'), 1) << r.Err;
    EXPECT_FALSE(Exists(out));
  }
}

// The .vti holds the colour and every G-buffer array; its colour is the
// PNG's (read by VTK's PNG reader), its spacing the reported pixel size.
TEST(PanoramaCli, VtiHoldsTheImageWithEveryGBufferArray)
{
  const std::string vti = Temp("panorama.vti"), png = Temp("panorama.png");
  const std::string model = Data("CityGML_v2.gml");
  const Result a = Urbanlens("panorama " + model + " --max-size 600 -o '" + vti + "' --json");
  ASSERT_EQ(a.Code, 0) << a.Err;
  const Result b = Urbanlens("panorama " + model + " --max-size 600 -o '" + png + "'");
  ASSERT_EQ(b.Code, 0) << b.Err;
  Json::Value report = Parse(a.Out);
  EXPECT_EQ(report["outputs"]["vti"].asString(), vti);

  vtkNew<vtkXMLImageDataReader> reader;
  reader->SetFileName(vti.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0], report["width"].asInt());
  EXPECT_EQ(dims[1], report["height"].asInt());
  EXPECT_EQ(dims[2], 1);
  EXPECT_DOUBLE_EQ(image->GetSpacing()[0], report["pixel_size_m"].asDouble());
  EXPECT_DOUBLE_EQ(image->GetSpacing()[1], report["pixel_size_m"].asDouble());
  const vtkIdType n = static_cast<vtkIdType>(dims[0]) * dims[1];
  for (const char* name : { "Color", "WorldPosition", "CameraId", "Normal", "Depth" })
  {
    vtkDataArray* array = image->GetPointData()->GetArray(name);
    ASSERT_NE(array, nullptr) << name;
    EXPECT_EQ(array->GetNumberOfTuples(), n) << name;
  }
  // Where a facade was hit (camera id >= 0), the position is a finite point.
  vtkDataArray* camera = image->GetPointData()->GetArray("CameraId");
  vtkDataArray* position = image->GetPointData()->GetArray("WorldPosition");
  long long covered = 0, finite = 0;
  for (vtkIdType i = 0; i < n; ++i)
    if (camera->GetTuple1(i) >= 0)
    {
      ++covered;
      finite +=
        std::isfinite(position->GetComponent(i, 0)) && std::isfinite(position->GetComponent(i, 2));
    }
  EXPECT_GT(covered, n / 4);
  EXPECT_EQ(finite, covered);

  vtkNew<vtkPNGReader> pngReader;
  pngReader->SetFileName(png.c_str());
  pngReader->Update();
  vtkDataArray* pngColour = pngReader->GetOutput()->GetPointData()->GetScalars();
  vtkDataArray* colour = image->GetPointData()->GetArray("Color");
  ASSERT_EQ(pngColour->GetNumberOfTuples(), n);
  long long differ = 0;
  for (vtkIdType i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k)
      differ += pngColour->GetComponent(i, k) != colour->GetComponent(i, k);
  EXPECT_EQ(differ, 0);
}

std::string Slurp(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// How often `needle` occurs in `text`.
int Count(const std::string& text, const std::string& needle)
{
  int n = 0;
  for (auto at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1))
    ++n;
  return n;
}

// ParaView 5.11 on Debian 12 cannot parse an appended data section (see
// Documentation/cli.md): every file of every export, pieces included, must
// hold its arrays inline, as base64 inside each DataArray element.
TEST(ExportCli, EveryXMLFileHoldsItsArraysInlineWithoutAppendedSection)
{
  struct Export
  {
    std::string Command, Output;
  };
  const std::string model = Data("CityGML_v2.gml");
  std::vector<Export> exports;
  for (const char* format : { "vtp", "vtm", "vtpc" })
    exports.push_back({ "export " + model, Temp(std::string("inline_") + format + "." + format) });
  exports.push_back({ "panorama " + model + " --max-size 300", Temp("inline_panorama.vti") });
  for (const Export& e : exports)
  {
    const Result r = Urbanlens(e.Command + " -o '" + e.Output + "'");
    ASSERT_EQ(r.Code, 0) << e.Command << "\n" << r.Err;
    std::vector<std::string> files{ e.Output };
    // A composite's pieces are in the folder named after it.
    const std::string pieces = vtksys::SystemTools::GetFilenameWithoutLastExtension(e.Output);
    const std::string folder = vtksys::SystemTools::GetFilenamePath(e.Output) + "/" + pieces;
    vtksys::Directory entries;
    if (entries.Load(folder))
      for (unsigned long k = 0; k < entries.GetNumberOfFiles(); ++k)
        if (entries.GetFile(k)[0] != '.')
          files.push_back(folder + "/" + entries.GetFile(k));
    const bool composite = vtksys::SystemTools::LowerCase(
                             vtksys::SystemTools::GetFilenameLastExtension(e.Output)) == ".vtm" ||
      vtksys::SystemTools::LowerCase(vtksys::SystemTools::GetFilenameLastExtension(e.Output)) ==
        ".vtpc";
    EXPECT_EQ(files.size(), composite ? 2u : 1u) << e.Output << ": CityGML_v2 has one building";
    int arrays = 0;
    for (const std::string& file : files)
    {
      const std::string text = Slurp(file);
      ASSERT_NE(text.find("<VTKFile"), std::string::npos) << file;
      EXPECT_EQ(text.find("<AppendedData"), std::string::npos) << file;
      EXPECT_EQ(Count(text, "format=\"appended\""), 0) << file;
      // Every array element (DataArray, and Array for strings) says its format.
      const int here = Count(text, "format=\"");
      EXPECT_EQ(Count(text, "format=\"binary\""), here) << file;
      EXPECT_GE(here, Count(text, "<DataArray")) << file;
      arrays += here;
    }
    // Points, connectivity and offsets at least, and the reader's arrays.
    EXPECT_GT(arrays, 10) << e.Output;
  }
}

// The glTF scene of a model: node names (in order), triangles per node.
struct Scene
{
  std::vector<std::string> Names;
  std::vector<vtkIdType> Triangles;
};

// The scene read back by VTK: node names from its glTF document loader (the
// reader names its blocks Node_0, Node_1, ...), triangles from vtkGLTFReader,
// one block per node of the default scene.
Scene ReadGLTF(const std::string& path)
{
  Scene scene;
  vtkNew<vtkGLTFDocumentLoader> loader;
  if (!loader->LoadModelMetaDataFromFile(path))
    return scene;
  auto document = loader->GetInternalModel();
  for (int node : document->Scenes[std::max(document->DefaultScene, 0)].Nodes)
    scene.Names.push_back(document->Nodes[node].Name);
  vtkNew<vtkGLTFReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  auto* root = vtkMultiBlockDataSet::SafeDownCast(reader->GetOutput());
  if (!root)
    return scene;
  for (unsigned int b = 0; b < root->GetNumberOfBlocks(); ++b)
  {
    vtkIdType triangles = 0;
    if (auto* tree = vtkDataObjectTree::SafeDownCast(root->GetBlock(b)))
    {
      vtkSmartPointer<vtkDataObjectTreeIterator> it;
      it.TakeReference(tree->NewTreeIterator());
      for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
        if (auto* pd = vtkPolyData::SafeDownCast(it->GetCurrentDataObject()))
          triangles += pd->GetNumberOfPolys();
    }
    else if (auto* pd = vtkPolyData::SafeDownCast(root->GetBlock(b)))
      triangles += pd->GetNumberOfPolys();
    scene.Triangles.push_back(triangles);
  }
  return scene;
}

// The triangulated model, per building: what the file must hold, no more.
std::vector<vtkIdType> ExpectedTriangles(const std::string& file, vtkIdType buildings)
{
  vtkNew<vtkCityGMLBuildingReader> reader;
  reader->SetFileName((std::string(URBANLENS_DATA_DIR) + "/" + file).c_str());
  vtkNew<vtkCityGMLTriangulator> triangulator;
  triangulator->SetInputConnection(reader->GetOutputPort());
  triangulator->Update();
  vtkPolyData* triangles = triangulator->GetOutput();
  std::vector<vtkIdType> count(buildings, 0);
  vtkDataArray* building = triangles->GetCellData()->GetArray("BuildingIndex");
  for (vtkIdType c = 0; c < triangles->GetNumberOfCells(); ++c)
    if (triangles->GetCellType(c) == VTK_TRIANGLE)
      ++count[static_cast<std::size_t>(building->GetTuple1(c))];
  return count;
}

TEST(ExportCli, GltfHasOneNamedNodePerBuildingWithEveryTriangle)
{
  vtkSmartPointer<vtkPolyData> model = ReadModel(Berlin);
  auto* ids = vtkStringArray::SafeDownCast(model->GetFieldData()->GetAbstractArray("BuildingIds"));
  ASSERT_NE(ids, nullptr);
  const std::vector<vtkIdType> expected = ExpectedTriangles(Berlin, ids->GetNumberOfValues());
  for (const char* format : { "glb", "gltf" })
  {
    const std::string out = Temp(std::string("berlin.") + format);
    std::remove(out.c_str());
    const Result r = Urbanlens("export " + Data(Berlin) + " -o '" + out + "'");
    ASSERT_EQ(r.Code, 0) << r.Err;
    const Scene scene = ReadGLTF(out);
    ASSERT_EQ(scene.Names.size(), static_cast<std::size_t>(ids->GetNumberOfValues())) << out;
    ASSERT_EQ(scene.Names.size(), 61u) << out;
    ASSERT_EQ(scene.Triangles.size(), scene.Names.size()) << out;
    vtkIdType all = 0;
    for (std::size_t b = 0; b < scene.Names.size(); ++b)
    {
      EXPECT_EQ(scene.Names[b], ids->GetValue(static_cast<vtkIdType>(b))) << out << " node " << b;
      EXPECT_EQ(scene.Triangles[b], expected[b]) << out << " node " << b;
      all += scene.Triangles[b];
    }
    EXPECT_GT(all, 1000) << out;
    // The file's first bytes: the binary container's magic, or JSON.
    const std::string bytes = Slurp(out);
    EXPECT_EQ(bytes.compare(0, 4, "glTF") == 0, std::string(format) == "glb") << out;
  }
}

// Each surface type's material, taken back to the sRGB bytes the panorama
// paints with (glTF's base colour is linear).
TEST(ExportCli, GltfMaterialsHaveThePanoramaColourOfTheirSurfaceType)
{
  const std::string out = Temp("colours.gltf");
  const Result r = Urbanlens("export " + Data(Berlin) + " -o '" + out + "'");
  ASSERT_EQ(r.Code, 0) << r.Err;
  Json::Value gltf = Parse(Slurp(out));
  const std::map<std::string, int> types = { { "Wall", 1 }, { "Roof", 2 }, { "Ground", 3 } };
  std::set<std::string> seen;
  for (const Json::Value& material : gltf["materials"])
  {
    const std::string name = material["name"].asString();
    ASSERT_EQ(types.count(name), 1u) << name << ": the Berlin file has walls, roofs and grounds";
    seen.insert(name);
    unsigned char rgb[3];
    vtkUrbanLensPalette::GetSurfaceColor(types.at(name), rgb);
    const Json::Value& factor = material["pbrMetallicRoughness"]["baseColorFactor"];
    ASSERT_EQ(factor.size(), 4u) << name;
    for (int k = 0; k < 3; ++k)
    {
      const double linear = factor[k].asDouble();
      const double srgb =
        linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1 / 2.4) - 0.055;
      EXPECT_NEAR(srgb * 255, rgb[k], 0.01) << name << " channel " << k;
    }
    EXPECT_TRUE(material["doubleSided"].asBool()) << name;
  }
  EXPECT_EQ(seen.size(), 3u);
}

// The glTF scene's vertices as vtkGLTFReader gives them, per node: the
// points (glTF's frame), their colours and the triangles.
struct GLTFVertices
{
  std::vector<vtkSmartPointer<vtkPolyData>> Primitives;
  std::vector<std::size_t> Node; // the node of each primitive
  std::vector<int> Types;        // its surface type, from its material's name
};

GLTFVertices ReadGLTFVertices(const std::string& path)
{
  GLTFVertices out;
  // Each node's primitives in order, with their materials' names.
  vtkNew<vtkGLTFDocumentLoader> loader;
  if (!loader->LoadModelMetaDataFromFile(path))
    return out;
  auto document = loader->GetInternalModel();
  std::vector<std::vector<int>> types;
  for (int node : document->Scenes[std::max(document->DefaultScene, 0)].Nodes)
  {
    types.emplace_back();
    const int mesh = document->Nodes[node].Mesh;
    if (mesh < 0)
      continue;
    for (const auto& primitive : document->Meshes[mesh].Primitives)
    {
      const std::string name = document->Materials[primitive.Material].Name;
      int type = -1;
      for (int t = 0; t < 64 && type < 0; ++t)
        if (name == vtkCityGMLBuildingReader::GetSurfaceTypeName(t))
          type = t;
      types.back().push_back(type);
    }
  }
  vtkNew<vtkGLTFReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  auto* root = vtkMultiBlockDataSet::SafeDownCast(reader->GetOutput());
  if (!root)
    return out;
  for (unsigned int b = 0; b < root->GetNumberOfBlocks(); ++b)
  {
    auto* tree = vtkDataObjectTree::SafeDownCast(root->GetBlock(b));
    if (!tree)
      continue;
    vtkSmartPointer<vtkDataObjectTreeIterator> it;
    it.TakeReference(tree->NewTreeIterator());
    std::size_t k = 0;
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
      if (auto* pd = vtkPolyData::SafeDownCast(it->GetCurrentDataObject()))
      {
        out.Primitives.emplace_back(pd);
        out.Node.push_back(b);
        out.Types.push_back(b < types.size() && k < types[b].size() ? types[b][k] : -1);
        ++k;
      }
  }
  return out;
}

// glTF's linear colour back to the display value the view computes in.
double DisplayOf(double linear)
{
  return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1 / 2.4) - 0.055;
}

// The direction towards the key light that the city view's pass gives
// Gooch's shading when it draws `triangles` from `camera`: a frame of the
// real view rendered, the pass's view-space direction taken back to the
// world through the camera's rotation.
std::array<double, 3> ViewKeyLight(vtkAlgorithmOutput* triangles, vtkCamera* camera,
  std::array<double, 3>& cool, std::array<double, 3>& warm, std::array<double, 3>& paper,
  double& alpha, double& beta, double& diffuse)
{
  vtkNew<vtkCityView> view;
  view->SetInputConnection(triangles);
  view->GetWeights()->AddFocusBuilding(Focus);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(true);
  window->SetSize(64, 48);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  view->Install(renderer);
  renderer->GetActiveCamera()->DeepCopy(camera);
  renderer->ResetCameraClippingRange();
  window->Render();
  const double* v = view->GetPass()->GetGoochLightDirection();
  vtkMatrix4x4* m = renderer->GetActiveCamera()->GetViewTransformMatrix();
  std::array<double, 3> world;
  for (int j = 0; j < 3; ++j)
    world[j] = m->GetElement(0, j) * v[0] + m->GetElement(1, j) * v[1] + m->GetElement(2, j) * v[2];
  view->GetPass()->GetCoolColor(cool.data());
  view->GetPass()->GetWarmColor(warm.data());
  view->GetPass()->GetPaperColor(paper.data());
  alpha = view->GetPass()->GetGoochAlpha();
  beta = view->GetPass()->GetGoochBeta();
  diffuse = view->GetBuildingActor()->GetProperty()->GetDiffuse();
  return world;
}

// `export --focus`: every vertex coloured as the city view shades it. The
// oracles here: the palette for the base colour, the pass's paper colour,
// and Gooch's formula evaluated at each vertex with the face normal worked
// out from the glTF's own triangle, the light the rendered view's pass
// used, and the style weights of the focus computed on this process's
// triangles (matched to the glTF's vertices by position).
TEST(ExportCli, GltfWithFocusHasTheCityViewsColours)
{
  vtkSmartPointer<vtkPolyData> model = ReadModel(Berlin);
  auto* ids = vtkStringArray::SafeDownCast(model->GetFieldData()->GetAbstractArray("BuildingIds"));
  ASSERT_NE(ids, nullptr);
  const std::vector<vtkIdType> expected = ExpectedTriangles(Berlin, ids->GetNumberOfValues());
  const std::string out = Temp("city.glb"), setup = Temp("city_setup.json");
  std::remove(out.c_str());
  const Result r =
    Urbanlens("export " + Data(Berlin) + " -o '" + out + "' --focus " + std::string(Focus));
  ASSERT_EQ(r.Code, 0) << r.Err;
  // The camera `urbanlens city` frames the same focus with: the export's light follows it.
  const Result c = Urbanlens("city " + Data(Berlin) + " --focus " + std::string(Focus) +
    " --size 64x48 -o '" + Temp("city.png") + "' --save-setup '" + setup + "'");
  ASSERT_EQ(c.Code, 0) << c.Err;

  // Names and triangles as without the options.
  const Scene scene = ReadGLTF(out);
  ASSERT_EQ(scene.Names.size(), static_cast<std::size_t>(ids->GetNumberOfValues()));
  for (std::size_t b = 0; b < scene.Names.size(); ++b)
  {
    EXPECT_EQ(scene.Names[b], ids->GetValue(static_cast<vtkIdType>(b))) << b;
    EXPECT_EQ(scene.Triangles[b], expected[b]) << b;
  }

  // This process's triangles and weights, the oracle's.
  vtkNew<vtkCityGMLBuildingReader> reader;
  reader->SetFileName((std::string(URBANLENS_DATA_DIR) + "/" + Berlin).c_str());
  vtkNew<vtkCityGMLTriangulator> triangulator;
  triangulator->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkFocusStyleWeights> weights;
  weights->SetInputConnection(triangulator->GetOutputPort());
  weights->AddFocusBuilding(Focus);
  weights->ComputePointWeightsOn();
  weights->Update();
  vtkPolyData* weighted = weights->GetOutput();
  vtkDataArray* style = weighted->GetPointData()->GetArray("StyleWeights");
  vtkDataArray* origin = weighted->GetFieldData()->GetArray("Origin");
  ASSERT_TRUE(style && origin);
  std::map<std::tuple<long, long, long>, std::array<double, 3>> weightAt;
  auto key = [](const double p[3]) {
    return std::make_tuple(
      std::lround(p[0] * 100), std::lround(p[1] * 100), std::lround(p[2] * 100));
  };
  for (vtkIdType p = 0; p < weighted->GetNumberOfPoints(); ++p)
  {
    std::array<double, 3> w;
    style->GetTuple(p, w.data());
    weightAt[key(weighted->GetPoint(p))] = w;
  }

  Json::Value saved = Parse(Slurp(setup))["camera"];
  vtkNew<vtkCamera> camera;
  double o[3];
  origin->GetTuple(0, o);
  camera->SetPosition(saved["position"][0].asDouble() - o[0],
    saved["position"][1].asDouble() - o[1], saved["position"][2].asDouble() - o[2]);
  camera->SetFocalPoint(saved["focal_point"][0].asDouble() - o[0],
    saved["focal_point"][1].asDouble() - o[1], saved["focal_point"][2].asDouble() - o[2]);
  camera->SetViewUp(
    saved["view_up"][0].asDouble(), saved["view_up"][1].asDouble(), saved["view_up"][2].asDouble());
  camera->SetViewAngle(saved["view_angle"].asDouble());
  std::array<double, 3> cool, warm, paper;
  double alpha, beta, diffuse;
  const std::array<double, 3> light =
    ViewKeyLight(triangulator->GetOutputPort(), camera, cool, warm, paper, alpha, beta, diffuse);
  const double eye[3] = { camera->GetPosition()[0], camera->GetPosition()[1],
    camera->GetPosition()[2] };

  const vtkIdType focusIndex = ids->LookupValue(Focus);
  std::size_t phong = 0, lines = 0, gooch = 0, unmatched = 0;
  double worst = 0.0, goochFromBase = 0.0, goochFromPaper = 0.0;
  const GLTFVertices vertices = ReadGLTFVertices(out);
  ASSERT_FALSE(vertices.Primitives.empty());
  for (std::size_t i = 0; i < vertices.Primitives.size(); ++i)
  {
    vtkPolyData* pd = vertices.Primitives[i];
    vtkDataArray* colour = pd->GetPointData()->GetArray("COLOR_0");
    if (!colour)
      colour = pd->GetPointData()->GetScalars();
    ASSERT_NE(colour, nullptr) << "primitive " << i << " has no COLOR_0";
    ASSERT_GE(colour->GetNumberOfComponents(), 3);
    ASSERT_GE(vertices.Types[i], 0) << "primitive " << i << ": a material named by no surface type";
    vtkCellArray* cells = pd->GetPolys();
    vtkIdType npts;
    const vtkIdType* pts;
    for (cells->InitTraversal(); cells->GetNextCell(npts, pts);)
    {
      ASSERT_EQ(npts, 3);
      // Back to the local frame: glTF's (x, z, -y).
      double q[3][3], centre[3] = { 0, 0, 0 };
      for (int k = 0; k < 3; ++k)
      {
        double g[3];
        pd->GetPoint(pts[k], g);
        q[k][0] = g[0];
        q[k][1] = -g[2];
        q[k][2] = g[1];
        for (int j = 0; j < 3; ++j)
          centre[j] += q[k][j] / 3;
      }
      double e1[3], e2[3], n[3], toEye[3];
      vtkMath::Subtract(q[1], q[0], e1);
      vtkMath::Subtract(q[2], q[0], e2);
      vtkMath::Cross(e1, e2, n);
      if (vtkMath::Normalize(n) < 1e-9)
        continue; // a sliver whose float corners no longer span a plane
      vtkMath::Subtract(eye, centre, toEye);
      if (vtkMath::Dot(n, toEye) < 0)
        vtkMath::MultiplyScalar(n, -1.0);
      const double t = 0.5 * (1 + n[0] * light[0] + n[1] * light[1] + n[2] * light[2]);
      for (int k = 0; k < 3; ++k)
      {
        auto found = weightAt.find(key(q[k]));
        if (found == weightAt.end())
        {
          ++unmatched;
          continue;
        }
        const std::array<double, 3>& w = found->second;
        // The surface's palette colour: the primitive's material names its type.
        double base[3];
        unsigned char rgb[3];
        vtkUrbanLensPalette::GetSurfaceColor(vertices.Types[i], rgb);
        for (int j = 0; j < 3; ++j)
          base[j] = rgb[j] / 255.0;
        double want[3], got[3];
        for (int j = 0; j < 3; ++j)
        {
          const double kd = diffuse * base[j];
          const double g = std::min(
            1.0, std::max(0.0, t * (warm[j] + beta * kd) + (1 - t) * (cool[j] + alpha * kd)));
          want[j] = w[0] * base[j] + w[1] * g + w[2] * paper[j];
          got[j] = DisplayOf(colour->GetComponent(pts[k], j));
          worst = std::max(worst, std::abs(got[j] - want[j]));
        }
        if (vertices.Node[i] == static_cast<std::size_t>(focusIndex) && w[0] == 1.0)
        {
          ++phong;
          for (int j = 0; j < 3; ++j)
            EXPECT_NEAR(got[j], base[j], 2e-3) << "focus vertex, channel " << j;
        }
        if (w[2] == 1.0)
        {
          ++lines;
          for (int j = 0; j < 3; ++j)
            EXPECT_NEAR(got[j], paper[j], 2e-3) << "vertex beyond d2, channel " << j;
        }
        if (w[1] > 0.9)
        {
          ++gooch;
          for (int j = 0; j < 3; ++j)
          {
            goochFromBase = std::max(goochFromBase, std::abs(got[j] - base[j]));
            goochFromPaper = std::max(goochFromPaper, std::abs(got[j] - paper[j]));
          }
        }
      }
    }
  }
  EXPECT_EQ(unmatched, 0u);
  EXPECT_LT(worst, 2e-3) << "largest difference from f_p·base + f_n·Gooch + f_l·paper";
  EXPECT_GT(phong, 10u);
  EXPECT_GT(lines, 1000u);
  EXPECT_GT(gooch, 10u);
  // Gooch's tones are neither the base nor the paper colour.
  EXPECT_GT(goochFromBase, 0.05);
  EXPECT_GT(goochFromPaper, 0.05);
}

// The city view's options judged as `urbanlens city` judges them: one line
// each, a usage error, nothing written.
TEST(ExportCli, GltfCityViewOptionsRefuseBadValues)
{
  const std::string out = Temp("bad.glb");
  const std::string focus = " --focus " + std::string(Focus);
  const std::vector<std::pair<std::string, std::string>> cases = {
    { " -o '" + Temp("bad.vtp") + "'" + focus, "colour glTF only" },
    { " -o '" + out + "' --metric manhattan" + focus, "--metric is 3d, ground, cityblock or rank" },
    { " -o '" + out + "' --zones 90,30,200" + focus, "--zones needs D0,D1,D2" },
    { " -o '" + out + "' --rank-zones 2.5,5,10" + focus, "--rank-zones needs N0,N1,N2" },
    { " -o '" + out + "' --composition area" + focus, "--composition is point or building" },
    { " -o '" + out + "' --zones 30,90,200", "no focus" },
    { " -o '" + out + "' --focus-point 1,x", "--focus-point needs X,Y or X,Y,Z" },
    { " -o '" + out + "' --focus NO_SUCH_BUILDING", "no building with gml:id 'NO_SUCH_BUILDING'" },
  };
  for (const auto& c : cases)
  {
    std::remove(out.c_str());
    const Result r = Urbanlens("export " + Data(Berlin) + c.first);
    EXPECT_NE(r.Code, 0) << c.first;
    EXPECT_NE(r.Err.find(c.second), std::string::npos) << c.first << ": " << r.Err;
    std::size_t errors = 0;
    for (std::size_t at = r.Err.find("error:"); at != std::string::npos;
         at = r.Err.find("error:", at + 1))
      ++errors;
    EXPECT_EQ(errors, 1u) << c.first << ": " << r.Err;
    EXPECT_FALSE(vtksys::SystemTools::FileExists(out)) << c.first;
  }
}
}
