// SPDX-License-Identifier: BSD-3-Clause
// Thematic data on façades: colour maps, the exact raster-to-pixel mapping
// of the panorama, no-data cells, bad rasters, the solar exposure
// analysis checked against physics, and the raster index read back in a
// pipeline (vtkFacadeRasterReader).
#include "vtkBuildingPolygonBuilder.h"
#include "vtkCityGMLBuildingReader.h"
#include "vtkCityGMLTriangulator.h"
#include "vtkFacadeExtractor.h"
#include "vtkFacadeRasterReader.h"
#include "vtkFacadeRasters.h"
#include "vtkMCOPCameraRig.h"
#include "vtkMCOPPanorama.h"
#include "vtkPanoramaPass.h"
#include "vtkSolarExposure.h"
#include "vtkSolarExposureWriter.h"
#include "vtkThematicColorMap.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkLookupTable.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPNGWriter.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfOutputFile.h>

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <sstream>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <memory>

namespace
{
const std::string Temp = URBANLENS_TEMP_DIR;

// The analysis' output as vtkSolarExposureWriter writes it into `dir`;
// false with the writer's one-line reason in `error`.
bool WriteSolar(vtkSolarExposure* solar, const std::string& dir, std::string* error = nullptr)
{
  vtkNew<vtkSolarExposureWriter> writer;
  writer->SetInputData(solar->GetOutput());
  writer->SetDirectoryName(dir.c_str());
  const bool written = writer->Write() == 1;
  if (error)
    *error = writer->GetErrorMessage();
  return written;
}

// The data file's tables, read here with a parser of the test's own (the
// oracle for the 256 entries of each listed map).
std::map<std::string, std::vector<std::array<double, 3>>> ReadListedMaps()
{
  std::map<std::string, std::vector<std::array<double, 3>>> maps;
  std::ifstream in(URBANLENS_COLORMAP_DATA);
  std::string line, current;
  while (std::getline(in, line))
  {
    if (line.empty() || line[0] == '#')
      continue;
    if (line.rfind("map ", 0) == 0)
    {
      current = line.substr(4);
      continue;
    }
    std::array<double, 3> rgb;
    std::sscanf(line.c_str(), "%lf %lf %lf", &rgb[0], &rgb[1], &rgb[2]);
    maps[current].push_back(rgb);
  }
  return maps;
}

TEST(ThematicColorMap, ListedMapsAreMatplotlibsTables)
{
  const auto maps = ReadListedMaps();
  const char* names[] = { "viridis", "inferno", "plasma", "magma", "cividis" };
  ASSERT_EQ(maps.size(), 5u);
  for (const char* name : names)
  {
    SCOPED_TRACE(name);
    const auto found = maps.find(name);
    ASSERT_NE(found, maps.end());
    ASSERT_EQ(found->second.size(), 256u);
    unsigned char t[1024];
    ASSERT_TRUE(vtkThematicColorMap::GetTable(name, t));
    int compared = 0;
    for (int i = 0; i < 256; ++i)
    {
      for (int c = 0; c < 3; ++c, ++compared)
        ASSERT_EQ(t[4 * i + c], static_cast<int>(std::lround(found->second[i][c] * 255.0)))
          << "entry " << i << " channel " << c;
      ASSERT_EQ(t[4 * i + 3], 255);
    }
    EXPECT_EQ(compared, 768);
  }
  // Entries read off matplotlib's _cm_listed.py by hand (x 255, rounded):
  // the viridis[32] among them.
  struct Entry
  {
    const char* Name;
    int Index;
    int Rgb[3];
  };
  const Entry known[] = { { "viridis", 32, { 71, 45, 123 } }, { "inferno", 128, { 188, 55, 84 } },
    { "plasma", 255, { 240, 249, 33 } }, { "magma", 200, { 253, 152, 105 } },
    { "cividis", 0, { 0, 34, 78 } }, { "cividis", 100, { 101, 104, 112 } } };
  for (const Entry& e : known)
  {
    unsigned char t[1024];
    ASSERT_TRUE(vtkThematicColorMap::GetTable(e.Name, t));
    for (int c = 0; c < 3; ++c)
      EXPECT_EQ(t[4 * e.Index + c], e.Rgb[c]) << e.Name << "[" << e.Index << "] channel " << c;
  }
}

TEST(ThematicColorMap, CoolWarmIsMorelandsTable)
{
  // Moreland, "Diverging Color Maps for Scientific Visualization" (2009):
  // his published 33 samples of cool to warm, 8 bits, at k / 32.
  const int moreland[33][3] = { { 59, 76, 192 }, { 68, 90, 204 }, { 77, 104, 215 },
    { 87, 117, 225 }, { 98, 130, 234 }, { 108, 142, 241 }, { 119, 154, 247 }, { 130, 165, 251 },
    { 141, 176, 254 }, { 152, 185, 255 }, { 163, 194, 255 }, { 174, 201, 253 }, { 184, 208, 249 },
    { 194, 213, 244 }, { 204, 217, 238 }, { 213, 219, 230 }, { 221, 221, 221 }, { 229, 216, 209 },
    { 236, 211, 197 }, { 241, 204, 185 }, { 245, 196, 173 }, { 247, 187, 160 }, { 247, 177, 148 },
    { 247, 166, 135 }, { 244, 154, 123 }, { 241, 141, 111 }, { 236, 127, 99 }, { 229, 112, 88 },
    { 222, 96, 77 }, { 213, 80, 66 }, { 203, 62, 56 }, { 192, 40, 47 }, { 180, 4, 38 } };
  unsigned char t[1024];
  ASSERT_TRUE(vtkThematicColorMap::GetTable("coolwarm", t));
  for (int k = 0; k <= 32; ++k)
  {
    // The nearest of the 256 entries lies within half an entry of k / 32,
    // at most one level away along the map; his rounding adds another.
    const int i = static_cast<int>(std::lround(k * 255.0 / 32.0));
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(t[4 * i + c], moreland[k][c], 2)
        << "sample " << k << " (entry " << i << ") channel " << c;
  }
}

TEST(ThematicColorMap, PresetsAndNoData)
{
  const auto names = vtkThematicColorMap::GetPresetNames();
  EXPECT_EQ(names,
    (std::vector<std::string>{
      "viridis", "inferno", "plasma", "magma", "cividis", "coolwarm", "grey" }));
  unsigned char t[1024];
  for (const std::string& n : names)
    EXPECT_TRUE(vtkThematicColorMap::GetTable(n, t)) << n;
  ASSERT_TRUE(vtkThematicColorMap::GetTable("viridis", t));
  // Viridis' lightness rises all the way (what makes it perceptually ordered).
  for (int i = 1; i < 256; ++i)
  {
    auto luma = [&t](int e) {
      return 0.2126 * t[4 * e] + 0.7152 * t[4 * e + 1] + 0.0722 * t[4 * e + 2];
    };
    EXPECT_GE(luma(i), luma(i - 1) - 0.5) << "entry " << i;
  }
  ASSERT_TRUE(vtkThematicColorMap::GetTable("grey", t));
  for (int i = 0; i < 256; ++i)
    ASSERT_EQ(t[4 * i], i);
  EXPECT_FALSE(vtkThematicColorMap::GetTable("rainbow", t));
  vtkLookupTable* lut = vtkThematicColorMap::NewLookupTable("inferno", 0, 100);
  ASSERT_NE(lut, nullptr);
  double rgb[3];
  lut->GetColor(std::nan(""), rgb);
  EXPECT_NEAR(rgb[0], 0.42, 0.005) << "NaN has the no-data colour";
  lut->Delete();
}

// A float EXR with the given channels, all holding `values` (rows top down).
void WriteExr(const std::string& file, int w, int h, const std::vector<std::string>& channels,
  std::vector<float> values)
{
  Imf::Header header(w, h);
  for (const auto& c : channels)
    header.channels().insert(c, Imf::Channel(Imf::FLOAT));
  Imf::FrameBuffer fb;
  for (const auto& c : channels)
    fb.insert(c,
      Imf::Slice(
        Imf::FLOAT, reinterpret_cast<char*>(values.data()), sizeof(float), sizeof(float) * w));
  Imf::OutputFile out(file.c_str(), header);
  out.setFrameBuffer(fb);
  out.writePixels(h);
}

struct GK
{
  vtkNew<vtkCityGMLBuildingReader> Reader;
  vtkNew<vtkFacadeExtractor> Extractor;
  vtkNew<vtkCityGMLTriangulator> Triangulator;
  vtkNew<vtkMCOPCameraRig> Rig;
  vtkNew<vtkMCOPPanorama> Panorama;
  GK()
  {
    this->Reader->SetFileName((std::string(URBANLENS_DATA_DIR) + "/CityGML_v2.gml").c_str());
    this->Extractor->SetInputConnection(this->Reader->GetOutputPort());
    this->Triangulator->SetInputConnection(this->Reader->GetOutputPort());
    this->Rig->SetInputConnection(this->Extractor->GetOutputPort(1));
    this->Rig->SetLayoutToStrip(); // the baselines and expectations of one row
    this->Rig->SetMaximumSize(900);
    this->Panorama->SetInputConnection(0, this->Triangulator->GetOutputPort());
    this->Panorama->SetCameraRigConnection(this->Rig->GetOutputPort());
    this->Extractor->Update();
    this->Rig->Update();
  }
  std::string Wall(int row)
  {
    return this->Extractor->GetFacadeTable()->GetValueByName(row, "WallIds").ToString();
  }
};

void WriteIndex(const std::string& file, const std::string& surface, const std::string& raster)
{
  std::ofstream(file) << "{\"rasters\": [{\"surface\": \"" << surface << "\", \"file\": \""
                      << raster << "\"}]}\n";
}

TEST(FacadeRasters, BadRastersAreRejectedWithTheirReason)
{
  GK gk;
  vtkNew<vtkFacadeRasters> rasters;
  vtkTable* ft = gk.Extractor->GetFacadeTable();
  WriteExr(Temp + "/two_channels.exr", 4, 4, { "A", "B" }, std::vector<float>(16, 0.5f));
  WriteIndex(Temp + "/two.json", gk.Wall(0), "two_channels.exr");
  EXPECT_FALSE(rasters->Load(Temp + "/two.json", ft));
  EXPECT_NE(rasters->GetErrorMessage().find("raster has 2 channels"), std::string::npos)
    << rasters->GetErrorMessage();

  WriteExr(Temp + "/nan.exr", 4, 4, { "Y" },
    std::vector<float>(16, std::numeric_limits<float>::quiet_NaN()));
  WriteIndex(Temp + "/nan.json", gk.Wall(0), "nan.exr");
  EXPECT_FALSE(rasters->Load(Temp + "/nan.json", ft));
  EXPECT_NE(rasters->GetErrorMessage().find("every value is NaN"), std::string::npos)
    << rasters->GetErrorMessage();

  WriteExr(Temp + "/ok.exr", 4, 4, { "Y" }, std::vector<float>(16, 0.5f));
  WriteIndex(Temp + "/unknown.json", "GML_no_such_wall", "ok.exr");
  EXPECT_FALSE(rasters->Load(Temp + "/unknown.json", ft));
  EXPECT_NE(rasters->GetErrorMessage().find("no façade for surface gml:id 'GML_no_such_wall'"),
    std::string::npos);

  WriteIndex(Temp + "/missing.json", gk.Wall(0), "not_there.exr");
  EXPECT_FALSE(rasters->Load(Temp + "/missing.json", ft));
  EXPECT_NE(
    rasters->GetErrorMessage().find("not_there.exr: cannot open raster"), std::string::npos);

  std::ofstream(Temp + "/empty.exr").close();
  WriteIndex(Temp + "/empty.json", gk.Wall(0), "empty.exr");
  EXPECT_FALSE(rasters->Load(Temp + "/empty.json", ft));
  EXPECT_NE(rasters->GetErrorMessage().find("cannot read OpenEXR raster"), std::string::npos);

  WriteIndex(Temp + "/good.json", gk.Wall(0), "ok.exr");
  EXPECT_TRUE(rasters->Load(Temp + "/good.json", ft)) << rasters->GetErrorMessage();
}

// A façade given a raster twice shows the later one, as a later entry of an
// index file replaces an earlier one; a façade given none has none.
TEST(FacadeRasters, ALaterRasterOfAFacadeReplacesTheEarlierOne)
{
  vtkNew<vtkFacadeRasters> rasters;
  vtkFacadeRasters::Raster first, second, other;
  first.Width = first.Height = 1;
  first.Values = { 0.25f };
  second.Width = 2;
  second.Height = 1;
  second.Values = { 0.5f, 0.75f };
  other.Width = other.Height = 1;
  other.Values = { 1.0f };
  rasters->SetRaster(3, first);
  rasters->SetRaster(7, other);
  rasters->SetRaster(3, second);
  const vtkFacadeRasters::Raster* shown = rasters->GetRasterOfFacade(3);
  ASSERT_NE(shown, nullptr);
  EXPECT_EQ(shown->Values, second.Values);
  ASSERT_NE(rasters->GetRasterOfFacade(7), nullptr);
  EXPECT_EQ(rasters->GetRasterOfFacade(7)->Values, other.Values);
  EXPECT_EQ(rasters->GetRasterOfFacade(4), nullptr);
  rasters->Clear();
  EXPECT_EQ(rasters->GetRasterOfFacade(3), nullptr);
}

// A ramp raster on façade 0 maps to exactly the panorama pixels its
// parameterization predicts; NaN cells show the no-data stripes.
TEST(FacadeRasters, RampMapsToThePredictedPixelsAndNaNShowsNoData)
{
  GK gk;
  const int nx = 8, ny = 4;
  std::vector<float> topDown(nx * ny);
  for (int r = 0; r < ny; ++r)
    for (int i = 0; i < nx; ++i)
    {
      const int j = ny - 1 - r; // EXR rows run top down
      topDown[r * nx + i] =
        (i == 2 && j == 1) ? std::numeric_limits<float>::quiet_NaN() : (i + nx * j) / 31.0f;
    }
  WriteExr(Temp + "/ramp.exr", nx, ny, { "Y" }, topDown);
  WriteIndex(Temp + "/ramp.json", gk.Wall(0), "ramp.exr");
  vtkNew<vtkFacadeRasters> rasters;
  vtkTable* ft = gk.Extractor->GetFacadeTable();
  ASSERT_TRUE(rasters->Load(Temp + "/ramp.json", ft)) << rasters->GetErrorMessage();
  std::vector<float> layers, frames;
  int w, h, n;
  rasters->BuildTextures(gk.Rig->GetOutput(), ft, layers, w, h, n, frames);
  vtkPanoramaPass* pass = gk.Panorama->GetPanoramaPass();
  pass->SetThematic(w, h, n, layers, frames);
  unsigned char grey[1024];
  ASSERT_TRUE(vtkThematicColorMap::GetTable("grey", grey));
  pass->SetColorTable(grey);
  pass->SetThematicRange(0, 1);
  gk.Panorama->Update();

  vtkImageData* img = gk.Panorama->GetOutput();
  int dims[3];
  img->GetDimensions(dims);
  auto* color = vtkUnsignedCharArray::SafeDownCast(img->GetPointData()->GetArray("Color"));
  auto* pos = vtkFloatArray::SafeDownCast(img->GetPointData()->GetArray("WorldPosition"));
  auto* cam = vtkIntArray::SafeDownCast(img->GetPointData()->GetArray("CameraId"));
  double c[3], right[3], up[3], nrm[3];
  vtkDataArray::SafeDownCast(ft->GetColumnByName("Centre"))->GetTuple(0, c);
  vtkDataArray::SafeDownCast(ft->GetColumnByName("Right"))->GetTuple(0, right);
  vtkDataArray::SafeDownCast(ft->GetColumnByName("Up"))->GetTuple(0, up);
  vtkDataArray::SafeDownCast(ft->GetColumnByName("Normal"))->GetTuple(0, nrm);
  const double W = ft->GetValueByName(0, "Width").ToDouble(),
               H = ft->GetValueByName(0, "Height").ToDouble();
  long checked = 0, exact = 0, nodata = 0;
  for (vtkIdType p = 0; p < static_cast<vtkIdType>(dims[0]) * dims[1]; ++p)
  {
    if (cam->GetValue(p) != 0)
      continue;
    double d[3];
    for (int k = 0; k < 3; ++k)
      d[k] = pos->GetComponent(p, k) - (c[k] - 0.5 * W * right[k] - 0.5 * H * up[k]);
    const double u = d[0] * right[0] + d[1] * right[1] + d[2] * right[2];
    const double v = d[0] * up[0] + d[1] * up[1] + d[2] * up[2];
    const double off = d[0] * nrm[0] + d[1] * nrm[1] + d[2] * nrm[2];
    if (std::fabs(off) > 0.01 || u < 0 || v < 0 || u > W || v > H)
      continue; // not on the façade (roof above it)
    const double fu = u / W * nx, fv = v / H * ny;
    if (std::fabs(fu - std::round(fu)) < 1e-3 || std::fabs(fv - std::round(fv)) < 1e-3)
      continue; // on a cell boundary: either cell is right
    const int i = std::min(nx - 1, static_cast<int>(fu)),
              j = std::min(ny - 1, static_cast<int>(fv));
    ++checked;
    const unsigned char r = color->GetValue(4 * p);
    if (i == 2 && j == 1)
    {
      nodata += (r == 107 || r == 158) && color->GetValue(4 * p + 1) == r;
      continue;
    }
    const int expected = static_cast<int>((i + nx * j) / 31.0 * 255.0 + 0.5);
    exact += std::abs(r - expected) <= 1;
  }
  ASSERT_GT(checked, 1000);
  EXPECT_GT(nodata, 0);
  const long nanPixels = checked - exact - nodata;
  EXPECT_LE(nanPixels, checked / 1000)
    << exact << " exact, " << nodata << " no-data of " << checked;
}

// A user's VTK array (here the height of every point) as the thematic value:
// point values interpolate linearly, so each pixel's grey level is its own
// G-buffer height, normalised.
TEST(ThematicArray, PointArrayColoursEveryPixelByItsValue)
{
  GK gk;
  gk.Triangulator->Update();
  vtkNew<vtkPolyData> withHeight;
  withHeight->ShallowCopy(gk.Triangulator->GetOutput());
  vtkNew<vtkFloatArray> z;
  z->SetName("height");
  for (vtkIdType i = 0; i < withHeight->GetNumberOfPoints(); ++i)
    z->InsertNextValue(static_cast<float>(withHeight->GetPoint(i)[2]));
  withHeight->GetPointData()->AddArray(z);
  double b[6];
  withHeight->GetBounds(b);
  gk.Panorama->SetInputData(0, withHeight);
  vtkPanoramaPass* pass = gk.Panorama->GetPanoramaPass();
  pass->SetThematicArray("height");
  unsigned char grey[1024];
  vtkThematicColorMap::GetTable("grey", grey);
  pass->SetColorTable(grey);
  pass->SetThematicRange(b[4], b[5]);
  gk.Panorama->Update();
  vtkImageData* img = gk.Panorama->GetOutput();
  auto* color = vtkUnsignedCharArray::SafeDownCast(img->GetPointData()->GetArray("Color"));
  auto* pos = vtkFloatArray::SafeDownCast(img->GetPointData()->GetArray("WorldPosition"));
  auto* cam = vtkIntArray::SafeDownCast(img->GetPointData()->GetArray("CameraId"));
  long covered = 0, exact = 0;
  for (vtkIdType p = 0; p < cam->GetNumberOfTuples(); ++p)
  {
    if (cam->GetValue(p) < 0)
      continue;
    ++covered;
    const int expected =
      static_cast<int>((pos->GetComponent(p, 2) - b[4]) / (b[5] - b[4]) * 255.0 + 0.5);
    exact += std::abs(color->GetValue(4 * p) - expected) <= 1;
  }
  ASSERT_GT(covered, 10000);
  EXPECT_GE(exact, covered - covered / 1000) << exact << " of " << covered;
}

TEST(ThematicArray, PanoramaSpaceRasterAndItsSize)
{
  GK gk;
  vtkPanoramaPass* pass = gk.Panorama->GetPanoramaPass();
  gk.Panorama->Update(); // the rig's size is known once rendered
  int dims[3];
  gk.Panorama->GetOutput()->GetDimensions(dims);
  std::string message;
  vtkNew<vtkCallbackCommand> cb;
  cb->SetClientData(&message);
  cb->SetCallback([](vtkObject*, unsigned long, void* cd, void* call) {
    *static_cast<std::string*>(cd) += static_cast<const char*>(call);
  });
  pass->AddObserver(vtkCommand::ErrorEvent, cb);
  pass->SetCameraRig(gk.Rig->GetOutput());
  EXPECT_FALSE(pass->SetPanoramaRaster(
    dims[0] + 1, dims[1], std::vector<float>((dims[0] + 1) * dims[1], 0.5f)));
  EXPECT_NE(message.find("the panorama is"), std::string::npos) << message;
  std::vector<float> ramp(static_cast<std::size_t>(dims[0]) * dims[1]);
  for (int j = 0; j < dims[1]; ++j)
    for (int i = 0; i < dims[0]; ++i)
      ramp[static_cast<std::size_t>(j) * dims[0] + i] = static_cast<float>(i) / (dims[0] - 1);
  ASSERT_TRUE(pass->SetPanoramaRaster(dims[0], dims[1], ramp));
  unsigned char grey[1024];
  vtkThematicColorMap::GetTable("grey", grey);
  pass->SetColorTable(grey);
  pass->SetThematicRange(0, 1);
  gk.Panorama->Modified();
  gk.Panorama->Update();
  auto* color =
    vtkUnsignedCharArray::SafeDownCast(gk.Panorama->GetOutput()->GetPointData()->GetArray("Color"));
  auto* cam =
    vtkIntArray::SafeDownCast(gk.Panorama->GetOutput()->GetPointData()->GetArray("CameraId"));
  long covered = 0, exact = 0;
  for (vtkIdType p = 0; p < cam->GetNumberOfTuples(); ++p)
  {
    if (cam->GetValue(p) < 0)
      continue;
    ++covered;
    const int i = static_cast<int>(p % dims[0]);
    exact += std::abs(color->GetValue(4 * p) - static_cast<int>(ramp[p] * 255.0f + 0.5f)) <= 1;
    (void)i;
  }
  ASSERT_GT(covered, 10000);
  EXPECT_EQ(exact, covered);
}

// ---- Solar exposure

TEST(SolarExposure, SunPositionAgreesWithTheSolsticeAndEquinoxAltitudes)
{
  // Berlin 52.52 N 13.40 E: noon altitude 90 - 52.52 + 23.44 at the June
  // solstice, 90 - 52.52 at the March equinox (declination about 0).
  auto noon = [](int month, int day) {
    double best = -90;
    for (double h = 9; h < 14; h += 1.0 / 60)
    {
      double el, az;
      vtkSolarExposure::SunPosition(52.52, 13.40, 2025, month, day, h, el, az);
      best = std::max(best, el);
    }
    return best;
  };
  EXPECT_NEAR(noon(6, 21), 90 - 52.52 + 23.44, 0.1);
  EXPECT_NEAR(noon(3, 20), 90 - 52.52, 0.5);
  double el, az;
  vtkSolarExposure::SunPosition(52.52, 13.40, 2025, 6, 21, 11.1, el, az); // ~ local solar noon
  EXPECT_NEAR(az, 180, 3) << "noon sun due south";
  EXPECT_NEAR(vtkSolarExposure::ClearSkyDNI(90), 1353 * std::pow(0.7, 1.0), 5) << "air mass 1";
}

// Boxes as vtkCityGMLBuildingReader delivers them: one building per box.
vtkSmartPointer<vtkPolyData> Boxes(const std::vector<std::array<double, 6>>& boxes)
{
  vtkNew<vtkBuildingPolygonBuilder> builder;
  for (std::size_t b = 0; b < boxes.size(); ++b)
  {
    const auto& x = boxes[b];
    const std::string name = "B" + std::to_string(b);
    builder->AddBuilding(name);
    const double c[4][2] = { { x[0], x[2] }, { x[1], x[2] }, { x[1], x[3] }, { x[0], x[3] } };
    for (int i = 0; i < 4; ++i)
    {
      const auto& p = c[i];
      const auto& q = c[(i + 1) % 4];
      builder->AddPolygon(
        { { p[0], p[1], x[4] }, { q[0], q[1], x[4] }, { q[0], q[1], x[5] }, { p[0], p[1], x[5] } },
        vtkCityGMLBuildingReader::WallSurface, name + "_W" + std::to_string(i));
    }
    builder->AddPolygon({ { c[0][0], c[0][1], x[5] }, { c[1][0], c[1][1], x[5] },
                          { c[2][0], c[2][1], x[5] }, { c[3][0], c[3][1], x[5] } },
      vtkCityGMLBuildingReader::RoofSurface, name + "_R");
    builder->AddPolygon({ { c[0][0], c[0][1], x[4] }, { c[3][0], c[3][1], x[4] },
                          { c[2][0], c[2][1], x[4] }, { c[1][0], c[1][1], x[4] } },
      vtkCityGMLBuildingReader::GroundSurface, name + "_G");
  }
  return builder->Build();
}

struct Scene
{
  vtkNew<vtkFacadeExtractor> Extractor;
  vtkNew<vtkCityGMLTriangulator> Triangulator;
  vtkNew<vtkSolarExposure> Solar;
  explicit Scene(vtkPolyData* pd)
  {
    this->Extractor->SetInputData(pd);
    this->Extractor->Update();
    this->Triangulator->SetInputData(pd);
    this->Triangulator->Update();
    this->Solar->SetInputData(this->Triangulator->GetOutput());
    this->Solar->SetFacadesData(this->Extractor->GetFacadeTable());
    this->Solar->SetLatitude(48.0);
    this->Solar->SetLongitude(11.0);
    this->Solar->SetResolution(2.0);
  }
  // Mean kWh/m² of building b's façade whose normal is closest to (nx, ny).
  double Facing(int b, double nx, double ny)
  {
    vtkTable* ft = this->Extractor->GetFacadeTable();
    vtkDataArray* n = vtkDataArray::SafeDownCast(ft->GetColumnByName("Normal"));
    vtkIdType best = -1;
    double dot = -2;
    for (vtkIdType r = 0; r < ft->GetNumberOfRows(); ++r)
    {
      if (ft->GetValueByName(r, "BuildingIndex").ToInt() != b)
        continue;
      const double d = n->GetComponent(r, 0) * nx + n->GetComponent(r, 1) * ny;
      if (d > dot)
      {
        dot = d;
        best = r;
      }
    }
    return this->Solar->GetFacadeMean(best);
  }
};

TEST(SolarExposure, SouthFacadeGetsMoreThanNorth)
{
  auto pd = Boxes({ { { 0, 10, 0, 10, 0, 6 } } });
  Scene s(pd);
  ASSERT_TRUE(s.Solar->UpdatePiece(0, 1, 0));
  const double south = s.Facing(0, 0, -1), north = s.Facing(0, 0, 1);
  EXPECT_GT(south, 2 * north) << south << " vs " << north << " kWh/m2";
  std::cout << "48 N: south wall " << south << ", north wall " << north << " kWh/m2 per year\n";
  EXPECT_GT(north, 0) << "early-morning and late-evening summer sun reaches north walls";
}

// The annual direct irradiation of an unshadowed south wall against an
// estimate computed here independently: Cooper's (1969) declination,
// solar time without the equation of time, air mass 1/cos(z), every day of
// the year in 10-minute steps. The class samples the 21st of each month
// with the NOAA equations: the two agree within 5 %.
TEST(SolarExposure, UnshadowedSouthWallMatchesAnIndependentEstimate)
{
  auto pd = Boxes({ { { 0, 10, 0, 10, 0, 6 } } });
  Scene s(pd);
  s.Solar->ShadowsOff();
  s.Solar->SetTimeStepMinutes(10);
  ASSERT_TRUE(s.Solar->UpdatePiece(0, 1, 0));
  const double ours = s.Facing(0, 0, -1);
  const double lat = 48.0 * M_PI / 180;
  double whSum = 0;
  for (int n = 1; n <= 365; ++n)
  {
    const double decl = 23.45 * M_PI / 180 * std::sin(2 * M_PI * (284 + n) / 365.0);
    for (double t = 5.0 / 60; t < 24; t += 10.0 / 60)
    {
      const double ha = (t - 12) * 15 * M_PI / 180;
      const double sinEl =
        std::sin(lat) * std::sin(decl) + std::cos(lat) * std::cos(decl) * std::cos(ha);
      if (sinEl <= 0)
        continue;
      const double cosZ = sinEl;
      const double dni = 1353 * std::pow(0.7, std::pow(1 / cosZ, 0.678));
      // Sun vector (east, north, up) from hour angle and declination.
      const double e = -std::cos(decl) * std::sin(ha);
      const double nn =
        std::sin(decl) * std::cos(lat) - std::cos(decl) * std::sin(lat) * std::cos(ha);
      const double cosine = -nn; // south normal (0, -1, 0)
      if (cosine > 0)
        whSum += dni * cosine * (10.0 / 60);
      (void)e;
    }
  }
  const double independent = whSum / 1000;
  EXPECT_NEAR(ours, independent, 0.05 * independent) << ours << " vs " << independent << " kWh/m2";
  std::cout << "unshadowed south wall: " << ours << " kWh/m2, independent estimate " << independent
            << "\n";
}

TEST(SolarExposure, AFacadeBehindATallerNeighbourGetsLess)
{
  const std::array<double, 6> small = { { 0, 10, 0, 10, 0, 5 } };
  const std::array<double, 6> tall = { { -5, 15, -16, -6, 0, 30 } }; // 6 m south of it
  Scene alone(Boxes({ small }));
  ASSERT_TRUE(alone.Solar->UpdatePiece(0, 1, 0));
  Scene shaded(Boxes({ small, tall }));
  shaded.Solar->SetBuildingIndex(0);
  ASSERT_TRUE(shaded.Solar->UpdatePiece(0, 1, 0));
  const double a = alone.Facing(0, 0, -1), b = shaded.Facing(0, 0, -1);
  EXPECT_LT(b, 0.5 * a) << b << " shaded vs " << a << " alone";
  std::cout << "south wall behind a 30 m neighbour: " << b << " kWh/m2, alone " << a << "\n";
  EXPECT_GT(shaded.Solar->GetRayCount(), 0);
}

// Regression image: the Gauss-Krüger building's panorama coloured by its
// computed solar exposure (inferno), shadows of its own L-wing included.
TEST(SolarExposure, ThematicPanoramaRegressionImage)
{
  GK gk;
  gk.Triangulator->Update();
  vtkNew<vtkSolarExposure> solar;
  solar->SetInputConnection(gk.Triangulator->GetOutputPort());
  solar->SetFacadesConnection(gk.Extractor->GetOutputPort(1));
  solar->SetResolution(0.5);
  ASSERT_TRUE(solar->UpdatePiece(0, 1, 0));
  std::vector<float> layers, frames;
  int w, h, n;
  solar->GetRasters()->BuildTextures(
    gk.Rig->GetOutput(), gk.Extractor->GetFacadeTable(), layers, w, h, n, frames);
  vtkPanoramaPass* pass = gk.Panorama->GetPanoramaPass();
  pass->SetThematic(w, h, n, layers, frames);
  unsigned char table[1024];
  vtkThematicColorMap::GetTable("inferno", table);
  pass->SetColorTable(table);
  gk.Panorama->Update();
  vtkImageData* img = gk.Panorama->GetOutput();
  const std::string baseline = std::string(URBANLENS_BASELINE_DIR) + "/TestThematicSolarGK.png";
  vtkNew<vtkImageData> colour;
  colour->ShallowCopy(img);
  colour->GetPointData()->SetActiveScalars("Color");
  if (std::getenv("URBANLENS_UPDATE_BASELINES"))
  {
    vtkNew<vtkPNGWriter> png;
    png->SetInputData(colour);
    png->SetFileName(baseline.c_str());
    png->Write();
    GTEST_SKIP() << "baseline rewritten: " << baseline;
  }
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(baseline.c_str());
  reader->Update();
  vtkDataArray* a = reader->GetOutput()->GetPointData()->GetScalars();
  vtkDataArray* b = img->GetPointData()->GetArray("Color");
  ASSERT_NE(a, nullptr) << "missing baseline " << baseline;
  ASSERT_EQ(a->GetNumberOfTuples(), b->GetNumberOfTuples());
  long differ = 0;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
    for (int k = 0; k < 3; ++k)
      differ += std::fabs(a->GetComponent(i, k) - b->GetComponent(i, k)) > 2;
  EXPECT_LE(differ, a->GetNumberOfTuples() / 1000) << "pixels differing from " << baseline;
}

TEST(SolarExposure, RastersRoundTripThroughTheIndex)
{
  auto pd = Boxes({ { { 0, 10, 0, 10, 0, 6 } } });
  Scene s(pd);
  ASSERT_TRUE(s.Solar->UpdatePiece(0, 1, 0));
  const std::string dir = Temp + "/solar_box";
  std::string error;
  ASSERT_TRUE(WriteSolar(s.Solar, dir, &error)) << error;
  vtkNew<vtkFacadeRasters> loaded;
  vtkTable* ft = s.Extractor->GetFacadeTable();
  ASSERT_TRUE(loaded->Load(dir + "/index.json", ft)) << loaded->GetErrorMessage();
  for (vtkIdType r = 0; r < ft->GetNumberOfRows(); ++r)
  {
    const auto* a = loaded->GetRasterOfFacade(r);
    const auto* b = s.Solar->GetRasters()->GetRasterOfFacade(r);
    ASSERT_TRUE(a && b);
    ASSERT_EQ(a->Values.size(), b->Values.size());
    for (std::size_t i = 0; i < a->Values.size(); ++i)
      EXPECT_FLOAT_EQ(a->Values[i], b->Values[i]);
  }
}

// Pieces (the ranks of an MPI run) split the façades round robin; together,
// normalised by the largest of their maxima, they are the whole run's
// rasters value for value, and an empty piece is no error.
TEST(SolarExposure, PiecesTogetherAreTheWholeRun)
{
  auto pd = Boxes({ { { 0, 10, 0, 10, 0, 6 } }, { { 14, 20, -3, 4, 0, 9 } } });
  Scene whole(pd);
  ASSERT_TRUE(whole.Solar->UpdatePiece(0, 1, 0));
  vtkTable* ft = whole.Extractor->GetFacadeTable();
  const int pieces = 3;
  std::vector<std::unique_ptr<Scene>> parts;
  double largest = 0;
  for (int p = 0; p < pieces; ++p)
  {
    parts.emplace_back(new Scene(pd));
    ASSERT_TRUE(parts.back()->Solar->UpdatePiece(p, pieces, 0));
    largest = std::max(largest, parts.back()->Solar->GetMaximum());
  }
  EXPECT_EQ(largest, whole.Solar->GetMaximum());
  int owned = 0;
  for (vtkIdType r = 0; r < ft->GetNumberOfRows(); ++r)
  {
    const auto* expected = whole.Solar->GetRasters()->GetRasterOfFacade(r);
    ASSERT_TRUE(expected);
    int owners = 0;
    for (auto& part : parts)
    {
      part->Solar->SetNormalisation(largest);
      const auto* mine = part->Solar->GetRasters()->GetRasterOfFacade(r);
      if (!mine)
        continue;
      ++owners;
      ASSERT_EQ(mine->Values, expected->Values) << "facade row " << r;
    }
    EXPECT_EQ(owners, 1) << "facade row " << r;
    owned += owners;
  }
  EXPECT_EQ(owned, ft->GetNumberOfRows());
  // More pieces than façades: the extra ones are empty, not failures.
  Scene extra(pd);
  EXPECT_TRUE(extra.Solar->UpdatePiece(999, 1000, 0));
  EXPECT_EQ(extra.Solar->GetRasters()->GetNumberOfRasters(), 0);
}

// Aborting the vtkAlgorithm way: an observer of the first ProgressEvent
// sets AbortExecute. The update stops there, says so (GetAborted; an abort
// is no error), and keeps nothing of the run (nor of the run before it);
// Write() refuses rather than writing a partial set; the next update runs
// in full again.
TEST(SolarExposure, AbortAfterTheFirstProgressEventKeepsNothing)
{
  auto pd = Boxes({ { { 0, 10, 0, 10, 0, 6 } }, { { 14, 24, 0, 10, 0, 9 } } });
  Scene s(pd);
  ASSERT_TRUE(s.Solar->UpdatePiece(0, 1, 0));
  const long long fullRays = s.Solar->GetRayCount();
  const double fullMaximum = s.Solar->GetMaximum();
  ASSERT_GT(s.Solar->GetRasters()->GetNumberOfRasters(), 0);
  std::vector<double> fractions;
  vtkNew<vtkCallbackCommand> abort;
  abort->SetClientData(&fractions);
  abort->SetCallback([](vtkObject* caller, unsigned long, void* client, void* data) {
    static_cast<std::vector<double>*>(client)->push_back(*static_cast<double*>(data));
    static_cast<vtkSolarExposure*>(caller)->AbortExecuteOn();
  });
  const unsigned long tag = s.Solar->AddObserver(vtkCommand::ProgressEvent, abort);
  std::string errors;
  vtkNew<vtkCallbackCommand> onError;
  onError->SetClientData(&errors);
  onError->SetCallback([](vtkObject*, unsigned long, void* cd, void* call) {
    *static_cast<std::string*>(cd) += static_cast<const char*>(call);
  });
  s.Solar->AddObserver(vtkCommand::ErrorEvent, onError);
  s.Solar->Modified(); // nothing changed since the first update: a pipeline would not run again
  s.Solar->UpdatePiece(0, 1, 0);
  EXPECT_EQ(fractions.size(), 1u) << "no progress after the abort";
  EXPECT_TRUE(s.Solar->GetAborted());
  EXPECT_EQ(errors, "") << "cancelled, not failed";
  EXPECT_EQ(s.Solar->GetOutput()->GetNumberOfPartitionedDataSets(), 0u);
  EXPECT_EQ(s.Solar->GetRasters()->GetNumberOfRasters(), 0)
    << "no raster of the aborted (or the earlier) run";
  EXPECT_EQ(s.Solar->GetMaximum(), 0.0);
  EXPECT_LT(s.Solar->GetRayCount(), fullRays / 10) << "stopped at the first row, not at the end";
  const std::string dir = Temp + "/solar_aborted";
  std::remove((dir + "/index.json").c_str()); // left by an earlier run
  std::string error;
  EXPECT_FALSE(WriteSolar(s.Solar, dir, &error));
  EXPECT_EQ(error, dir + ": no solar exposure to write (no completed update)");
  struct stat st;
  EXPECT_NE(::stat((dir + "/index.json").c_str(), &st), 0) << "no index written";
  std::ostringstream printed;
  s.Solar->Print(printed);
  EXPECT_NE(printed.str().find("AbortExecute: On"), std::string::npos) << printed.str();
  // The flag is the caller's for one run: the next update clears it and runs in full.
  s.Solar->RemoveObserver(tag);
  ASSERT_TRUE(s.Solar->UpdatePiece(0, 1, 0));
  EXPECT_FALSE(s.Solar->GetAborted());
  EXPECT_EQ(s.Solar->GetRayCount(), fullRays);
  EXPECT_EQ(s.Solar->GetMaximum(), fullMaximum);
}
}

namespace
{
// Collects an object's ErrorEvent texts.
struct Errors
{
  std::string Text;
  vtkNew<vtkCallbackCommand> Callback;
  explicit Errors(vtkObject* o)
  {
    this->Callback->SetClientData(&this->Text);
    this->Callback->SetCallback([](vtkObject*, unsigned long, void* cd, void* call) {
      *static_cast<std::string*>(cd) += static_cast<const char*>(call);
    });
    o->AddObserver(vtkCommand::ErrorEvent, this->Callback);
  }
};

// Counts an algorithm's executions.
struct Runs
{
  int Count = 0;
  vtkNew<vtkCallbackCommand> Callback;
  explicit Runs(vtkObject* o)
  {
    this->Callback->SetClientData(&this->Count);
    this->Callback->SetCallback(
      [](vtkObject*, unsigned long, void* cd, void*) { ++*static_cast<int*>(cd); });
    o->AddObserver(vtkCommand::StartEvent, this->Callback);
  }
};

double FieldValue(vtkFieldData* fd, const char* name)
{
  vtkDataArray* a = fd->GetArray(name);
  return a ? a->GetTuple1(0) : std::nan("");
}
}

// As a pipeline algorithm: the reader's triangles on port 0 and the façade
// extractor's table on port 1, connected, give the documented collection
// (one image per façade lying on it), valued as the directly set inputs
// give them; a piece request deals out the façades without running the
// inputs again, and a new normalisation does not run the analysis again.
TEST(SolarExposure, PipelineOutputIsOneImagePerFacade)
{
  vtkNew<vtkCityGMLBuildingReader> reader;
  reader->SetFileName((std::string(URBANLENS_DATA_DIR) + "/CityGML_v2.gml").c_str());
  vtkNew<vtkCityGMLTriangulator> triangulator;
  triangulator->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkFacadeExtractor> extractor;
  extractor->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkSolarExposure> solar;
  solar->SetInputConnection(0, triangulator->GetOutputPort());
  solar->SetFacadesConnection(extractor->GetOutputPort(1));
  solar->SetResolution(2.0);
  solar->SetTimeStepMinutes(120);
  Runs readerRuns(reader), solarRuns(solar);
  ASSERT_TRUE(solar->UpdatePiece(0, 1, 0));
  vtkTable* ft = extractor->GetFacadeTable();
  ASSERT_GT(ft->GetNumberOfRows(), 4);

  // The direct path: the same inputs as data objects.
  vtkNew<vtkSolarExposure> direct;
  direct->SetInputData(triangulator->GetOutput());
  direct->SetFacadesData(ft);
  direct->SetResolution(2.0);
  direct->SetTimeStepMinutes(120);
  ASSERT_TRUE(direct->UpdatePiece(0, 1, 0));

  vtkPartitionedDataSetCollection* out = solar->GetOutput();
  ASSERT_EQ(out->GetNumberOfPartitionedDataSets(), static_cast<unsigned>(ft->GetNumberOfRows()));
  EXPECT_EQ(FieldValue(out->GetFieldData(), "Maximum"), direct->GetMaximum());
  EXPECT_EQ(FieldValue(out->GetFieldData(), "Normalisation"), direct->GetMaximum());
  EXPECT_EQ(FieldValue(out->GetFieldData(), "RayCount"), direct->GetRayCount());
  EXPECT_EQ(FieldValue(out->GetFieldData(), "Piece"), 0);
  EXPECT_EQ(FieldValue(out->GetFieldData(), "NumberOfPieces"), 1);
  auto* normal = vtkDataArray::SafeDownCast(ft->GetColumnByName("Normal"));
  for (unsigned b = 0; b < out->GetNumberOfPartitionedDataSets(); ++b)
  {
    auto* image = vtkImageData::SafeDownCast(out->GetPartition(b, 0));
    ASSERT_NE(image, nullptr) << b;
    vtkFieldData* fd = image->GetFieldData();
    const vtkIdType r = static_cast<vtkIdType>(FieldValue(fd, "FacadeRow"));
    EXPECT_EQ(r, static_cast<vtkIdType>(b)) << "façade-table order";
    const std::string id = ft->GetValueByName(r, "BuildingId").ToString();
    const int facade = ft->GetValueByName(r, "FacadeIndex").ToInt();
    auto* ids = vtkStringArray::SafeDownCast(fd->GetAbstractArray("BuildingId"));
    ASSERT_NE(ids, nullptr);
    EXPECT_EQ(ids->GetValue(0), id);
    EXPECT_EQ(FieldValue(fd, "FacadeIndex"), facade);
    EXPECT_EQ(FieldValue(fd, "BuildingIndex"), ft->GetValueByName(r, "BuildingIndex").ToInt());
    EXPECT_EQ(FieldValue(fd, "MeanIrradiation"), direct->GetFacadeMean(r));
    EXPECT_EQ(std::string(out->GetMetaData(b)->Get(vtkCompositeDataSet::NAME())),
      id + "_facade" + std::to_string(facade));
    const vtkFacadeRasters::Raster* raster = direct->GetRasters()->GetRasterOfFacade(r);
    ASSERT_NE(raster, nullptr);
    int dims[3];
    image->GetDimensions(dims);
    ASSERT_EQ(dims[0], raster->Width + 1);
    ASSERT_EQ(dims[1], raster->Height + 1);
    vtkDataArray* kwh = image->GetCellData()->GetArray("Irradiation");
    vtkDataArray* unit = image->GetCellData()->GetArray("NormalisedIrradiation");
    ASSERT_TRUE(kwh && unit);
    EXPECT_EQ(image->GetCellData()->GetScalars(), kwh);
    for (int j = 0; j < raster->Height; ++j)
      for (int i = 0; i < raster->Width; ++i)
      {
        const vtkIdType cell = i + static_cast<vtkIdType>(j) * raster->Width;
        ASSERT_EQ(kwh->GetTuple1(cell), direct->GetCellValue(r, i, j)) << r << " " << i << " " << j;
        ASSERT_EQ(unit->GetTuple1(cell), raster->At(i, j)) << r << " " << i << " " << j;
      }
    // On its façade: the image's third axis is the façade normal, its
    // corners 0 and the last the façade's.
    double d[3], n[3];
    image->TransformContinuousIndexToPhysicalPoint(0, 0, 1, d);
    double o[3];
    image->TransformContinuousIndexToPhysicalPoint(0, 0, 0, o);
    normal->GetTuple(r, n);
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(d[k] - o[k], n[k], 1e-9);
  }
  EXPECT_EQ(readerRuns.Count, 1);
  EXPECT_EQ(solarRuns.Count, 1);

  // One scale for all pieces: the output's normalised values follow, the analysis is not run.
  const long long rays = solar->GetRayCount();
  solar->SetNormalisation(2 * solar->GetMaximum());
  solar->UpdatePiece(0, 1, 0);
  EXPECT_EQ(solarRuns.Count, 1) << "SetNormalisation ran the analysis again";
  EXPECT_EQ(solar->GetRayCount(), rays);
  auto* first = vtkImageData::SafeDownCast(out->GetPartition(0, 0));
  EXPECT_FLOAT_EQ(first->GetCellData()->GetArray("NormalisedIrradiation")->GetTuple1(0),
    static_cast<float>(direct->GetCellValue(0, 0, 0) / (2 * direct->GetMaximum())));
  EXPECT_EQ(FieldValue(out->GetFieldData(), "Normalisation"), 2 * direct->GetMaximum());

  // Piece 1 of 2: the odd rows, the inputs not read again.
  ASSERT_TRUE(solar->UpdatePiece(1, 2, 0));
  EXPECT_EQ(solarRuns.Count, 2);
  EXPECT_EQ(readerRuns.Count, 1) << "the inputs are read whole, once, for any piece";
  EXPECT_EQ(solar->GetPiece(), 1);
  EXPECT_EQ(solar->GetNumberOfPieces(), 2);
  EXPECT_EQ(FieldValue(out->GetFieldData(), "Piece"), 1);
  ASSERT_EQ(
    out->GetNumberOfPartitionedDataSets(), static_cast<unsigned>(ft->GetNumberOfRows() / 2));
  for (unsigned b = 0; b < out->GetNumberOfPartitionedDataSets(); ++b)
  {
    vtkFieldData* fd = out->GetPartition(b, 0)->GetFieldData();
    const vtkIdType r = static_cast<vtkIdType>(FieldValue(fd, "FacadeRow"));
    EXPECT_EQ(r, 2 * static_cast<vtkIdType>(b) + 1);
    EXPECT_EQ(solar->GetCellValue(r, 0, 0), direct->GetCellValue(r, 0, 0));
  }
}

// Bad input fails the update with a vtkErrorMacro (ErrorEvent) of one line,
// and leaves nothing: a building without façades, a façade table that is
// not vtkFacadeExtractor's, a site of unknown latitude.
TEST(SolarExposure, BadInputIsAnErrorOfTheUpdate)
{
  auto pd = Boxes({ { { 0, 10, 0, 10, 0, 6 } } });
  Scene s(pd);
  Errors errors(s.Solar);
  vtkNew<vtkCallbackCommand> quiet; // the executive's "returned failure" repeats it
  s.Solar->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, quiet);
  auto fails = [&](const std::string& message) {
    errors.Text.clear();
    EXPECT_FALSE(s.Solar->UpdatePiece(0, 1, 0)) << message;
    EXPECT_NE(errors.Text.find(message), std::string::npos) << errors.Text;
    EXPECT_EQ(errors.Text.find("returned failure"), std::string::npos) << errors.Text;
    EXPECT_EQ(s.Solar->GetOutput()->GetNumberOfPartitionedDataSets(), 0u);
    EXPECT_EQ(s.Solar->GetRasters()->GetNumberOfRasters(), 0);
    EXPECT_EQ(s.Solar->GetMaximum(), 0.0);
    EXPECT_FALSE(WriteSolar(s.Solar, Temp + "/solar_failed"));
  };
  ASSERT_TRUE(s.Solar->UpdatePiece(0, 1, 0)) << errors.Text;
  EXPECT_EQ(errors.Text, "");
  ASSERT_GT(s.Solar->GetOutput()->GetNumberOfPartitionedDataSets(), 0u);
  s.Solar->SetBuildingIndex(7); // one building: index 0
  fails("solar exposure: no façades selected");
  s.Solar->SetBuildingIndex(-1);
  vtkNew<vtkTable> empty;
  s.Solar->SetFacadesData(empty);
  fails("solar exposure: the façade table lacks columns of vtkFacadeExtractor");
  s.Solar->SetFacadesData(s.Extractor->GetFacadeTable());
  s.Solar->SetLatitude(std::nan(""));
  fails("solar exposure: the site's latitude/longitude are unknown");
}

// The reading side as a pipeline algorithm: solar's rasters written with
// their index and read back by vtkFacadeRasterReader on the extractor's
// table are the same images, value for value (`Value` is
// `NormalisedIrradiation`: EXR floats are stored exactly), laid out alike,
// and lie on their façades as the table (not the shared placement) says.
TEST(FacadeRasterReader, PipelineReadsSolarsIndexBackOntoTheSameImages)
{
  GK gk; // the same file's reader, triangulator and extractor, connected
  vtkNew<vtkSolarExposure> solar;
  solar->SetInputConnection(0, gk.Triangulator->GetOutputPort());
  solar->SetFacadesConnection(gk.Extractor->GetOutputPort(1));
  solar->SetResolution(1.5);
  solar->SetTimeStepMinutes(120);
  ASSERT_TRUE(solar->UpdatePiece(0, 1, 0));
  const std::string dir = Temp + "/raster_reader_solar";
  std::string error;
  ASSERT_TRUE(WriteSolar(solar, dir, &error)) << error;

  vtkNew<vtkFacadeRasterReader> reader;
  reader->SetFileName((dir + "/index.json").c_str());
  reader->SetFacadesConnection(gk.Extractor->GetOutputPort(1));
  Errors errors(reader);
  Runs cityRuns(gk.Reader), readerRuns(reader);
  ASSERT_TRUE(reader->UpdatePiece(0, 1, 0)) << errors.Text;
  EXPECT_EQ(errors.Text, "");
  EXPECT_EQ(cityRuns.Count, 0) << "the façade table is read as it is, not made again";
  reader->UpdatePiece(0, 1, 0);
  EXPECT_EQ(readerRuns.Count, 1) << "nothing changed: no second read";

  vtkTable* ft = gk.Extractor->GetFacadeTable();
  vtkPartitionedDataSetCollection* expected = solar->GetOutput();
  vtkPartitionedDataSetCollection* out = reader->GetOutput();
  ASSERT_GT(ft->GetNumberOfRows(), 4);
  ASSERT_EQ(out->GetNumberOfPartitionedDataSets(), static_cast<unsigned>(ft->GetNumberOfRows()));
  ASSERT_EQ(out->GetNumberOfPartitionedDataSets(), expected->GetNumberOfPartitionedDataSets());
  EXPECT_EQ(reader->GetRasters()->GetNumberOfRasters(), ft->GetNumberOfRows());
  auto column = [ft](const char* name, vtkIdType r, double* v) {
    vtkDataArray::SafeDownCast(ft->GetColumnByName(name))->GetTuple(r, v);
  };
  for (unsigned b = 0; b < out->GetNumberOfPartitionedDataSets(); ++b)
  {
    SCOPED_TRACE("partitioned data set " + std::to_string(b));
    ASSERT_EQ(out->GetNumberOfPartitions(b), 1u);
    auto* image = vtkImageData::SafeDownCast(out->GetPartition(b, 0));
    auto* solars = vtkImageData::SafeDownCast(expected->GetPartition(b, 0));
    ASSERT_TRUE(image && solars);
    EXPECT_STREQ(out->GetMetaData(b)->Get(vtkCompositeDataSet::NAME()),
      expected->GetMetaData(b)->Get(vtkCompositeDataSet::NAME()));
    int dims[3], solarDims[3];
    image->GetDimensions(dims);
    solars->GetDimensions(solarDims);
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_EQ(dims[k], solarDims[k]);
      EXPECT_EQ(image->GetOrigin()[k], solars->GetOrigin()[k]);
      EXPECT_EQ(image->GetSpacing()[k], solars->GetSpacing()[k]);
      for (int l = 0; l < 3; ++l)
        EXPECT_EQ(image->GetDirectionMatrix()->GetElement(k, l),
          solars->GetDirectionMatrix()->GetElement(k, l));
    }
    vtkFieldData* fd = image->GetFieldData();
    for (const char* name : { "FacadeRow", "BuildingIndex", "FacadeIndex" })
    {
      ASSERT_NE(fd->GetArray(name), nullptr) << name;
      EXPECT_EQ(
        fd->GetArray(name)->GetDataType(), solars->GetFieldData()->GetArray(name)->GetDataType())
        << name;
      EXPECT_EQ(FieldValue(fd, name), FieldValue(solars->GetFieldData(), name)) << name;
    }
    const vtkIdType r = static_cast<vtkIdType>(FieldValue(fd, "FacadeRow"));
    EXPECT_EQ(r, static_cast<vtkIdType>(b)) << "façade-table order";
    auto* ids = vtkStringArray::SafeDownCast(fd->GetAbstractArray("BuildingId"));
    ASSERT_NE(ids, nullptr);
    EXPECT_EQ(ids->GetValue(0), ft->GetValueByName(r, "BuildingId").ToString());

    // The values, cell for cell.
    auto* value = vtkFloatArray::SafeDownCast(image->GetCellData()->GetArray("Value"));
    vtkDataArray* normalised = solars->GetCellData()->GetArray("NormalisedIrradiation");
    ASSERT_TRUE(value && normalised);
    EXPECT_EQ(image->GetCellData()->GetScalars(), value);
    ASSERT_EQ(value->GetNumberOfTuples(), image->GetNumberOfCells());
    ASSERT_EQ(value->GetNumberOfTuples(), normalised->GetNumberOfTuples());
    for (vtkIdType c = 0; c < value->GetNumberOfTuples(); ++c)
      ASSERT_EQ(value->GetValue(c), normalised->GetTuple1(c)) << "cell " << c;
    const vtkFacadeRasters::Raster* raster = reader->GetRasters()->GetRasterOfFacade(r);
    ASSERT_NE(raster, nullptr);
    EXPECT_EQ(raster->Values, solar->GetRasters()->GetRasterOfFacade(r)->Values);

    // On its façade, from the table: the cell corners (0, 0) and (cols, rows)
    // are the façade's left-bottom and right-top corners, the third axis its normal.
    double c[3], ri[3], u[3], n[3];
    column("Centre", r, c);
    column("Right", r, ri);
    column("Up", r, u);
    column("Normal", r, n);
    const double w = ft->GetValueByName(r, "Width").ToDouble(),
                 h = ft->GetValueByName(r, "Height").ToDouble();
    double lb[3], rt[3], off[3];
    image->TransformContinuousIndexToPhysicalPoint(0, 0, 0, lb);
    image->TransformContinuousIndexToPhysicalPoint(dims[0] - 1, dims[1] - 1, 0, rt);
    image->TransformContinuousIndexToPhysicalPoint(0, 0, 1, off);
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_NEAR(lb[k], c[k] - 0.5 * w * ri[k] - 0.5 * h * u[k], 1e-9) << k;
      EXPECT_NEAR(rt[k], c[k] + 0.5 * w * ri[k] + 0.5 * h * u[k], 1e-9) << k;
      EXPECT_NEAR(off[k] - lb[k], n[k], 1e-9) << k;
    }
  }
  std::ostringstream printed;
  reader->Print(printed);
  for (const char* setting :
    { "FileName: ", "MaximumPixels: ", "MaximumTexturePixels: ", "MaximumIndexBytes: " })
    EXPECT_NE(printed.str().find(setting), std::string::npos) << setting;
}

// Bad input fails the update with one vtkErrorMacro naming the index, the
// very text vtkFacadeRasters::Load gives, and leaves nothing: no partition,
// no raster (not even the entries read before the bad one). The limits are
// the reader's settings.
TEST(FacadeRasterReader, BadIndexIsAnErrorOfTheUpdateNamingTheFile)
{
  GK gk;
  vtkTable* ft = gk.Extractor->GetFacadeTable();
  WriteExr(Temp + "/reader_ok.exr", 4, 4, { "Y" }, std::vector<float>(16, 0.25f));
  WriteIndex(Temp + "/reader_good.json", gk.Wall(0), "reader_ok.exr");
  const std::string bad = Temp + "/reader_bad.json", half = Temp + "/reader_half.json";
  std::ofstream(bad) << "[1, 2]\n";
  std::ofstream(half) << "{\"rasters\": [{\"surface\": \"" << gk.Wall(0)
                      << "\", \"file\": \"reader_ok.exr\"}, {\"surface\": \"" << gk.Wall(1)
                      << "\", \"file\": \"reader_missing.exr\"}]}\n";

  vtkNew<vtkFacadeRasterReader> reader;
  reader->SetFacadesConnection(gk.Extractor->GetOutputPort(1));
  Errors errors(reader);
  vtkNew<vtkCallbackCommand> quiet; // the executive's "returned failure" repeats it
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, quiet);
  auto reads = [&](const std::string& file) {
    errors.Text.clear();
    reader->SetFileName(file.c_str());
    const bool ok = reader->UpdatePiece(0, 1, 0) != 0;
    EXPECT_TRUE(ok) << errors.Text;
    EXPECT_GT(reader->GetOutput()->GetNumberOfPartitionedDataSets(), 0u);
    EXPECT_GT(reader->GetRasters()->GetNumberOfRasters(), 0);
  };
  // `named`: the file the message names (the index, or its raster at fault).
  auto fails = [&](const std::string& file, const std::string& named, const std::string& reason) {
    SCOPED_TRACE(file);
    vtkNew<vtkFacadeRasters> direct;
    direct->SetMaximumPixels(reader->GetMaximumPixels());
    EXPECT_FALSE(direct->Load(file, ft));
    const std::string message = direct->GetErrorMessage();
    EXPECT_NE(message.find(named), std::string::npos) << message;
    EXPECT_NE(message.find(reason), std::string::npos) << message;
    errors.Text.clear();
    reader->SetFileName(file.c_str());
    EXPECT_FALSE(reader->UpdatePiece(0, 1, 0));
    // One vtkErrorMacro: "ERROR: In FILE, line N\nCLASS (ADDRESS): " + message.
    EXPECT_EQ(errors.Text.find("ERROR: In "), 0u) << errors.Text;
    EXPECT_EQ(errors.Text.find("ERROR: In ", 1), std::string::npos) << errors.Text;
    const std::size_t at = errors.Text.find("): ");
    ASSERT_NE(at, std::string::npos) << errors.Text;
    std::string reported = errors.Text.substr(at + 3);
    while (!reported.empty() && reported.back() == '\n')
      reported.pop_back();
    EXPECT_EQ(reported, message);
    EXPECT_EQ(reported.find('\n'), std::string::npos) << "one line";
    EXPECT_EQ(errors.Text.find("returned failure"), std::string::npos) << errors.Text;
    EXPECT_EQ(reader->GetOutput()->GetNumberOfPartitionedDataSets(), 0u);
    EXPECT_EQ(reader->GetRasters()->GetNumberOfRasters(), 0);
  };
  reads(Temp + "/reader_good.json");
  fails(bad, bad, "not a raster index");
  reads(Temp + "/reader_good.json");
  fails(half, "reader_missing.exr", "reader_missing.exr: cannot open raster");
  const std::string missing = Temp + "/reader_not_there.json";
  fails(missing, missing, "cannot read raster index");
  reader->SetMaximumPixels(15);
  fails(
    Temp + "/reader_good.json", "reader_ok.exr", "raster of 4 x 4 pixels exceeds the limit of 15");
  reader->SetMaximumPixels(16);
  reads(Temp + "/reader_good.json");
}
