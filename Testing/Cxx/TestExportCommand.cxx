// SPDX-License-Identifier: BSD-3-Clause
// `urbanlens export` and `panorama -o OUT.vti` read back by VTK's own XML
// readers: every array of the reader's output (or of the panorama) must come
// back, with the same values, in the layout each format promises.
#include "UrbanLensCli.h"

#include "vtkCellData.h"
#include "vtkCityGMLBuildingReader.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLMultiBlockDataReader.h"
#include "vtkXMLPartitionedDataSetCollectionReader.h"
#include "vtkXMLPolyDataReader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

using namespace urbanlens_test;

namespace
{
const char* Berlin = "berlin_open_data_sample_data.citygml";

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
}
