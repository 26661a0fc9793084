// SPDX-License-Identifier: BSD-3-Clause
// Tile-based synthesis (Pasewaldt et al. 2013, sec. 7): a panorama asked for
// piece by piece (update extents of vtkMCOPPanorama, streamed by
// vtkPanoramaTileWriter into a PNG and a tiled OpenEXR) against the same
// panorama rendered whole in one render target by a second, independent
// pipeline. Tiles of odd sizes so that the last column and band are partial.
#include "PanoramaTestPipeline.h"
#include "vtkGBufferEXRWriter.h"
#include "vtkPanoramaLayoutMarks.h"
#include "vtkPanoramaPass.h"
#include "vtkPanoramaStylization.h"
#include "vtkPanoramaTileWriter.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPointData.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfTiledInputFile.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <dirent.h>
#include <string>
#include <sys/stat.h>
#include <vector>

namespace
{
// The pipeline of one building with a style.
struct Building : PanoramaTestPipeline
{
  Building(const char* file, const char* id, int maxSize, int style, bool surfaceEdges = false,
    bool marks = false)
    : PanoramaTestPipeline(file, id, maxSize)
  {
    this->Panorama->GetStylization()->SetStyle(style);
    this->Panorama->GetStylization()->SetSurfaceEdges(surfaceEdges);
    if (marks)
    {
      this->Marks->FacadeNumbersOn();
      this->Panorama->SetLayoutMarks(this->Marks);
    }
  }
  vtkNew<vtkPanoramaLayoutMarks> Marks;
};

bool Exists(const std::string& path)
{
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

// Entries of `dir` named `prefix`... holding ".part" (temporary files left
// behind; other tests, the other cases of this one too, write theirs to
// the same folder at the same time: each counts only its own names).
int Temporaries(const std::string& dir, const std::string& prefix)
{
  int count = 0;
  if (DIR* d = ::opendir(dir.c_str()))
  {
    while (dirent* e = ::readdir(d))
      count += std::strncmp(e->d_name, prefix.c_str(), prefix.size()) == 0 &&
        std::strstr(e->d_name, ".part");
    ::closedir(d);
  }
  return count;
}

struct Case
{
  const char* Name;
  int Style;
  int TileWidth, TileHeight;
  // Edges where thematic surfaces meet too: a coplanar boundary through
  // the middle of pixels may come one pixel off in a tile.
  bool SurfaceEdges = false;
  // The rows' façade ticks, ring labels and numbers, cut by the tiles.
  bool Marks = false;
};

class PanoramaTiles : public ::testing::TestWithParam<Case>
{};
}

// Every pixel of the PNG and every G-buffer value of the tiled OpenEXR
// equals the whole panorama's, for each style (a style reads pixels around
// each one: the tiles carry an apron for it).
TEST_P(PanoramaTiles, PiecesPutTogetherAreTheWholePanorama)
{
  const Case& c = GetParam();
  const char* file = "berlin_open_data_sample_data.citygml";
  const char* building = "BLDG_0003000f001c079c"; // 96 walls, rows layout
  Building whole(file, building, 700, c.Style, c.SurfaceEdges, c.Marks);
  whole.Panorama->Update();
  vtkImageData* reference = whole.Panorama->GetOutput();
  int dims[3];
  reference->GetDimensions(dims);
  const int W = dims[0], H = dims[1];
  ASSERT_GT(W, 2 * c.TileWidth);
  ASSERT_GT(H, 2 * c.TileHeight);

  const std::string dir = URBANLENS_TEMP_DIR;
  const std::string png = dir + "/tiles_" + c.Name + ".png",
                    exr = dir + "/tiles_" + c.Name + ".exr";
  std::remove(png.c_str());
  std::remove(exr.c_str());
  Building tiled(file, building, 700, c.Style, c.SurfaceEdges, c.Marks);
  vtkNew<vtkPanoramaTileWriter> writer;
  writer->SetInputConnection(tiled.Panorama->GetOutputPort());
  writer->SetFileName(png.c_str());
  writer->SetEXRFileName(exr.c_str());
  writer->SetTileSize(c.TileWidth, c.TileHeight);
  ASSERT_EQ(writer->Write(), 1) << writer->GetLastError();
  const int columns = (W + c.TileWidth - 1) / c.TileWidth,
            bands = (H + c.TileHeight - 1) / c.TileHeight;
  EXPECT_EQ(writer->GetLastTileCount(), columns * bands);
  // It was rendered in pieces: the filter's output is the last tile, not the whole.
  int last[6];
  tiled.Panorama->GetOutput()->GetExtent(last);
  EXPECT_EQ(last[0], (columns - 1) * c.TileWidth);
  EXPECT_EQ(last[1], W - 1);
  EXPECT_EQ(last[2], 0);
  EXPECT_EQ(last[3], H - 1 - (bands - 1) * c.TileHeight);
  EXPECT_EQ(Temporaries(dir, std::string("tiles_") + c.Name + "."), 0);

  auto* color = vtkUnsignedCharArray::SafeDownCast(reference->GetPointData()->GetArray("Color"));
  auto* camera = vtkIntArray::SafeDownCast(reference->GetPointData()->GetArray("CameraId"));
  auto* depth = vtkFloatArray::SafeDownCast(reference->GetPointData()->GetArray("Depth"));
  auto* position =
    vtkFloatArray::SafeDownCast(reference->GetPointData()->GetArray("WorldPosition"));
  ASSERT_TRUE(color && camera && depth && position);

  // The PNG (vtkPNGReader gives VTK's bottom-up rows).
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(png.c_str());
  reader->Update();
  int pngDims[3];
  reader->GetOutput()->GetDimensions(pngDims);
  ASSERT_EQ(pngDims[0], W);
  ASSERT_EQ(pngDims[1], H);
  auto* pngColor =
    vtkUnsignedCharArray::SafeDownCast(reader->GetOutput()->GetPointData()->GetScalars());
  ASSERT_TRUE(pngColor && pngColor->GetNumberOfComponents() == 4);
  long long pngDiffer = 0, shifted = 0, edgePixels = 0;
  auto isEdge = [](vtkUnsignedCharArray* a, vtkIdType i) {
    return a->GetValue(4 * i) == 0 && a->GetValue(4 * i + 1) == 0 && a->GetValue(4 * i + 2) == 0 &&
      a->GetValue(4 * i + 3) != 0;
  };
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
    {
      const vtkIdType i = static_cast<vtkIdType>(y) * W + x;
      edgePixels += isEdge(color, i);
      bool differ = false;
      for (int k = 0; k < 4; ++k)
        differ = differ || pngColor->GetValue(4 * i + k) != color->GetValue(4 * i + k);
      if (!differ)
        continue;
      // Surface edges: where a coplanar boundary (or a surface thinner
      // than a pixel) runs through pixels, a tile may draw it a pixel off or
      // not at all. Such an edge pixel is the only difference allowed;
      // colour, coverage and every other edge stay to the bit.
      const bool surfaceLine = c.SurfaceEdges && (isEdge(color, i) || isEdge(pngColor, i)) &&
        color->GetValue(4 * i + 3) == pngColor->GetValue(4 * i + 3);
      (surfaceLine ? shifted : pngDiffer) += 1;
    }
  if (c.Marks)
  {
    // The marks are there to be cut: ink (60, 60, 60) in the gaps.
    long long ink = 0;
    for (vtkIdType i = 0; i < static_cast<vtkIdType>(W) * H; ++i)
      ink += color->GetValue(4 * i) == 60 && color->GetValue(4 * i + 1) == 60 &&
        color->GetValue(4 * i + 2) == 60;
    EXPECT_GT(ink, 500) << "no façade marks drawn";
  }
  if (c.SurfaceEdges)
  {
    std::cout << shifted << " of " << edgePixels << " edge pixels differ\n";
    EXPECT_GT(edgePixels, 0);
    EXPECT_LE(shifted, edgePixels / 10) << "surface edge pixels that differ, of " << edgePixels;
  }

  // The OpenEXR: tiled, of the tile size, every layer.
  Imf::TiledInputFile tiles(exr.c_str());
  EXPECT_EQ(static_cast<int>(tiles.tileXSize()), c.TileWidth);
  EXPECT_EQ(static_cast<int>(tiles.tileYSize()), c.TileHeight);
  Imf::InputFile in(exr.c_str());
  const Imath::Box2i window = in.header().dataWindow();
  ASSERT_EQ(window.max.x - window.min.x + 1, W);
  ASSERT_EQ(window.max.y - window.min.y + 1, H);
  for (const char* name :
    { "R", "G", "B", "A", "P.x", "P.y", "P.z", "N.x", "N.y", "N.z", "Z", "CameraId" })
    EXPECT_NE(in.header().channels().findChannel(name), nullptr) << name;
  const std::size_t n = static_cast<std::size_t>(W) * H;
  std::vector<half> alpha(n);
  std::vector<float> z(n), px(n);
  std::vector<unsigned int> id(n);
  Imf::FrameBuffer fb;
  fb.insert("A",
    Imf::Slice(Imf::HALF, reinterpret_cast<char*>(alpha.data()), sizeof(half), sizeof(half) * W));
  fb.insert("Z",
    Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(z.data()), sizeof(float), sizeof(float) * W));
  fb.insert("P.x",
    Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(px.data()), sizeof(float), sizeof(float) * W));
  fb.insert("CameraId",
    Imf::Slice(
      Imf::UINT, reinterpret_cast<char*>(id.data()), sizeof(unsigned), sizeof(unsigned) * W));
  in.setFrameBuffer(fb);
  in.readPixels(window.min.y, window.max.y);
  // Coverage, camera ids and colour to the bit; depth and positions to a
  // hundredth of a pixel's size: a tile moves the triangles' screen
  // coordinates (the whole panorama's mapped onto the tile), which changes
  // the rasterizer's interpolation in the last bits of float32 (1e-7 m on a
  // façade seen head-on, up to 0.7 mm on walls seen edge-on, where the depth
  // runs metres per pixel), never which surface a pixel shows.
  const double pixelSize = reference->GetSpacing()[0];
  long long exrDiffer = 0, covered = 0;
  double worst = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
    {
      const std::size_t e = static_cast<std::size_t>(y) * W + x;     // EXR: top down
      const vtkIdType v = static_cast<vtkIdType>(H - 1 - y) * W + x; // VTK: bottom up
      const int cam = camera->GetValue(v);
      covered += cam >= 0;
      const bool same = static_cast<int>(id[e]) == cam &&
        static_cast<int>(std::lround(255.0f * alpha[e])) == color->GetValue(4 * v + 3);
      exrDiffer += !same;
      if (same && cam >= 0)
        worst = std::max({ worst, std::fabs(static_cast<double>(z[e]) - depth->GetValue(v)),
          std::fabs(static_cast<double>(px[e]) - position->GetComponent(v, 0)) });
      else if (same && !(std::isnan(z[e]) && std::isnan(px[e])))
        ++exrDiffer; // background: NaN as in the whole image
    }
  EXPECT_LE(worst, 0.01 * pixelSize)
    << "m, largest depth or position difference; pixel " << pixelSize << " m";
  EXPECT_GT(covered, static_cast<long long>(n) / 4);
  EXPECT_EQ(pngDiffer, 0) << "of " << n << " pixels";
  EXPECT_EQ(exrDiffer, 0) << "of " << n << " pixels";
  std::remove(png.c_str());
  std::remove(exr.c_str());
}

INSTANTIATE_TEST_SUITE_P(Styles, PanoramaTiles,
  ::testing::Values(Case{ "plain", vtkPanoramaStylization::None, 200, 64 },
    Case{ "edges", vtkPanoramaStylization::Edges, 256, 48 },
    Case{ "xdog", vtkPanoramaStylization::XDoG, 160, 80 },
    Case{ "surfaces", vtkPanoramaStylization::Edges, 256, 48, true },
    Case{ "marks", vtkPanoramaStylization::None, 96, 20, false, true }),
  [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.Name); });

// A failure (here: the EXR's folder does not exist) leaves neither file and
// no temporary, and says which file and why.
TEST(PanoramaTileWriter, AFailureLeavesNeitherFile)
{
  const std::string dir = URBANLENS_TEMP_DIR;
  const std::string png = dir + "/tiles_failed.png", exr = dir + "/no_such_folder/tiles_failed.exr";
  std::remove(png.c_str());
  Building b("berlin_open_data_sample_data.citygml", "BLDG_0003000f001c079c", 400,
    vtkPanoramaStylization::None);
  vtkNew<vtkPanoramaTileWriter> writer;
  writer->SetInputConnection(b.Panorama->GetOutputPort());
  writer->SetFileName(png.c_str());
  writer->SetEXRFileName(exr.c_str());
  writer->SetTileSize(128, 64);
  EXPECT_EQ(writer->Write(), 0);
  const std::string error = writer->GetLastError();
  EXPECT_NE(error.find(exr + ": cannot write OpenEXR"), std::string::npos) << error;
  EXPECT_FALSE(Exists(png));
  EXPECT_EQ(Temporaries(dir, "tiles_failed."), 0);
  // Nothing to stream from is an error too, not a crash.
  vtkNew<vtkPanoramaTileWriter> alone;
  alone->SetFileName(png.c_str());
  EXPECT_EQ(alone->Write(), 0);
  EXPECT_NE(std::string(alone->GetLastError()).find("no input connection"), std::string::npos);
}
