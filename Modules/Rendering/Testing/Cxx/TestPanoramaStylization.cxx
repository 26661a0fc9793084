// SPDX-License-Identifier: BSD-3-Clause
// The panorama's stylization stage (vtkPanoramaStylization) on real files:
// the edge pixels against a CPU reference computed from the read-back
// G-buffers of the same rig, and one regression image per style.
//
// Baselines live in ../Data/Baseline; URBANLENS_UPDATE_BASELINES=1 rewrites
// them (and skips the comparison; look at every one before committing).
#include "PanoramaTestPipeline.h"
#include "vtkPanoramaPass.h"
#include "vtkPanoramaStylization.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkTable.h"
#include "vtkTesting.h"
#include "vtkTrivialProducer.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <sstream>
#include <string>

namespace
{
// The pipeline of one building, in the single-row layout of the baselines.
struct Building : PanoramaTestPipeline
{
  Building(const char* file, const char* id, int maxSize)
    : PanoramaTestPipeline(file, id, maxSize)
  {
    this->Rig->SetLayout(vtkMCOPCameraRig::Strip);
  }
};

struct File
{
  const char* Name;
  const char* Path;
  const char* Id; // empty: the file's only building
};

const File Files[] = {
  { "SIG3DHouse", "Building_LOD2-EPSG25832.gml", "" },
  { "BerlinMostWalls", "berlin_open_data_sample_data.citygml", "BLDG_0003000f001c079c" },
  { "DEBTextured", "DEB_LOD2_UUID_cda3726a-7346-4ba8-a393-90964d0c8697.gml", "" },
  // LoD3: windows and doors are surfaces of their own in their walls.
  { "SIG3DHouseLoD3", "Building_LOD3-EPSG25832.gml", "" },
};

template<typename T>
T* Array(vtkImageData* image, const char* name)
{
  return T::SafeDownCast(image->GetPointData()->GetArray(name));
}
}

// The edge style must mark exactly the covered pixels that have a 4-neighbour
// (inside the panorama) on the background, of another camera, more than the
// depth threshold away or with a normal beyond the angle; every other pixel
// keeps its colour to the bit. The reference is computed here, on the CPU,
// from the G-buffers read back without a style.
TEST(PanoramaStylization, EdgesAreExactlyWhereTheGBuffersAreDiscontinuous)
{
  long long causes[5] = { 0, 0, 0, 0, 0 }; // background, camera, depth, normal, surface alone
  for (const File& f : Files)
  {
    SCOPED_TRACE(f.Name);
    Building b(f.Path, f.Id, 1000);
    b.Panorama->Update();
    vtkNew<vtkImageData> plain;
    plain->DeepCopy(b.Panorama->GetOutput());

    vtkPanoramaStylization* style = b.Panorama->GetStylization();
    const double threshold = 0.4, angle = 25.0;
    style->SetStyleToEdges();
    style->SetDepthThreshold(threshold);
    style->SetNormalAngle(angle);
    style->SetEdgeColor(0.2, 0.4, 0.6); // 51, 102, 153 in 8 bits
    b.Panorama->Update();
    vtkImageData* styled = b.Panorama->GetOutput();
    EXPECT_GT(b.Panorama->GetPanoramaPass()->GetLastStylizationTime(), 0.0);

    int dims[3];
    plain->GetDimensions(dims);
    const int W = dims[0], H = dims[1];
    auto* color = Array<vtkUnsignedCharArray>(plain, "Color");
    auto* out = Array<vtkUnsignedCharArray>(styled, "Color");
    auto* camera = Array<vtkIntArray>(plain, "CameraId");
    auto* depth = Array<vtkFloatArray>(plain, "Depth");
    auto* normal = Array<vtkFloatArray>(plain, "Normal");
    ASSERT_TRUE(color && out && camera && depth && normal);
    // The surface numbers come back with the edge style only.
    EXPECT_EQ(plain->GetPointData()->GetArray("SurfaceId"), nullptr);
    auto* surface = Array<vtkIntArray>(styled, "SurfaceId");
    ASSERT_TRUE(surface);
    // The G-buffers are not the stylization's to change.
    for (const char* name : { "CameraId", "Depth", "Normal", "WorldPosition" })
    {
      auto* a = vtkDataArray::SafeDownCast(plain->GetPointData()->GetArray(name));
      auto* c = vtkDataArray::SafeDownCast(styled->GetPointData()->GetArray(name));
      ASSERT_TRUE(a && c);
      EXPECT_EQ(0,
        std::memcmp(a->GetVoidPointer(0), c->GetVoidPointer(0),
          static_cast<std::size_t>(a->GetDataSize()) * a->GetDataTypeSize()))
        << name;
    }

    const float cosine = static_cast<float>(std::cos(angle * M_PI / 180.0));
    long long covered = 0, edges = 0, byCamera = 0, byBackground = 0, byDepth = 0, byNormal = 0,
              bySurfaceAlone = 0, undecided = 0, wrong = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x)
      {
        const vtkIdType i = static_cast<vtkIdType>(y) * W + x;
        const int c = camera->GetValue(i);
        bool edge = false, borderline = false;
        if (c >= 0)
        {
          ++covered;
          EXPECT_GE(surface->GetValue(i), 0) << "a covered pixel without its surface";
          const int dx[4] = { 1, -1, 0, 0 }, dy[4] = { 0, 0, 1, -1 };
          for (int k = 0; k < 4; ++k)
          {
            const int qx = x + dx[k], qy = y + dy[k];
            if (qx < 0 || qy < 0 || qx >= W || qy >= H)
              continue;
            const vtkIdType j = static_cast<vtkIdType>(qy) * W + qx;
            const int cq = camera->GetValue(j);
            if (cq < 0)
            {
              edge = true;
              ++byBackground;
              continue;
            }
            if (cq != c)
            {
              edge = true;
              ++byCamera;
              continue;
            }
            const float dd = std::abs(depth->GetValue(j) - depth->GetValue(i));
            float dot = 0;
            for (int m = 0; m < 3; ++m)
              dot += normal->GetComponent(j, m) * normal->GetComponent(i, m);
            // Within rounding of a threshold the GPU may decide either way.
            if (std::abs(dd - threshold) < 1e-4 || std::abs(dot - cosine) < 1e-5)
              borderline = true;
            if (dd > threshold)
            {
              edge = true;
              ++byDepth;
            }
            if (dot < cosine)
            {
              edge = true;
              ++byNormal;
            }
            // Another thematic surface of the same depth and normal (a
            // window flush with its wall): an edge only the surface target
            // can tell.
            if (surface->GetValue(j) != surface->GetValue(i))
            {
              bySurfaceAlone += !(dd > threshold) && !(dot < cosine);
              edge = true;
            }
          }
        }
        if (borderline && !edge)
        {
          ++undecided;
          continue;
        }
        edges += edge;
        const unsigned char edgeColor[3] = { 51, 102, 153 };
        unsigned char expected[4];
        for (int k = 0; k < 4; ++k)
          expected[k] = edge && k < 3 ? edgeColor[k] : color->GetValue(4 * i + k);
        bool same = true;
        for (int k = 0; k < 4; ++k)
          same = same && out->GetValue(4 * i + k) == expected[k];
        if (!same && ++wrong <= 5)
          ADD_FAILURE() << "pixel (" << x << ", " << y << "): expected "
                        << (edge ? "an edge" : "no edge") << ", got " << int(out->GetValue(4 * i))
                        << " " << int(out->GetValue(4 * i + 1)) << " "
                        << int(out->GetValue(4 * i + 2)) << " " << int(out->GetValue(4 * i + 3));
      }
    EXPECT_EQ(wrong, 0);
    // The check cannot pass on an empty picture, nor on one all edges.
    EXPECT_GT(covered, W * H / 10);
    EXPECT_GT(edges, covered / 200);
    EXPECT_LT(edges, covered / 2);
    EXPECT_GT(byCamera, 0);
    EXPECT_GT(byDepth + byNormal, 0);
    causes[0] += byBackground;
    causes[1] += byCamera;
    causes[2] += byDepth;
    causes[3] += byNormal;
    causes[4] += bySurfaceAlone;
    EXPECT_LT(undecided, covered / 1000 + 1);
    std::cout << f.Name << ": " << W << " x " << H << ", " << covered << " covered, " << edges
              << " edges (neighbour pairs: background " << byBackground << ", camera " << byCamera
              << ", depth " << byDepth << ", normal " << byNormal << ", surface alone "
              << bySurfaceAlone << "), " << undecided << " undecided\n";
  }
  // Every cause is exercised somewhere (the Berlin strip has no background).
  for (long long n : causes)
    EXPECT_GT(n, 0);
}

// The depth and normal criteria each do their own part: with one switched
// off (threshold beyond any step, angle 180) the other still marks edges the
// camera and background steps alone do not.
TEST(PanoramaStylization, DepthAndNormalStepsEachAddEdges)
{
  Building b("berlin_open_data_sample_data.citygml", "BLDG_0003000f001c079c", 800);
  vtkPanoramaStylization* style = b.Panorama->GetStylization();
  style->SetStyleToEdges();
  // Surface boundaries mark most depth and normal steps already.
  style->SurfaceEdgesOff();
  auto count = [&](double depth, double angle) {
    style->SetDepthThreshold(depth);
    style->SetNormalAngle(angle);
    b.Panorama->Update();
    auto* c = Array<vtkUnsignedCharArray>(b.Panorama->GetOutput(), "Color");
    long long n = 0;
    for (vtkIdType i = 0; i < c->GetNumberOfTuples(); ++i)
      n += c->GetValue(4 * i) == 0 && c->GetValue(4 * i + 1) == 0 && c->GetValue(4 * i + 2) == 0 &&
        c->GetValue(4 * i + 3) != 0;
    return n;
  };
  const long long neither = count(1e6, 180.0);
  const long long depthOnly = count(0.3, 180.0);
  const long long normalOnly = count(1e6, 20.0);
  EXPECT_GT(neither, 0);
  EXPECT_GT(depthOnly, neither);
  EXPECT_GT(normalOnly, neither);
}

// Bounded settings are clamped, names map both ways, and PrintSelf shows
// every setting (the pass prints its stylization too).
TEST(PanoramaStylization, ClampsAndPrintsEverySetting)
{
  vtkNew<vtkPanoramaStylization> s;
  s->SetStyle(7);
  EXPECT_EQ(s->GetStyle(), vtkPanoramaStylization::XDoG);
  s->SetNormalAngle(400);
  EXPECT_EQ(s->GetNormalAngle(), 180.0);
  s->SetSigma(0);
  EXPECT_GT(s->GetSigma(), 0.0);
  int style = -1;
  EXPECT_TRUE(vtkPanoramaStylization::StyleFromName("edges", style));
  EXPECT_EQ(style, vtkPanoramaStylization::Edges);
  EXPECT_FALSE(vtkPanoramaStylization::StyleFromName("toon", style));
  EXPECT_EQ(style, vtkPanoramaStylization::Edges);
  s->SetDepthThreshold(0.75);
  s->SetEdgeColor(0.25, 0.5, 1);
  std::ostringstream text;
  s->Print(text);
  for (const char* setting : { "Style: xdog", "DepthThreshold: 0.75", "NormalAngle: 180",
         "SurfaceEdges: On", "EdgeColor: 0.25 0.5 1", "Sigma: ", "K: 1.6", "Sharpness: 20",
         "Epsilon: 0.3", "Phi: 10", "ColorMix: 0", "LastTime" })
    EXPECT_NE(text.str().find(setting), std::string::npos) << setting << " missing from\n"
                                                           << text.str();
  vtkNew<vtkPanoramaPass> pass;
  std::ostringstream passText;
  pass->Print(passText);
  EXPECT_NE(passText.str().find("Stylization:"), std::string::npos);
  EXPECT_NE(passText.str().find("LastStylizationTime"), std::string::npos);
}

// One regression image per style of the panorama's colour as written (RGB).
class StyleImage : public ::testing::TestWithParam<std::pair<int, int>>
{};

TEST_P(StyleImage, MatchesItsBaseline)
{
  const int styleId = GetParam().first;
  const File& f = Files[GetParam().second];
  Building b(f.Path, f.Id, 1000);
  vtkPanoramaStylization* style = b.Panorama->GetStylization();
  style->SetStyle(styleId);
  // XDoG on photographs keeps half their colour; on plain walls, the paper's grey.
  if (styleId == vtkPanoramaStylization::XDoG && GetParam().second == 2)
    style->SetColorMix(0.5);
  b.Panorama->Update();
  // RGB as the PNG shows it, handed on as data (the panorama's extent is
  // known only after it ran).
  vtkImageData* panorama = b.Panorama->GetOutput();
  auto* rgba = Array<vtkUnsignedCharArray>(panorama, "Color");
  ASSERT_NE(rgba, nullptr);
  vtkNew<vtkImageData> image;
  image->SetDimensions(panorama->GetDimensions());
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetName("RGB");
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(rgba->GetNumberOfTuples());
  for (vtkIdType i = 0; i < rgba->GetNumberOfTuples(); ++i)
    for (int k = 0; k < 3; ++k)
      rgb->SetValue(3 * i + k, rgba->GetValue(4 * i + k));
  image->GetPointData()->SetScalars(rgb);
  vtkNew<vtkTrivialProducer> source;
  source->SetOutput(image);
  const std::string name = std::string("TestPanoramaStyle_") +
    vtkPanoramaStylization::GetStyleName(styleId) + "_" + f.Name;
  const std::string baseline = std::string(URBANLENS_BASELINE_DIR) + "/" + name + ".png";
  if (std::getenv("URBANLENS_UPDATE_BASELINES"))
  {
    vtkNew<vtkPNGWriter> png;
    png->SetInputData(image);
    png->SetFileName(baseline.c_str());
    png->Write();
    GTEST_SKIP() << "baseline rewritten: " << baseline;
  }
  vtkNew<vtkTesting> testing;
  testing->AddArgument("-V");
  testing->AddArgument(baseline.c_str());
  testing->AddArgument("-T");
  testing->AddArgument(URBANLENS_TEMP_DIR);
  EXPECT_EQ(testing->RegressionTest(source, 10), vtkTesting::PASSED)
    << "compare " << URBANLENS_TEMP_DIR << "/" << name << ".png with " << baseline;
}

INSTANTIATE_TEST_SUITE_P(PanoramaStylization, StyleImage,
  ::testing::Values(std::make_pair(int(vtkPanoramaStylization::None), 0),
    std::make_pair(int(vtkPanoramaStylization::Edges), 0),
    std::make_pair(int(vtkPanoramaStylization::Edges), 1),
    std::make_pair(int(vtkPanoramaStylization::Edges), 2),
    std::make_pair(int(vtkPanoramaStylization::Edges), 3),
    std::make_pair(int(vtkPanoramaStylization::XDoG), 0),
    std::make_pair(int(vtkPanoramaStylization::XDoG), 2)),
  [](const ::testing::TestParamInfo<std::pair<int, int>>& info) {
    return std::string(vtkPanoramaStylization::GetStyleName(info.param.first)) + "_" +
      Files[info.param.second].Name;
  });
