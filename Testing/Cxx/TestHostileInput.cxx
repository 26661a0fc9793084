// SPDX-License-Identifier: BSD-3-Clause
// Hostile and broken input (issue 16): every case is generated here
// (HostileCorpus.h), run as a user would run it, and asserted to end with
// the documented exit code, one clear line naming the file, no output left
// behind, and time and memory under generous ceilings.
#include "HostileCorpus.h"

#include "FootprintPolygons.h"
#include "vtkBookmarkStore.h"
#include "vtkCellData.h"
#include "vtkCityGMLBuildingReader.h"
#include "vtkDataArray.h"
#include "vtkFacadeRasters.h"
#include "vtkImageData.h"
#include "vtkJPEGReader.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkUrbanLensImageReader.h"

#include <gtest/gtest.h>
#include <json/json.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <dirent.h>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace
{
struct Result
{
  int Code = -1;
  std::string Out, Err;
  double Seconds = 0;
};

// A folder of its own per test (ctest runs cases two at a time).
std::string Folder()
{
  const ::testing::TestInfo* t = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string dir =
    std::string(URBANLENS_TEMP_DIR) + "/hostile_" + t->test_suite_name() + "_" + t->name();
  std::system(("rm -rf '" + dir + "' && mkdir -p '" + dir + "'").c_str());
  return dir;
}

std::string Slurp(const std::string& f)
{
  std::ifstream in(f, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs urbanlens under `timeout` (a hang fails as exit 124, not as a stuck suite).
Result Urbanlens(const std::string& dir, const std::string& args)
{
  static int counter = 0;
  const std::string base = dir + "/run" + std::to_string(++counter);
  const std::string cmd = "timeout 120 '" + std::string(URBANLENS_EXECUTABLE) + "' " + args +
    " >'" + base + ".out' 2>'" + base + ".err'";
  const auto start = std::chrono::steady_clock::now();
  const int status = std::system(cmd.c_str());
  Result r;
  r.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.Code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.Out = Slurp(base + ".out");
  r.Err = Slurp(base + ".err");
  std::remove((base + ".out").c_str());
  std::remove((base + ".err").c_str());
  return r;
}

// Largest resident set of any finished child so far (this process runs one case).
double ChildPeakMiB()
{
  struct rusage u;
  ::getrusage(RUSAGE_CHILDREN, &u);
  return u.ru_maxrss / 1024.0;
}

std::vector<std::string> Lines(const std::string& text)
{
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    lines.push_back(line);
  return lines;
}

std::vector<std::string> Entries(const std::string& dir)
{
  std::vector<std::string> names;
  if (DIR* d = ::opendir(dir.c_str()))
  {
    while (dirent* e = ::readdir(d))
      if (e->d_name[0] != '.')
        names.emplace_back(e->d_name);
    ::closedir(d);
  }
  return names;
}

bool Exists(const std::string& path)
{
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

// The refusal every bad input gets: exit 3, one error line naming `file`
// and containing `reason`, no output p.png and no temporary file in `dir`.
void ExpectRefused(
  const Result& r, const std::string& dir, const std::string& file, const std::string& reason)
{
  EXPECT_EQ(r.Code, 3) << r.Err;
  const std::vector<std::string> lines = Lines(r.Err);
  ASSERT_EQ(lines.size(), 1u) << r.Err;
  EXPECT_EQ(lines[0].rfind("urbanlens: error: ", 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find(file), std::string::npos) << lines[0];
  EXPECT_NE(lines[0].find(reason), std::string::npos) << lines[0];
  EXPECT_FALSE(Exists(dir + "/p.png"));
  for (const std::string& e : Entries(dir))
    EXPECT_EQ(e.find(".part"), std::string::npos) << "left behind: " << e;
  EXPECT_LT(r.Seconds, 60.0);
}

std::string Q(const std::string& s)
{
  return "'" + s + "'";
}

Json::Value ParseJson(const std::string& text)
{
  Json::Value v;
  Json::CharReaderBuilder b;
  std::string errors;
  std::istringstream in(text);
  EXPECT_TRUE(Json::parseFromStream(b, in, &v, &errors)) << errors << "\n" << text;
  return v;
}

std::string Box(const std::string& dir, const std::string& texture = "")
{
  const std::string gml = dir + "/box.gml";
  hostile::Write(gml, hostile::Boxes({ "Box" }, texture));
  return gml;
}

// ---------------------------------------------------------------- rasters

TEST(HostileRaster, ThreeDImageIsRefusedNotWrittenPastItsBuffer)
{
  const std::string dir = Folder(), gml = Box(dir), mha = dir + "/volume.mha";
  hostile::Write(mha, hostile::MetaImage3D(4, 4, 3));
  ExpectRefused(
    Urbanlens(
      dir, "panorama " + Q(gml) + " --panorama-raster " + Q(mha) + " -o " + Q(dir + "/p.png")),
    dir, mha, "vtkMetaImageReader images are not read");
  hostile::Write(
    dir + "/index.json", "{\"rasters\": [{\"surface\": \"b0_w0\", \"file\": \"volume.mha\"}]}");
  ExpectRefused(
    Urbanlens(dir,
      "panorama " + Q(gml) + " --thematic " + Q(dir + "/index.json") + " -o " + Q(dir + "/p.png")),
    dir, "volume.mha", "vtkMetaImageReader images are not read");
}

TEST(HostileRaster, ThreePageTIFFIsRefusedAsAVolume)
{
  const std::string dir = Folder(), gml = Box(dir), tif = dir + "/volume.tif";
  hostile::Write(tif, hostile::TIFF(4, 4, 3));
  ExpectRefused(
    Urbanlens(
      dir, "panorama " + Q(gml) + " --panorama-raster " + Q(tif) + " -o " + Q(dir + "/p.png")),
    dir, tif, "is a 3-D image (4 x 4 x 3); a texture or raster is 2-D");
  // One page of the same generator is a raster like any other.
  hostile::Write(dir + "/page.tif", hostile::TIFF(4, 4, 1));
  vtkFacadeRasters::Raster raster;
  std::string error;
  ASSERT_TRUE(vtkFacadeRasters::ReadRaster(dir + "/page.tif", "", raster, error)) << error;
  EXPECT_EQ(raster.Width * raster.Height, 16);
}

TEST(HostileRaster, PNGBombIsRefusedFromItsHeader)
{
  const std::string dir = Folder(), gml = Box(dir), bomb = dir + "/bomb.png";
  // 25000 x 25000 claimed, 8 x 8 present: refused before a byte is decoded.
  hostile::Write(bomb, hostile::PNG(8, 8, 1, 25000, 25000));
  ExpectRefused(
    Urbanlens(
      dir, "panorama " + Q(gml) + " --panorama-raster " + Q(bomb) + " -o " + Q(dir + "/p.png")),
    dir, bomb, "25000 x 25000 pixels exceed the limit");
  EXPECT_LT(ChildPeakMiB(), 1024.0);
}

TEST(HostileRaster, SpecialFilesAreRefusedByTypeWithoutBlocking)
{
  const std::string dir = Folder(), gml = Box(dir);
  // A special file given where a raster or an index is read: refused by
  // its type, before anything opens it (a FIFO would block the read).
  auto refused = [&](const char* option, const std::string& path, const char* reason) {
    ExpectRefused(
      Urbanlens(
        dir, "panorama " + Q(gml) + " " + option + " " + Q(path) + " -o " + Q(dir + "/p.png")),
      dir, path, reason);
  };
  for (const char* name : { "/fifo.png", "/fifo.exr" })
  {
    const std::string fifo = dir + name;
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    refused("--panorama-raster", fifo, "is a FIFO");
  }
  const std::string sub = dir + "/folder.png";
  ASSERT_EQ(::mkdir(sub.c_str(), 0700), 0);
  refused("--panorama-raster", sub, "is a directory");
  const std::string fifoIndex = dir + "/index.json";
  ASSERT_EQ(::mkfifo(fifoIndex.c_str(), 0600), 0);
  refused("--thematic", fifoIndex, "FIFO");
}

struct IndexCase
{
  const char* Name;
  const char* Json;
  const char* Reason;
};

class HostileIndex : public ::testing::TestWithParam<IndexCase>
{};

// Each of these aborted on an uncaught jsoncpp exception, or read a file
// outside the index's folder.
TEST_P(HostileIndex, TypeWrongOrEscapingIndexIsOneLineError)
{
  const std::string dir = Folder(), gml = Box(dir);
  hostile::Write(dir + "/grey.png", hostile::PNG(4, 4, 1));
  hostile::Write(dir + "/../outside_" + GetParam().Name + ".png", hostile::PNG(4, 4, 1));
  ::symlink(
    ("../outside_" + std::string(GetParam().Name) + ".png").c_str(), (dir + "/link.png").c_str());
  const std::string index = dir + "/index.json";
  std::string json = GetParam().Json;
  if (json == "DEEP")
    json = "{\"rasters\": " + std::string(100000, '[') + std::string(100000, ']') + "}";
  const std::size_t at = json.find("OUTSIDE");
  if (at != std::string::npos)
    json.replace(at, 7, "../outside_" + std::string(GetParam().Name) + ".png");
  hostile::Write(index, json);
  ExpectRefused(
    Urbanlens(dir, "panorama " + Q(gml) + " --thematic " + Q(index) + " -o " + Q(dir + "/p.png")),
    dir, index, GetParam().Reason);
}

INSTANTIATE_TEST_SUITE_P(Generated, HostileIndex,
  ::testing::Values(IndexCase{ "NumberEntry", "{\"rasters\": [1]}", "is not a JSON object" },
    IndexCase{ "NotAnObject", "[1, 2]", "not a raster index" },
    IndexCase{ "RastersObject", "{\"rasters\": {\"file\": \"grey.png\"}}", "not a raster index" },
    IndexCase{ "FacadeWord",
      "{\"rasters\": [{\"building\": \"Box\", \"facade\": \"zero\", \"file\": \"grey.png\"}]}",
      "\"facade\" must be a whole number" },
    IndexCase{ "FacadeNegative",
      "{\"rasters\": [{\"building\": \"Box\", \"facade\": -1, \"file\": \"grey.png\"}]}",
      "\"facade\" must be a whole number" },
    IndexCase{ "FileObject", "{\"rasters\": [{\"surface\": \"b0_w0\", \"file\": {}}]}",
      "has no \"file\" string" },
    IndexCase{ "SurfaceNumber", "{\"rasters\": [{\"surface\": 7, \"file\": \"grey.png\"}]}",
      "must be strings" },
    IndexCase{ "ChannelList",
      "{\"rasters\": [{\"surface\": \"b0_w0\", \"file\": \"grey.png\", \"channel\": []}]}",
      "must be strings" },
    IndexCase{ "NoTarget", "{\"rasters\": [{\"file\": \"grey.png\"}]}", "names neither" },
    IndexCase{ "DeepNesting", "DEEP", "not a raster index" },
    IndexCase{ "ParentStep", "{\"rasters\": [{\"surface\": \"b0_w0\", \"file\": \"OUTSIDE\"}]}",
      "leaves the index's folder" },
    IndexCase{ "Absolute", "{\"rasters\": [{\"surface\": \"b0_w0\", \"file\": \"/etc/hostname\"}]}",
      "leaves the index's folder" },
    IndexCase{ "SymlinkOut", "{\"rasters\": [{\"surface\": \"b0_w0\", \"file\": \"link.png\"}]}",
      "leaves the index's folder" }),
  [](const ::testing::TestParamInfo<IndexCase>& info) { return std::string(info.param.Name); });

TEST(HostileRaster, RasterLimitIsASettingWithAClearError)
{
  const std::string dir = Folder();
  hostile::Write(dir + "/grey.png", hostile::PNG(8, 8, 1));
  vtkFacadeRasters::Raster raster;
  std::string error;
  ASSERT_TRUE(vtkFacadeRasters::ReadRaster(dir + "/grey.png", "", raster, error, 64)) << error;
  EXPECT_EQ(raster.Width, 8);
  EXPECT_FALSE(vtkFacadeRasters::ReadRaster(dir + "/grey.png", "", raster, error, 63));
  EXPECT_NE(error.find("8 x 8 pixels exceed the limit of 63"), std::string::npos) << error;
  vtkNew<vtkFacadeRasters> rasters;
  rasters->SetMaximumPixels(0); // clamped to 1
  EXPECT_EQ(rasters->GetMaximumPixels(), 1);
  std::ostringstream print;
  rasters->Print(print);
  EXPECT_NE(print.str().find("MaximumTexturePixels"), std::string::npos);
}

// ---------------------------------------------------------------- images

TEST(HostileImage, ValidPNGDecodesAsVTKsOwnReaderDoes)
{
  const std::string dir = Folder();
  for (int channels : { 1, 3 })
  {
    const std::string file = dir + "/ok" + std::to_string(channels) + ".png";
    hostile::Write(file, hostile::PNG(13, 7, channels));
    vtkNew<vtkImageData> ours;
    std::string error;
    ASSERT_TRUE(vtkUrbanLensImageReader::ReadImage(file, ours, error)) << error;
    vtkNew<vtkPNGReader> vtk; // the oracle: VTK's reader, safe on a complete file
    vtk->SetFileName(file.c_str());
    vtk->Update();
    int a[3], b[3];
    ours->GetDimensions(a);
    vtk->GetOutput()->GetDimensions(b);
    ASSERT_EQ(std::vector<int>(a, a + 3), std::vector<int>(b, b + 3));
    vtkDataArray* s = ours->GetPointData()->GetScalars();
    vtkDataArray* t = vtk->GetOutput()->GetPointData()->GetScalars();
    ASSERT_EQ(s->GetNumberOfComponents(), t->GetNumberOfComponents());
    ASSERT_EQ(s->GetNumberOfTuples(), t->GetNumberOfTuples());
    for (vtkIdType i = 0; i < s->GetNumberOfTuples(); ++i)
      for (int c = 0; c < s->GetNumberOfComponents(); ++c)
        ASSERT_EQ(s->GetComponent(i, c), t->GetComponent(i, c)) << "pixel " << i;
  }
}

// JPEG is decoded with libjpeg directly (VTK's reader leaks on broken
// files): a real photograph of the samples must come out as VTK's reader
// gives it, and every cut of it must be an error.
TEST(HostileImage, JPEGDecodesAsVTKsOwnReaderDoesAndCutsAreErrors)
{
  const std::string photo = std::string(URBANLENS_DATA_DIR) + "/appearance/tex6216354.jpg";
  vtkNew<vtkImageData> ours;
  std::string error;
  ASSERT_TRUE(vtkUrbanLensImageReader::ReadImage(photo, ours, error)) << error;
  vtkNew<vtkJPEGReader> vtk;
  vtk->SetFileName(photo.c_str());
  vtk->Update();
  int a[3], b[3];
  ours->GetDimensions(a);
  vtk->GetOutput()->GetDimensions(b);
  ASSERT_EQ(std::vector<int>(a, a + 3), std::vector<int>(b, b + 3));
  vtkDataArray* s = ours->GetPointData()->GetScalars();
  vtkDataArray* t = vtk->GetOutput()->GetPointData()->GetScalars();
  ASSERT_EQ(s->GetNumberOfComponents(), t->GetNumberOfComponents());
  ASSERT_EQ(s->GetNumberOfTuples(), t->GetNumberOfTuples());
  for (vtkIdType i = 0; i < s->GetNumberOfTuples(); ++i)
    for (int c = 0; c < s->GetNumberOfComponents(); ++c)
      ASSERT_EQ(s->GetComponent(i, c), t->GetComponent(i, c)) << "pixel " << i;

  const std::string dir = Folder(), full = Slurp(photo);
  for (std::size_t keep : { full.size() / 2, std::size_t(200), std::size_t(3) })
  {
    const std::string file = dir + "/cut" + std::to_string(keep) + ".jpg";
    hostile::Write(file, full.substr(0, keep));
    vtkNew<vtkImageData> img;
    EXPECT_FALSE(vtkUrbanLensImageReader::ReadImage(file, img, error)) << keep;
    EXPECT_EQ(error.rfind(file + ": cannot read JPEG image: ", 0), 0u) << error;
  }
}

TEST(HostileImage, TruncatedPNGIsAnErrorNotACrash)
{
  const std::string dir = Folder();
  const std::string full = hostile::PNG(64, 64, 3);
  for (std::size_t keep : { full.size() / 2, full.size() - 20, std::size_t(30), std::size_t(9) })
  {
    const std::string file = dir + "/cut" + std::to_string(keep) + ".png";
    hostile::Write(file, full.substr(0, keep));
    vtkNew<vtkImageData> img;
    std::string error;
    EXPECT_FALSE(vtkUrbanLensImageReader::ReadImage(file, img, error)) << keep;
    EXPECT_EQ(error.rfind(file + ": cannot read PNG image: ", 0), 0u) << error;
    EXPECT_EQ(img->GetNumberOfPoints(), 0);
  }
}

TEST(HostileImage, TruncatedAndHugeTexturesAreWarningsAndThePanoramaIsWritten)
{
  const std::string dir = Folder();
  const std::string full = hostile::PNG(64, 64, 3);
  hostile::Write(dir + "/cut.png", full.substr(0, full.size() / 2));
  const std::string gml = Box(dir, "cut.png");
  Result r = Urbanlens(dir, "panorama " + Q(gml) + " -o " + Q(dir + "/p.png"));
  EXPECT_EQ(r.Code, 0) << r.Err;
  EXPECT_NE(r.Err.find("cut.png: cannot read PNG image"), std::string::npos) << r.Err;
  EXPECT_TRUE(Exists(dir + "/p.png"));

  hostile::Write(dir + "/bomb.png", hostile::PNG(8, 8, 3, 25000, 25000));
  const std::string bombGml = dir + "/bomb.gml";
  hostile::Write(bombGml, hostile::Boxes({ "Box" }, "bomb.png"));
  r = Urbanlens(dir, "panorama " + Q(bombGml) + " -o " + Q(dir + "/q.png"));
  EXPECT_EQ(r.Code, 0) << r.Err;
  EXPECT_NE(r.Err.find("exceed the limit"), std::string::npos) << r.Err;
  EXPECT_TRUE(Exists(dir + "/q.png"));
  EXPECT_LT(r.Seconds, 60.0);
  EXPECT_LT(ChildPeakMiB(), 1536.0);

  ASSERT_EQ(::mkfifo((dir + "/fifo.png").c_str(), 0600), 0);
  hostile::Write(dir + "/fifo.gml", hostile::Boxes({ "Box" }, "fifo.png"));
  r = Urbanlens(dir, "panorama " + Q(dir + "/fifo.gml") + " -o " + Q(dir + "/f.png"));
  EXPECT_EQ(r.Code, 0) << r.Err;
  EXPECT_NE(r.Err.find("is a FIFO"), std::string::npos) << r.Err;
}

// Found by FuzzRasters: VTK 9.1's PNM reader loops forever when the header
// ends before its maximum value.
TEST(HostileImage, FormatsWithUnsafeVTKReadersAreRefused)
{
  const std::string dir = Folder(), file = dir + "/cut.pnm";
  hostile::Write(file, std::string("P5\n3 2\n\x01\x02\x03\x04\x05\x06", 13));
  vtkNew<vtkImageData> img;
  std::string error;
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(vtkUrbanLensImageReader::ReadImage(file, img, error));
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 30.0);
  EXPECT_EQ(
    error, file + ": vtkPNMReader images are not read (UrbanLens reads PNG, JPEG, TIFF and BMP)");
}

// ---------------------------------------------------------------- footprints

TEST(HostileGeometry, NonFiniteCoordinatesNeverReachCGAL)
{
  using urbanlens::PolygonWithHoles2;
  const double nan = std::numeric_limits<double>::quiet_NaN(),
               inf = std::numeric_limits<double>::infinity();
  PolygonWithHoles2 good;
  good.Outer = { { 0, 0 }, { 10, 0 }, { 10, 10 }, { 0, 10 } };
  PolygonWithHoles2 bad;
  bad.Outer = { { 20, 0 }, { nan, 0 }, { 30, 10 }, { 20, 10 } };
  PolygonWithHoles2 huge;
  huge.Outer = { { 1e308, 0 }, { 1.7e308, 0 }, { 1.7e308, 1e308 } };
  PolygonWithHoles2 holed = good;
  holed.Holes = { { { 2, 2 }, { 2, inf }, { 4, 4 } } };
  urbanlens::FootprintResult out;
  // 1e-3 grid: 1.7e308 / 1e-3 overflows to infinity when snapped.
  ASSERT_TRUE(urbanlens::UnionPolygons({ good, bad, huge, holed }, 1e-3, 0.0, 0.1, out));
  EXPECT_NEAR(out.Area, 100.0, 1e-9); // the 10 x 10 square, counted once; the bad hole ignored
  ASSERT_EQ(out.Warnings.size(), 2u);
  EXPECT_NE(out.Warnings[0].find("ground polygon 1 has a non-finite"), std::string::npos)
    << out.Warnings[0];
  EXPECT_NE(out.Warnings[1].find("ground polygon 2 has a non-finite"), std::string::npos)
    << out.Warnings[1];
  EXPECT_FALSE(urbanlens::UnionPolygons({ bad }, 1e-3, 0.05, 0.1, out));
  EXPECT_FALSE(urbanlens::UnionPolygons({ good }, nan, 0.0, 0.1, out));
  const urbanlens::Ring2 hull =
    urbanlens::ConvexHull({ { 0, 0 }, { 1, 0 }, { nan, 5 }, { 0, 1 }, { inf, inf } });
  EXPECT_EQ(hull.size(), 3u);
}

// ---------------------------------------------------------------- XML limits

TEST(HostileXML, OverlongGmlIdIsRefusedWithTheLimitsName)
{
  const std::string dir = Folder();
  const std::string gml = dir + "/longid.gml";
  hostile::Write(gml, hostile::Boxes({ std::string(5000, 'x') }));
  ExpectRefused(Urbanlens(dir, "info " + Q(gml)), dir, gml,
    "gml:id of 5000 bytes (more than MaximumIdLength 4096)");
  // Ids up to the limit are ordinary.
  hostile::Write(gml, hostile::Boxes({ std::string(4000, 'x') }));
  EXPECT_EQ(Urbanlens(dir, "info " + Q(gml)).Code, 0);
}

TEST(HostileXML, HugeTagIsRefusedBeforeExpatRescansIt)
{
  // 3 MiB of attributes in one start tag, no id among them: only the tag
  // limit can refuse it (expat alone accepts it, after re-scanning it).
  const std::string dir = Folder();
  const std::string gml = dir + "/bigtag.gml";
  std::string text = hostile::Boxes({ "Box" });
  const std::string at = "<bldg:Building ";
  text.insert(text.find(at) + at.size(), "name=\"" + std::string(3 << 20, 'y') + "\" ");
  hostile::Write(gml, text);
  ExpectRefused(
    Urbanlens(dir, "info " + Q(gml)), dir, gml, "longer than 1048576 bytes (MaximumTagLength)");
}

// ---------------------------------------------------------------- broken rings

// A box whose second wall's ring is not closed and whose third is a bow tie
// (top corners swapped): one defect of each kind, known by construction.
TEST(HostileGeometry, UnclosedAndSelfIntersectingRingsAreCountedAndWarned)
{
  const std::string dir = Folder();
  const std::string gml = dir + "/rings.gml";
  const std::string good = hostile::Boxes({ "Box" });
  hostile::Write(gml, good);
  const Result clean = Urbanlens(dir, "info " + Q(gml) + " --json");
  ASSERT_EQ(clean.Code, 0) << clean.Err;
  Json::Value v = ParseJson(clean.Out);
  EXPECT_EQ(v["geometry_warnings"]["unclosed_rings"].asInt(), 0);
  EXPECT_EQ(v["geometry_warnings"]["self_intersecting_rings"].asInt(), 0);

  const double x = 390000, y = 5820000, z = 30;
  using P = std::array<double, 3>;
  // Wall 1 runs (x+10, y) -> (x+10, y+10), wall 2 (x+10, y+10) -> (x, y+10).
  const P a1{ x + 10, y, z }, e1{ x + 10, y + 10, z }, a2{ x + 10, y + 10, z }, e2{ x, y + 10, z };
  auto lift = [&](P p) { return P{ p[0], p[1], z + 5 }; };
  std::string bad = good;
  auto replace = [&](const std::string& from, const std::string& to) {
    const std::size_t at = bad.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    bad.replace(at, from.size(), to);
  };
  const std::string closed1 = hostile::Ring("b0_w1_r", { a1, e1, lift(e1), lift(a1) });
  std::string open1 = closed1;
  open1.erase(open1.rfind(' '),
    open1.find("</gml:posList>") - open1.rfind(' ')); // drop z of the closing point
  open1.erase(open1.rfind(' '));                      // and its y
  open1.erase(open1.rfind(' '));                      // and its x
  open1 += "</gml:posList></gml:LinearRing>";
  replace(closed1, open1);
  replace(hostile::Ring("b0_w2_r", { a2, e2, lift(e2), lift(a2) }),
    hostile::Ring("b0_w2_r", { a2, e2, lift(a2), lift(e2) }));
  hostile::Write(gml, bad);
  const Result r = Urbanlens(dir, "info " + Q(gml) + " --json");
  ASSERT_EQ(r.Code, 0) << r.Err;
  v = ParseJson(r.Out);
  EXPECT_EQ(v["geometry_warnings"]["unclosed_rings"].asInt(), 1) << r.Out;
  EXPECT_EQ(v["geometry_warnings"]["self_intersecting_rings"].asInt(), 1) << r.Out;
  EXPECT_NE(r.Err.find("1 rings are not closed"), std::string::npos) << r.Err;
  EXPECT_NE(r.Err.find("polygon 'b0_w1_p' of building 'Box'"), std::string::npos) << r.Err;
  EXPECT_NE(r.Err.find("1 rings intersect themselves"), std::string::npos) << r.Err;
  EXPECT_NE(r.Err.find("polygon 'b0_w2_p'"), std::string::npos) << r.Err;
}

// ---------------------------------------------------------------- big files

// Three 10 m boxes in a row, 10 m apart: B1 is 10 m from B0, B2 30 m.
std::set<std::string> BuildingsRead(const std::string& gml, double radius)
{
  vtkNew<vtkCityGMLBuildingReader> reader;
  reader->SetFileName(gml.c_str());
  reader->AddBuildingId("B0");
  reader->SetNeighbourhoodRadius(radius);
  reader->Update();
  std::set<std::string> ids;
  auto* id = vtkStringArray::SafeDownCast(
    reader->GetOutput()->GetCellData()->GetAbstractArray("BuildingId"));
  for (vtkIdType c = 0; id && c < id->GetNumberOfValues(); ++c)
    ids.insert(id->GetValue(c));
  return ids;
}

TEST(BigFile, OneBuildingIsReadWithItsNeighbourhoodOnly)
{
  const std::string dir = Folder();
  const std::string gml = dir + "/row.gml";
  hostile::Write(gml, hostile::Boxes({ "B0", "B1", "B2" }));
  using Ids = std::set<std::string>;
  EXPECT_EQ(BuildingsRead(gml, -1), (Ids{ "B0" }));
  EXPECT_EQ(BuildingsRead(gml, 9.5), (Ids{ "B0" }));
  EXPECT_EQ(BuildingsRead(gml, 10.5), (Ids{ "B0", "B1" }));
  EXPECT_EQ(BuildingsRead(gml, 29.5), (Ids{ "B0", "B1" }));
  EXPECT_EQ(BuildingsRead(gml, 30.5), (Ids{ "B0", "B1", "B2" }));
}

vtkSmartPointer<vtkImageData> ReadPNG(const std::string& file)
{
  vtkNew<vtkPNGReader> r;
  r->SetFileName(file.c_str());
  r->Update();
  return r->GetOutput();
}

// With --near 25 the camera of B0's east façade stands 25 m out, beyond B1
// (10 to 20 m out), whose east wall faces it and occludes B0's façade (typed
// a roof here so that its colour differs from B0's wall); B2 (30 m out) is
// behind the camera. Reading only B0's neighbourhood
// must give the panorama that reading the whole file gives (the local
// origin differs, so shading may differ by one level of rounding).
TEST(BigFile, PanoramaOfOneBuildingShowsTheNeighboursReadingAllShows)
{
  const std::string dir = Folder();
  const std::string gml = dir + "/row.gml";
  std::string text = hostile::Boxes({ "B0", "B1", "B2" });
  const std::size_t wall = text.find("<bldg:WallSurface gml:id=\"b1_w1\"");
  ASSERT_NE(wall, std::string::npos);
  text.replace(wall + 6, 11, "RoofSurface");
  const std::size_t end = text.find("</bldg:WallSurface>", wall);
  text.replace(end + 7, 11, "RoofSurface");
  hostile::Write(gml, text);
  const Result one =
    Urbanlens(dir, "panorama " + Q(gml) + " --building B0 --near 25 -o " + Q(dir + "/one.png"));
  ASSERT_EQ(one.Code, 0) << one.Err;
  const Result all =
    Urbanlens(dir, "panorama " + Q(gml) + " --all --near 25 -o " + Q(dir + "/all"));
  ASSERT_EQ(all.Code, 0) << all.Err;
  vtkSmartPointer<vtkImageData> a = ReadPNG(dir + "/one.png"), b = ReadPNG(dir + "/all/B0.png");
  int da[3], db[3];
  a->GetDimensions(da);
  b->GetDimensions(db);
  ASSERT_EQ(std::vector<int>(da, da + 3), std::vector<int>(db, db + 3));
  vtkDataArray* pa = a->GetPointData()->GetScalars();
  vtkDataArray* pb = b->GetPointData()->GetScalars();
  ASSERT_EQ(pa->GetNumberOfComponents(), pb->GetNumberOfComponents());
  vtkIdType far = 0;
  for (vtkIdType i = 0; i < pa->GetNumberOfTuples(); ++i)
    for (int c = 0; c < pa->GetNumberOfComponents(); ++c)
      if (std::fabs(pa->GetComponent(i, c) - pb->GetComponent(i, c)) > 1)
      {
        ++far;
        break;
      }
  EXPECT_EQ(far, 0) << "pixels that differ by more than one level of " << pa->GetNumberOfTuples();
}

// ---------------------------------------------------------------- bookmarks

class HostileBookmarks : public ::testing::TestWithParam<IndexCase>
{};

TEST_P(HostileBookmarks, TypeWrongFileIsRefusedWithItsReason)
{
  const std::string dir = Folder(), file = dir + "/b.json";
  std::string json = GetParam().Json;
  if (json == "DEEP")
    json = "{\"bookmarks\": " + std::string(100000, '[') + std::string(100000, ']') + "}";
  if (json == "FIFO")
    ASSERT_EQ(::mkfifo(file.c_str(), 0600), 0);
  else
    hostile::Write(file, json);
  vtkNew<vtkBookmarkStore> store;
  vtkBookmarkStore::Bookmark kept;
  kept.Name = "kept";
  store->Set(kept);
  EXPECT_FALSE(store->Load(file));
  EXPECT_EQ(store->GetErrorMessage().rfind(file + ": ", 0), 0u) << store->GetErrorMessage();
  EXPECT_NE(store->GetErrorMessage().find(GetParam().Reason), std::string::npos)
    << store->GetErrorMessage();
  ASSERT_EQ(store->GetBookmarks().size(), 1u); // a refused file changes nothing
}

#define BM(rest)                                                                                   \
  "{\"bookmarks\": [{\"name\": \"a\", \"position\": [0,0,1], \"focal_point\": [0,0,0], "           \
  "\"view_up\": [0,0,1], \"overview_center\": [0,0]" rest "}]}"

INSTANTIATE_TEST_SUITE_P(Generated, HostileBookmarks,
  ::testing::Values(IndexCase{ "NumberEntry", "{\"bookmarks\": [1]}", "bookmark 1 is incomplete" },
    IndexCase{ "TopLevelList", "[]", "not a bookmark file" },
    IndexCase{ "NameNumber", "{\"bookmarks\": [{\"name\": 5}]}", "bookmark 1 is incomplete" },
    IndexCase{ "AngleWord", BM(", \"view_angle\": \"wide\""), "view angle outside" },
    IndexCase{ "ZoomNegative", BM(", \"overview_zoom\": -2"), "zoom <= 0" },
    IndexCase{ "PositionWords", "{\"bookmarks\": [{\"name\": \"a\", \"position\": [\"x\",0,1]}]}",
      "incomplete" },
    IndexCase{ "DeepNesting", "DEEP", "not a bookmark file" },
    IndexCase{ "Fifo", "FIFO", "not a regular file" },
    // Found by FuzzBookmarks: loaded, but changed by Save().
    IndexCase{ "NameNotUtf8",
      "{\"bookmarks\": [{\"name\": \"s\xff\xffrt\", \"position\": [0,0,1], "
      "\"focal_point\": [0,0,0], \"view_up\": [0,0,1], \"overview_center\": [0,0]}]}",
      "has a name that is not UTF-8" }),
  [](const ::testing::TestParamInfo<IndexCase>& info) { return std::string(info.param.Name); });

TEST(HostileBookmarks, ValidFileStillLoads)
{
  const std::string dir = Folder(), file = dir + "/b.json";
  hostile::Write(file, BM(", \"view_angle\": 40"));
  vtkNew<vtkBookmarkStore> store;
  ASSERT_TRUE(store->Load(file)) << store->GetErrorMessage();
  ASSERT_EQ(store->GetBookmarks().size(), 1u);
  EXPECT_EQ(store->GetBookmarks()[0].ViewAngle, 40.0);
  EXPECT_EQ(store->GetBookmarks()[0].OverviewZoom, 1.0);
}
}

// ---------------------------------------------------------------- batches

TEST(HostileBatch, CollidingIdsGetUniqueNamesAndAWarning)
{
  const std::string dir = Folder(), gml = dir + "/twins.gml";
  // "A/B" and "A_B" sanitise alike; "Same" repeats.
  hostile::Write(gml, hostile::Boxes({ "Same", "Same", "A/B", "A_B" }));
  Result r =
    Urbanlens(dir, "panorama " + Q(gml) + " --all --json --max-size 128 -o " + Q(dir + "/out"));
  ASSERT_EQ(r.Code, 0) << r.Err;
  const Json::Value v = ParseJson(r.Out);
  ASSERT_TRUE(v.isArray());
  ASSERT_EQ(v.size(), 4u);
  std::set<std::string> paths;
  for (const Json::Value& b : v)
  {
    paths.insert(b["outputs"]["png"].asString());
    EXPECT_TRUE(Exists(b["outputs"]["png"].asString()));
  }
  EXPECT_EQ(paths.size(), 4u);
  EXPECT_EQ(Entries(dir + "/out").size(), 4u);
  EXPECT_TRUE(Exists(dir + "/out/Same_2.png"));
  EXPECT_TRUE(Exists(dir + "/out/A_B_2.png"));
  EXPECT_NE(
    r.Err.find("building 'Same' has the output name of an earlier building; written as 'Same_2'"),
    std::string::npos)
    << r.Err;
  // Streamed: "[", one building a line, "]".
  const std::vector<std::string> lines = Lines(r.Out);
  ASSERT_EQ(lines.size(), 6u) << r.Out;
  EXPECT_EQ(lines.front(), "[");
  EXPECT_EQ(lines.back(), "]");

  r = Urbanlens(dir, "panorama " + Q(gml) + " --building Same --json -o " + Q(dir + "/p.png"));
  ExpectRefused(r, dir, gml, "gml:id 'Same' names 2 buildings");
  EXPECT_TRUE(r.Out.empty()) << r.Out;
}

TEST(HostileBatch, FailingGBufferLeavesThePreviousSetAndNoTemporary)
{
  const std::string dir = Folder(), gml = Box(dir);
  hostile::Write(dir + "/p.png", "OLD");
  Result r = Urbanlens(dir,
    "panorama " + Q(gml) + " -o " + Q(dir + "/p.png") + " --gbuffer " + Q(dir + "/missing/p.exr"));
  EXPECT_EQ(r.Code, 4) << r.Err;
  EXPECT_EQ(Slurp(dir + "/p.png"), "OLD");
  for (const std::string& e : Entries(dir))
    EXPECT_EQ(e.find(".part"), std::string::npos) << "left behind: " << e;

  hostile::Write(dir + "/file", "x");
  r = Urbanlens(dir, "panorama " + Q(gml) + " -o " + Q(dir + "/file/p.png"));
  EXPECT_EQ(r.Code, 4) << r.Err;
  ASSERT_EQ(Lines(r.Err).size(), 1u) << r.Err;
  // The OS's reason, not VTK's guess, about the file asked for.
  EXPECT_NE(r.Err.find(dir + "/file/p.png: cannot write: Not a directory"), std::string::npos)
    << r.Err;
}

TEST(HostileBatch, KilledBatchKeepsItsReportAndRemovesTemporaries)
{
  const std::string dir = Folder(), gml = dir + "/many.gml";
  std::vector<std::string> ids;
  for (int i = 0; i < 40; ++i)
    ids.push_back("B" + std::to_string(i));
  hostile::Write(gml, hostile::Boxes(ids));
  const std::string out = dir + "/out", report = dir + "/report.json";
  const pid_t child = ::fork();
  if (child == 0)
  {
    std::freopen(report.c_str(), "w", stdout);
    std::freopen((dir + "/err.txt").c_str(), "w", stderr);
    ::execl(URBANLENS_EXECUTABLE, "urbanlens", "panorama", gml.c_str(), "--all", "--json",
      "--max-size", "256", "-o", out.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Once two buildings are reported, plant a temporary under the child's name
  // (as if a write were under way) and kill the batch.
  const auto start = std::chrono::steady_clock::now();
  while (Lines(Slurp(report)).size() < 3 &&
    std::chrono::steady_clock::now() - start < std::chrono::seconds(60))
    ::usleep(20000);
  const std::string planted = out + "/B39.png.part" + std::to_string(child) + ".png";
  hostile::Write(planted, "half");
  ::kill(child, SIGTERM);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status))
    << "the batch ended before it was killed: " << Slurp(dir + "/err.txt");
  EXPECT_EQ(WTERMSIG(status), SIGTERM);
  EXPECT_FALSE(Exists(planted));
  // Every finished building is a complete line of the report.
  const std::vector<std::string> lines = Lines(Slurp(report));
  ASSERT_GE(lines.size(), 3u) << Slurp(report);
  EXPECT_EQ(lines[0], "[");
  for (std::size_t i = 1; i < lines.size(); ++i)
  {
    std::string line = lines[i];
    if (!line.empty() && line.back() == ',')
      line.pop_back();
    const Json::Value v = ParseJson(line);
    EXPECT_TRUE(Exists(v["outputs"]["png"].asString()));
  }
}

TEST(HostileBatch, SolarRastersAndIndexAreOneSetWithTheOSError)
{
  const std::string dir = Folder(), gml = Box(dir), out = dir + "/solar";
  // index.json occupied by a non-empty folder: the rename onto it fails.
  std::system(("mkdir -p '" + out + "/index.json/keep'").c_str());
  Result r = Urbanlens(dir, "solar " + Q(gml) + " --resolution 2 --step 120 -o " + Q(out));
  EXPECT_EQ(r.Code, 4) << r.Err;
  EXPECT_NE(r.Err.find(out + "/index.json: cannot write: "), std::string::npos) << r.Err;
  EXPECT_TRUE(Exists(out + "/index.json/keep"));
  // The rasters and the index are one set: none of the rasters either.
  for (const std::string& e : Entries(out))
  {
    EXPECT_EQ(e.find(".part"), std::string::npos) << "left behind: " << e;
    EXPECT_EQ(e.find(".exr"), std::string::npos) << "a raster without its index: " << e;
  }
  // And the normal case still writes a readable index.
  const std::string good = dir + "/good";
  r = Urbanlens(dir, "solar " + Q(gml) + " --resolution 2 --step 120 -o " + Q(good));
  ASSERT_EQ(r.Code, 0) << r.Err;
  EXPECT_TRUE(ParseJson(Slurp(good + "/index.json"))["rasters"].isArray());
}

TEST(HostileRaster, SpecialFilesAsTheModelAreRefusedByType)
{
  const std::string dir = Folder(), fifo = dir + "/model.gml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  ExpectRefused(
    Urbanlens(dir, "panorama " + Q(fifo) + " -o " + Q(dir + "/p.png")), dir, fifo, "is a FIFO");
  ExpectRefused(
    Urbanlens(dir, "solar " + Q(fifo) + " -o " + Q(dir + "/s")), dir, fifo, "is a FIFO");
  ExpectRefused(
    Urbanlens(dir, "panorama " + Q(dir) + " -o " + Q(dir + "/p.png")), dir, dir, "is a directory");
  ExpectRefused(Urbanlens(dir, "info " + Q(fifo)), dir, fifo, "is a FIFO");
  ExpectRefused(Urbanlens(dir, "city " + Q(fifo) + " --focus X -o " + Q(dir + "/c.png")), dir, fifo,
    "is a FIFO");
}

TEST(HostileBatch, FailedWriteMidBatchStillPrintsOneValidDocument)
{
  const std::string dir = Folder(), gml = dir + "/three.gml", out = dir + "/out";
  hostile::Write(gml, hostile::Boxes({ "B0", "B1", "B2" }));
  // B1's PNG name is taken by a non-empty folder: its rename fails.
  std::system(("mkdir -p '" + out + "/B1.png/keep'").c_str());
  Result r = Urbanlens(dir, "panorama " + Q(gml) + " --all --json --max-size 128 -o " + Q(out));
  EXPECT_EQ(r.Code, 4) << r.Err;
  EXPECT_NE(r.Err.find(out + "/B1.png: cannot write: "), std::string::npos) << r.Err;
  const Json::Value v = ParseJson(r.Out);
  ASSERT_TRUE(v.isArray()) << r.Out;
  ASSERT_EQ(v.size(), 1u) << r.Out;
  EXPECT_EQ(v[0]["building"].asString(), "B0");
  for (const std::string& e : Entries(out))
    EXPECT_EQ(e.find(".part"), std::string::npos) << "left behind: " << e;
}

TEST(HostileBatch, JsonStaysUtf8WhateverBytesTheCommandLineHolds)
{
  const std::string dir = Folder(), gml = Box(dir);
  const std::string out =
    dir + "/out\xff\xc3(\xed\xa0\x80.png"; // stray byte, cut sequence, surrogate
  Result r = Urbanlens(dir, "panorama " + Q(gml) + " --json --max-size 128 -o " + Q(out));
  ASSERT_EQ(r.Code, 0) << r.Err;
  EXPECT_TRUE(Exists(out));
  hostile::Write(dir + "/report.json", r.Out);
  // iconv, not a copy of our check, decides what is UTF-8.
  EXPECT_EQ(
    std::system(("iconv -f UTF-8 -t UTF-8 '" + dir + "/report.json' >/dev/null 2>&1").c_str()), 0)
    << r.Out;
  const Json::Value v = ParseJson(r.Out);
  EXPECT_NE(v["outputs"]["png"].asString().find("/out\xef\xbf\xbd\xef\xbf\xbd("), std::string::npos)
    << r.Out;
}
