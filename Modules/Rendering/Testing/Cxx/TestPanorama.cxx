// SPDX-License-Identifier: BSD-3-Clause
// Regression images and G-buffer checks of the MCOP panorama on real files.
//
// Baselines live in ../Data/Baseline; URBANLENS_UPDATE_BASELINES=1 rewrites
// them from the current rendering (look at every one before committing).
#include "vtkBuildingPolygonBuilder.h"
#include "vtkCityGMLBuildingReader.h"
#include "vtkCityGMLTriangulator.h"
#include "vtkFacadeExtractor.h"
#include "vtkGBufferEXRWriter.h"
#include "vtkMCOPCameraRig.h"
#include "vtkMCOPCameraTable.h"
#include "vtkMCOPPanorama.h"
#include "vtkPanoramaAppearance.h"
#include "vtkPanoramaLayoutMarks.h"
#include "vtkPanoramaPass.h"
#include "vtkPanoramaSceneBuilder.h"
#include "vtkPanoramaStylization.h"
#include "vtkPanoramaViewport.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkImageExtractComponents.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLRenderer.h"
#include "vtkOpenGLState.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPropCollection.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderState.h"
#include "vtkRenderWindow.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUrbanLensPalette.h"
#include "vtkWindowToImageFilter.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLImageDataWriter.h"
#include "vtk_glew.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfVecAttribute.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <vector>

namespace
{
using Vec3 = std::array<double, 3>;
double Dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

struct Pipeline
{
  vtkNew<vtkCityGMLBuildingReader> Reader;
  vtkNew<vtkFacadeExtractor> Extractor;
  vtkNew<vtkCityGMLTriangulator> Triangulator;
  vtkNew<vtkMCOPCameraRig> Rig;
  vtkNew<vtkMCOPPanorama> Panorama;
  int Building = 0;

  Pipeline(const std::string& file, const std::string& buildingId, int maxSize,
    int layout = vtkMCOPCameraRig::Strip, double generalize = 0)
  {
    this->Reader->SetFileName((std::string(URBANLENS_DATA_DIR) + "/" + file).c_str());
    this->Extractor->SetInputConnection(this->Reader->GetOutputPort());
    this->Triangulator->SetInputConnection(this->Reader->GetOutputPort());
    this->Rig->SetInputConnection(this->Extractor->GetOutputPort(1));
    // Strip unless asked: the baselines and expectations of one row.
    this->Rig->SetLayout(layout);
    this->Rig->SetGeneralizeTolerance(generalize);
    this->Rig->SetMaximumSize(maxSize);
    this->Extractor->Update();
    vtkTable* bt = this->Extractor->GetBuildingTable();
    for (vtkIdType b = 0; b < bt->GetNumberOfRows(); ++b)
      if (bt->GetValueByName(b, "BuildingId").ToString() == buildingId)
        this->Building = static_cast<int>(b);
    this->Rig->SetBuildingIndex(this->Building);
    this->Panorama->SetInputConnection(0, this->Triangulator->GetOutputPort());
    this->Panorama->SetCameraRigConnection(this->Rig->GetOutputPort());
  }
  vtkTable* Cameras() { return this->Rig->GetOutput(); }
  double Cam(const char* col, vtkIdType row, int comp = 0)
  {
    return vtkDataArray::SafeDownCast(this->Cameras()->GetColumnByName(col))
      ->GetComponent(row, comp);
  }
};

// The panorama shown in a window of exactly its size through the pass (the
// on-screen path, as vtkRegressionTestImage and the app see it).
struct PanoramaWindow
{
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkOpenGLRenderer> Renderer;
  vtkNew<vtkPanoramaPass> Pass;
  vtkNew<vtkPolyDataMapper> Mapper;
  vtkNew<vtkActor> Actor;
  int Width = 0, Height = 0;
  explicit PanoramaWindow(Pipeline& p, bool gbuffers = true)
  {
    this->Pass->SetGBuffers(gbuffers);
    p.Rig->Update();
    p.Triangulator->Update();
    auto* size = vtkIntArray::SafeDownCast(p.Cameras()->GetFieldData()->GetArray("PanoramaSize"));
    this->Width = size->GetValue(0);
    this->Height = size->GetValue(1);
    this->Window->SetOffScreenRendering(true);
    this->Window->SetSize(this->Width, this->Height);
    this->Pass->SetCameraRig(p.Cameras());
    this->Renderer->SetPass(this->Pass);
    this->Mapper->SetInputConnection(p.Triangulator->GetOutputPort());
    this->Actor->SetMapper(this->Mapper);
    this->Renderer->AddActor(this->Actor);
    this->Window->AddRenderer(this->Renderer);
    this->Window->Render();
  }
};

struct Case
{
  const char* Name;
  const char* File;
  const char* Building; // empty: the file's only building
  int Layout;
  double Generalize;
  double MinOnPlane; // share of façade pixels that show the façade's plane
  double MinExact;   // share of those on façades planar to 0.1 mm
};

// The issue's list: the SIG3D house, the Gauss-Krüger L-shaped building,
// the 80-wall round structure, the Berlin building with the most walls,
// the textured DEB_LOD2 building; and the CityGML 3.0 FZK-Haus; all in
// one strip. Then the layouts of issue 13: the 96-wall Berlin building
// wrapped into rows, a Berlin building with a courtyard (its ring in a row
// of its own), and both with the generalized camera path. The courtyard
// building's dormers and eaves stand within NearDistance in front of many
// walls: fewer of its façade pixels show the wall (none what is behind it),
// and fewer of its walls are planar to 0.1 mm.
constexpr int Strip = vtkMCOPCameraRig::Strip, Rows = vtkMCOPCameraRig::Rows;
const char* const BerlinCourtyard = "DEB_LOD2_UUID_c35a998b-a396-4642-86bf-b64e3dbf4b5b";
const Case Cases[] = {
  { "SIG3DHouse", "Building_LOD2-EPSG25832.gml", "", Strip, 0, 0.97, 0.25 },
  { "GaussKruegerL", "CityGML_v2.gml", "", Strip, 0, 0.97, 0.25 },
  { "Round80", "LoD2_32_330_5731_1_NW.gml", "", Strip, 0, 0.97, 0.25 },
  { "BerlinMostWalls", "berlin_open_data_sample_data.citygml", "BLDG_0003000f001c079c", Strip, 0,
    0.97, 0.25 },
  { "DEBTextured", "DEB_LOD2_UUID_cda3726a-7346-4ba8-a393-90964d0c8697.gml", "", Strip, 0, 0.97,
    0.25 },
  { "FZKHaus3", "FZK-Haus-LoD2-KIT-IAI-KHH-B36-V1__v3.gml", "", Strip, 0, 0.97, 0.25 },
  { "BerlinMostWallsRows", "berlin_open_data_sample_data.citygml", "BLDG_0003000f001c079c", Rows, 0,
    0.97, 0.25 },
  { "BerlinCourtyardRows", "berlin_open_data_sample_data.citygml", BerlinCourtyard, Rows, 0, 0.85,
    0.15 },
  { "BerlinCourtyardGeneralized", "berlin_open_data_sample_data.citygml", BerlinCourtyard, Rows,
    0.5, 0.85, 0.15 },
  { "Round80Generalized", "LoD2_32_330_5731_1_NW.gml", "", Rows, 0.3, 0.97, 0.25 },
};

class Panorama : public ::testing::TestWithParam<Case>
{};

TEST_P(Panorama, RegressionImage)
{
  const Case& c = GetParam();
  Pipeline p(c.File, c.Building, 1200, c.Layout, c.Generalize);
  PanoramaWindow view(p);
  vtkRenderWindow* window = view.Window;

  const std::string baseline =
    std::string(URBANLENS_BASELINE_DIR) + "/TestPanorama" + c.Name + ".png";
  if (std::getenv("URBANLENS_UPDATE_BASELINES"))
  {
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    vtkNew<vtkPNGWriter> png;
    png->SetInputConnection(grab->GetOutputPort());
    png->SetFileName(baseline.c_str());
    png->Write();
    // Comparing the run with its own picture would prove nothing.
    GTEST_SKIP() << "baseline rewritten: " << baseline;
  }
  std::string name = std::string("TestPanorama") + c.Name;
  const char* argv[] = { name.c_str(), "-V", baseline.c_str(), "-T", URBANLENS_TEMP_DIR };
  int argc = 5;
  const int result = vtkTesting::Test(argc, const_cast<char**>(argv), window, 10);
  EXPECT_EQ(result, vtkTesting::PASSED)
    << "compare " << URBANLENS_TEMP_DIR << "/" << name << ".png with " << baseline;
}

// Checks every pixel of the G-buffers against the camera rig and the façades.
TEST_P(Panorama, GBuffers)
{
  const Case& c = GetParam();
  Pipeline p(c.File, c.Building, 900, c.Layout, c.Generalize);
  p.Panorama->Update();
  vtkImageData* image = p.Panorama->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  const int W = dims[0], H = dims[1];
  auto* pos = vtkFloatArray::SafeDownCast(image->GetPointData()->GetArray("WorldPosition"));
  auto* nrm = vtkFloatArray::SafeDownCast(image->GetPointData()->GetArray("Normal"));
  auto* depth = vtkFloatArray::SafeDownCast(image->GetPointData()->GetArray("Depth"));
  auto* cam = vtkIntArray::SafeDownCast(image->GetPointData()->GetArray("CameraId"));
  ASSERT_TRUE(pos && nrm && depth && cam);
  double bounds[6];
  p.Reader->GetOutput()->GetBounds(bounds);

  vtkTable* cams = p.Cameras();
  const vtkIdType nc = cams->GetNumberOfRows();
  vtkPolyData* facades = p.Extractor->GetOutput(0);
  auto* fid = vtkIntArray::SafeDownCast(facades->GetCellData()->GetArray("FacadeId"));
  vtkTable* ft = p.Extractor->GetFacadeTable();

  long covered = 0, background = 0, facadePixels = 0, onPlane = 0, exactPixels = 0, area = 0,
       behind = 0;
  double worstExact = 0;
  // Which camera's rectangle holds each pixel (-1: a gap between rows).
  std::vector<int> owner(static_cast<std::size_t>(W) * H, -1);
  for (vtkIdType k = 0; k < nc; ++k)
  {
    const int x0 = static_cast<int>(p.Cam("ViewportX0", k)),
              x1 = static_cast<int>(p.Cam("ViewportX1", k));
    const int y0 = static_cast<int>(p.Cam("ViewportY0", k)),
              y1 = static_cast<int>(p.Cam("ViewportY1", k));
    const Vec3 cp = { p.Cam("Position", k, 0), p.Cam("Position", k, 1), p.Cam("Position", k, 2) };
    const Vec3 d = { p.Cam("Direction", k, 0), p.Cam("Direction", k, 1), p.Cam("Direction", k, 2) };
    const Vec3 u = { p.Cam("ViewUp", k, 0), p.Cam("ViewUp", k, 1), p.Cam("ViewUp", k, 2) };
    const Vec3 r = { d[1] * u[2] - d[2] * u[1], d[2] * u[0] - d[0] * u[2],
      d[0] * u[1] - d[1] * u[0] };
    const double ww = p.Cam("WindowWidth", k), wh = p.Cam("WindowHeight", k);
    // The façades under this camera: one, or (generalized) several.
    const int first = static_cast<int>(p.Cam("FacadeRow", k)),
              count = static_cast<int>(p.Cam("FacadeCount", k));
    struct Facade
    {
      Vec3 C, N;
      bool Planar;
      double Planarity;
      std::vector<std::vector<std::array<double, 2>>>
        Shapes; // its polygons in this camera's (x, y)
    };
    std::vector<Facade> group(static_cast<std::size_t>(count));
    for (int g = 0; g < count; ++g)
    {
      const int row = first + g;
      // Exactness is judged against the analytic plane only where the façade
      // is planar to 0.1 mm (real walls deviate by up to PlanarityTolerance).
      group[g].Planarity = ft->GetValueByName(row, "Planarity").ToDouble();
      group[g].Planar = group[g].Planarity < 1e-4;
      vtkDataArray::SafeDownCast(ft->GetColumnByName("Centre"))->GetTuple(row, group[g].C.data());
      vtkDataArray::SafeDownCast(ft->GetColumnByName("Normal"))->GetTuple(row, group[g].N.data());
      for (vtkIdType cell = 0; cell < facades->GetNumberOfCells(); ++cell)
      {
        if (fid->GetValue(cell) != row)
          continue;
        vtkIdType n;
        const vtkIdType* ids;
        facades->GetCellPoints(cell, n, ids);
        std::vector<std::array<double, 2>> s;
        for (vtkIdType i = 0; i < n; ++i)
        {
          Vec3 q;
          facades->GetPoint(ids[i], q.data());
          const Vec3 e = { q[0] - cp[0], q[1] - cp[1], q[2] - cp[2] };
          s.push_back({ Dot(e, r), Dot(e, u) });
        }
        group[g].Shapes.push_back(s);
      }
    }
    auto inside = [](const Facade& f, double x, double y) {
      for (const auto& s : f.Shapes)
      {
        bool in = false;
        for (std::size_t i = 0, j = s.size() - 1; i < s.size(); j = i++)
          if ((s[i][1] > y) != (s[j][1] > y) &&
            x < (s[j][0] - s[i][0]) * (y - s[i][1]) / (s[j][1] - s[i][1]) + s[i][0])
            in = !in;
        if (in)
          return true;
      }
      return false;
    };
    area += static_cast<long>(x1 - x0) * (y1 - y0);
    for (int j = y0; j < y1; ++j)
    {
      for (int i = x0; i < x1; ++i)
      {
        const vtkIdType px = static_cast<vtkIdType>(j) * W + i;
        ASSERT_EQ(owner[px], -1) << "pixel " << i << "," << j << " in two cameras' rectangles";
        owner[px] = static_cast<int>(k);
        const int id = cam->GetValue(px);
        float P[3], N[3];
        pos->GetTypedTuple(px, P);
        nrm->GetTypedTuple(px, N);
        if (id < 0)
        {
          ++background;
          ASSERT_TRUE(std::isnan(P[0]) && std::isnan(depth->GetValue(px)))
            << "background pixel " << i << "," << j;
          continue;
        }
        ++covered;
        ASSERT_EQ(id, k) << "pixel " << i << "," << j << " lies in camera " << k << "'s rectangle";
        ASSERT_LE(N[0] * d[0] + N[1] * d[1] + N[2] * d[2], 1e-6) << "normal must face the camera";
        for (int a = 0; a < 3; ++a)
        {
          ASSERT_GE(P[a], bounds[2 * a] - 1e-3);
          ASSERT_LE(P[a], bounds[2 * a + 1] + 1e-3);
        }
        // Pixel centre in camera coordinates; the ray through it meets the
        // planes of the camera's façades, and where it falls inside one the
        // pixel shows the nearest such hit (nothing of the model lies
        // within NearDistance in front of these walls).
        const double x = ((i + 0.5 - x0) / (x1 - x0) - 0.5) * ww;
        const double y = ((j + 0.5 - y0) / (y1 - y0) - 0.5) * wh;
        const Vec3 o = { cp[0] + r[0] * x + u[0] * y, cp[1] + r[1] * x + u[1] * y,
          cp[2] + r[2] * x + u[2] * y };
        const Facade* seen = nullptr;
        double tSeen = 1e300;
        for (const Facade& f : group)
        {
          if (!inside(f, x, y))
            continue;
          const double t = Dot({ f.C[0] - o[0], f.C[1] - o[1], f.C[2] - o[2] }, f.N) / Dot(d, f.N);
          if (t < tSeen)
          {
            tSeen = t;
            seen = &f;
          }
        }
        if (!seen)
          continue;
        ++facadePixels;
        const Vec3 e = { P[0] - seen->C[0], P[1] - seen->C[1], P[2] - seen->C[2] };
        if (std::fabs(Dot(e, seen->N)) > 0.01)
        {
          // Off the plane, the pixel may only show something in front of
          // the wall (a roof overhang, a dormer): a wall is not transparent.
          const double along = Dot({ P[0] - o[0], P[1] - o[1], P[2] - o[2] }, d);
          behind += along > tSeen + seen->Planarity + 0.01;
          continue;
        }
        ++onPlane;
        // Exactness, where the pixel shows this very plane (within 0.1 mm;
        // districts have near-duplicate walls a few mm apart).
        if (!seen->Planar || std::fabs(Dot(e, seen->N)) > 1e-4)
          continue;
        ++exactPixels;
        // Exactness: the analytic hit of the pixel's ray with the façade plane.
        for (int a = 0; a < 3; ++a)
          worstExact = std::max(worstExact, std::fabs(P[a] - (o[a] + tSeen * d[a])));
      }
    }
  }
  // Outside every rectangle (the gaps between rows, right of short rows)
  // nothing is drawn; along every pixel line the camera ids only grow:
  // each row is its cameras in order, and rows come in camera order.
  long gaps = 0;
  for (int j = 0; j < H; ++j)
  {
    int last = -1;
    for (int i = 0; i < W; ++i)
    {
      const vtkIdType px = static_cast<vtkIdType>(j) * W + i;
      const int id = cam->GetValue(px);
      if (owner[px] < 0)
      {
        ++gaps;
        ASSERT_EQ(id, -1) << "pixel " << i << "," << j << " is in no camera's rectangle";
        ASSERT_TRUE(std::isnan(pos->GetValue(3 * px)));
      }
      if (id >= 0)
      {
        ASSERT_GE(id, last) << "camera ids along pixel line " << j;
        last = id;
      }
    }
  }
  if (c.Layout == vtkMCOPCameraRig::Rows)
    EXPECT_GT(gaps, 0) << "rows have gaps between them";
  else
    EXPECT_EQ(area, static_cast<long>(W) * H) << "a strip is all cameras";
  EXPECT_GT(covered, 0.3 * area);
  EXPECT_GT(facadePixels, 0.25 * area);
  EXPECT_GE(onPlane, c.MinOnPlane * facadePixels) << onPlane << " of " << facadePixels;
  EXPECT_LE(behind, 0.002 * facadePixels)
    << behind << " façade pixels show what lies behind the wall";
  EXPECT_GT(exactPixels, c.MinExact * onPlane);
  EXPECT_LT(worstExact, 1e-3) << "G-buffer positions must be exact to 1 mm";
  std::cout << c.Name << ": " << W << "x" << H << ", " << covered << " covered, " << background
            << " background, " << onPlane << "/" << facadePixels << " façade pixels on plane ("
            << behind << " behind it), worst " << worstExact * 1000 << " mm over " << exactPixels
            << " pixels of planar façades\n";
}

INSTANTIATE_TEST_SUITE_P(Shipped, Panorama, ::testing::ValuesIn(Cases),
  [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.Name); });

struct CullingCase
{
  const char* Name;
  const char* File;
  const char* Building;
  int MaxSize;
};

class SlabCulling : public ::testing::TestWithParam<CullingCase>
{};

TEST_P(SlabCulling, ChangesNothingButTheWork)
{
  // Culled, each triangle is clipped to each camera's box on the CPU;
  // unculled, the GPU clips every triangle for every camera. On these
  // buildings both show the same surfaces in the same pixels (elsewhere a
  // pixel on a window's edge may differ: the two cut triangles at other
  // places): colour and camera ids exactly,
  // positions and depths to float rounding (the clipped pieces are
  // triangulated differently), normals except where two surfaces meet
  // within that rounding (at most one pixel in a thousand).
  const CullingCase& c = GetParam();
  Pipeline culled(c.File, c.Building, c.MaxSize);
  culled.Panorama->Update();
  Pipeline all(c.File, c.Building, c.MaxSize);
  all.Panorama->SetSlabCulling(false);
  all.Panorama->Update();
  vtkImageData* a = culled.Panorama->GetOutput();
  vtkImageData* b = all.Panorama->GetOutput();
  ASSERT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints());
  const vtkIdType n = a->GetNumberOfPoints();
  auto array = [](vtkImageData* image, const char* name) {
    return image->GetPointData()->GetArray(name);
  };
  {
    vtkDataArray* x = array(a, "CameraId");
    vtkDataArray* y = array(b, "CameraId");
    long differ = 0;
    for (vtkIdType i = 0; i < n; ++i)
      differ += x->GetTuple1(i) != y->GetTuple1(i);
    EXPECT_EQ(differ, 0) << "CameraId";
  }
  // Colours are the same but where a photograph is sampled at texture
  // coordinates interpolated over differently cut pieces (a few pixels,
  // by a level or two).
  long otherColor = 0;
  double worstColor = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    double ca[4], cb[4];
    array(a, "Color")->GetTuple(i, ca);
    array(b, "Color")->GetTuple(i, cb);
    double d = 0;
    for (int k = 0; k < 4; ++k)
      d = std::max(d, std::fabs(ca[k] - cb[k]));
    otherColor += d > 0;
    worstColor = std::max(worstColor, d);
  }
  std::cout << otherColor << " pixels of another colour, by up to " << worstColor << " levels\n";
  EXPECT_LE(otherColor, n / 1000);
  EXPECT_LE(worstColor, 2);
  if (std::string(c.Name) != "DEBTextured")
  {
    EXPECT_EQ(otherColor, 0) << "untextured colours are flat per face";
  }
  long covered = 0, otherNormal = 0;
  double worstPosition = 0, worstDepth = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (array(a, "CameraId")->GetTuple1(i) < 0)
    {
      EXPECT_TRUE(
        std::isnan(array(a, "Depth")->GetTuple1(i)) && std::isnan(array(b, "Depth")->GetTuple1(i)));
      continue;
    }
    ++covered;
    double pa[3], pb[3], na[3], nb[3];
    array(a, "WorldPosition")->GetTuple(i, pa);
    array(b, "WorldPosition")->GetTuple(i, pb);
    array(a, "Normal")->GetTuple(i, na);
    array(b, "Normal")->GetTuple(i, nb);
    for (int k = 0; k < 3; ++k)
      worstPosition = std::max(worstPosition, std::fabs(pa[k] - pb[k]));
    worstDepth = std::max(
      worstDepth, std::fabs(array(a, "Depth")->GetTuple1(i) - array(b, "Depth")->GetTuple1(i)));
    // Triangles of one slightly non-planar wall differ in normal by far
    // less than a degree: a pixel on their shared edge may go either way.
    otherNormal +=
      na[0] * nb[0] + na[1] * nb[1] + na[2] * nb[2] < std::cos(vtkMath::RadiansFromDegrees(1.0));
  }
  std::cout << covered << " covered pixels: worst position " << worstPosition * 1000
            << " mm, worst depth " << worstDepth * 1000 << " mm, " << otherNormal
            << " with another surface's normal (over 1 degree off)\n";
  EXPECT_GT(covered, n / 4);
  EXPECT_LT(worstPosition, 1e-3);
  EXPECT_LT(worstDepth, 1e-3);
  EXPECT_LE(otherNormal, covered / 1000);
  const double ta = static_cast<double>(culled.Panorama->GetLastTriangleCount());
  const double tb = static_cast<double>(all.Panorama->GetLastTriangleCount());
  EXPECT_LT(ta * 5, tb) << "culling should emit far fewer triangles (" << ta << " vs " << tb << ")";
}

INSTANTIATE_TEST_SUITE_P(PanoramaPass, SlabCulling,
  ::testing::Values(CullingCase{ "BerlinMostWalls", "berlin_open_data_sample_data.citygml",
                      "BLDG_0003000f001c079c", 700 },
    CullingCase{ "Round80", "LoD2_32_330_5731_1_NW.gml", "", 800 },
    CullingCase{
      "DEBTextured", "DEB_LOD2_UUID_cda3726a-7346-4ba8-a393-90964d0c8697.gml", "", 800 }),
  [](const ::testing::TestParamInfo<CullingCase>& info) { return std::string(info.param.Name); });

// Values (components) that differ between two arrays of the same shape,
// NaN equal to NaN: 0 means the same to the bit but for NaN payloads.
long long DifferentValues(vtkDataArray* x, vtkDataArray* y)
{
  long long differ = 0;
  for (vtkIdType i = 0; i < x->GetNumberOfTuples(); ++i)
    for (int k = 0; k < x->GetNumberOfComponents(); ++k)
    {
      const double u = x->GetComponent(i, k), v = y->GetComponent(i, k);
      differ += !(u == v || (std::isnan(u) && std::isnan(v)));
    }
  return differ;
}

// The hidden-piece test on every building of the Berlin district and on the
// whole district as one block: the same CPU-clipped geometry with and
// without it must give the same panorama to the bit, every array.
TEST(PanoramaPass, HiddenCullingChangesNotOneBitOnTheBerlinDistrict)
{
  Pipeline p("berlin_open_data_sample_data.citygml", "", 1000);
  const vtkIdType buildings = p.Extractor->GetBuildingTable()->GetNumberOfRows();
  ASSERT_EQ(buildings, 61);
  long long differing = 0, compared = 0, drawnWith = 0, drawnWithout = 0;
  for (int size : { 1000, 2600 })
  {
    for (vtkIdType b = -1; b < buildings; ++b)
    {
      p.Rig->SetMaximumSize(size);
      p.Rig->SetBuildingIndex(static_cast<int>(b));
      p.Panorama->SetHiddenCulling(true);
      p.Panorama->Update();
      vtkNew<vtkImageData> culled;
      culled->DeepCopy(p.Panorama->GetOutput());
      drawnWith += p.Panorama->GetLastTriangleCount();
      p.Panorama->SetHiddenCulling(false);
      p.Panorama->Update();
      vtkImageData* all = p.Panorama->GetOutput();
      drawnWithout += p.Panorama->GetLastTriangleCount();
      ASSERT_EQ(culled->GetNumberOfPoints(), all->GetNumberOfPoints());
      for (const char* name : { "Color", "CameraId", "WorldPosition", "Normal", "Depth" })
      {
        vtkDataArray* x = culled->GetPointData()->GetArray(name);
        vtkDataArray* y = all->GetPointData()->GetArray(name);
        const long long differ = DifferentValues(x, y);
        compared += x->GetNumberOfTuples();
        differing += differ;
        EXPECT_EQ(differ, 0) << name << " of building " << b << (b < 0 ? " (the whole block)" : "")
                             << " at " << size << " px";
      }
    }
  }
  std::cout << 2 * (buildings + 1) << " panoramas, " << compared << " array tuples compared, "
            << differing << " differ; drawn triangles " << drawnWith << " with the test, "
            << drawnWithout << " without\n";
  EXPECT_LT(drawnWith * 2, drawnWithout);
}

// Walls seen at a grazing angle, each with a triangle a hair (1.2-1.5 mm)
// behind it: the GPU's depth there is off by its slope times its sub-pixel
// error, so the hidden-piece test must allow for that or change the picture.
TEST(PanoramaPass, HiddenCullingHoldsForWallsAtGrazingAngles)
{
  const int W = 2000, H = 100;
  struct Setting
  {
    double Pixel, Gap; // metres per pixel, metres behind
    unsigned Seed;
  };
  std::vector<Setting> settings;
  for (const double pixel : { 0.5, 1.0 })
    for (const double gap : { 1.2e-3, 1.5e-3 })
      for (const unsigned seed : { 1u, 2u, 3u })
        settings.push_back({ pixel, gap, seed });
  for (const Setting& setting : settings)
  {
    const double pixel = setting.Pixel, gap = setting.Gap;
    const unsigned seed = setting.Seed;
    const double halfW = 0.5 * W * pixel, halfH = 0.5 * H * pixel;
    const double eye[3] = { 300, 200, 5 }; // looking along +y, up +z
    vtkMCOPCameraTable::Camera camera;
    std::copy(eye, eye + 3, camera.Position);
    camera.WindowWidth = 2 * halfW;
    camera.WindowHeight = 2 * halfH;
    camera.ClipNear = 1e-3;
    camera.ClipFar = 100;
    camera.ViewportX1 = W;
    vtkSmartPointer<vtkTable> rig = vtkMCOPCameraTable::New({ camera }, W, H);
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> cells;
    vtkNew<vtkIntArray> polygons;
    polygons->SetName("PolygonIndex");
    // In the camera's frame: x right, y up, z depth.
    auto add = [&](std::array<std::array<double, 3>, 3> c, int polygon) {
      vtkIdType ids[3];
      for (int k = 0; k < 3; ++k)
        ids[k] = points->InsertNextPoint(eye[0] + c[k][0], eye[1] + c[k][2], eye[2] + c[k][1]);
      cells->InsertNextCell(3, ids);
      polygons->InsertNextValue(polygon);
    };
    const int slots = 100;
    unsigned state = seed;
    auto next = [&state]() { return (state = state * 1664525u + 1013904223u) / 4294967296.0; };
    for (int t = 0; t < slots; ++t)
    {
      // A wall 80-90 degrees from facing the camera, of two triangles.
      const double angle = vtkMath::RadiansFromDegrees(80 + 9.99 * next());
      const double slope = std::tan(angle) * (next() < 0.5 ? 1 : -1), tilt = 0.2 * (next() - 0.5);
      const double centre = -halfW + (t + 0.5) * 2 * halfW / slots;
      const double extent = std::min(0.8 * 2 * halfW / slots, 80 / std::fabs(slope));
      auto z = [&](double x, double y) { return 50 + slope * (x - centre) + tilt * y; };
      const double x0 = centre - extent / 2, x1 = centre + extent / 2, y0 = -0.8 * halfH,
                   y1 = 0.8 * halfH;
      add({ { { x0, y0, z(x0, y0) }, { x1, y0, z(x1, y0) }, { x1, y1, z(x1, y1) } } }, 2 * t);
      add({ { { x0, y0, z(x0, y0) }, { x1, y1, z(x1, y1) }, { x0, y1, z(x0, y1) } } }, 2 * t);
      // Well inside it, a triangle `gap` behind.
      const double b0 = centre - 0.3 * extent, b1 = centre + 0.3 * extent;
      add({ { { b0, -0.5 * halfH, z(b0, -0.5 * halfH) + gap },
            { b1, -0.5 * halfH, z(b1, -0.5 * halfH) + gap },
            { centre, 0.5 * halfH, z(centre, 0.5 * halfH) + gap } } },
        2 * t + 1);
    }
    vtkNew<vtkPolyData> walls;
    walls->SetPoints(points);
    walls->SetPolys(cells);
    walls->GetCellData()->AddArray(polygons);
    vtkNew<vtkMCOPPanorama> panorama;
    panorama->SetInputData(0, walls);
    panorama->SetInputData(1, rig);
    panorama->SetHiddenCulling(true);
    panorama->Update();
    vtkNew<vtkImageData> culled;
    culled->DeepCopy(panorama->GetOutput());
    panorama->SetHiddenCulling(false);
    panorama->Update();
    for (const char* name : { "Color", "WorldPosition", "Depth" })
    {
      vtkDataArray* a = culled->GetPointData()->GetArray(name);
      vtkDataArray* b = panorama->GetOutput()->GetPointData()->GetArray(name);
      const long long differ = DifferentValues(a, b);
      EXPECT_EQ(differ, 0) << name << " at " << pixel << " m/px, " << gap * 1000
                           << " mm behind, seed " << seed;
    }
  }
}

// Colour difference between two panoramas of the same rig: the fraction of
// covered pixels whose RGB differs by more than 24 levels in some channel.
double DifferentFraction(vtkImageData* a, vtkImageData* b)
{
  auto* ca = vtkUnsignedCharArray::SafeDownCast(a->GetPointData()->GetArray("Color"));
  auto* cb = vtkUnsignedCharArray::SafeDownCast(b->GetPointData()->GetArray("Color"));
  auto* id = vtkIntArray::SafeDownCast(a->GetPointData()->GetArray("CameraId"));
  long covered = 0, differ = 0;
  for (vtkIdType i = 0; i < ca->GetNumberOfTuples(); ++i)
  {
    if (id->GetValue(i) < 0)
      continue;
    ++covered;
    for (int k = 0; k < 3; ++k)
      if (std::abs(ca->GetValue(4 * i + k) - cb->GetValue(4 * i + k)) > 24)
      {
        ++differ;
        break;
      }
  }
  return covered ? static_cast<double>(differ) / covered : 0.0;
}

TEST(PanoramaPass, PhotoTexturesOnTheDEBBuilding)
{
  Pipeline textured("DEB_LOD2_UUID_cda3726a-7346-4ba8-a393-90964d0c8697.gml", "", 600);
  textured.Panorama->Update();
  Pipeline plain("DEB_LOD2_UUID_cda3726a-7346-4ba8-a393-90964d0c8697.gml", "", 600);
  plain.Panorama->GetPanoramaPass()->UseTexturesOff();
  plain.Panorama->Update();
  // All 14 walls and the roofs carry photographs in this file.
  EXPECT_GT(DifferentFraction(textured.Panorama->GetOutput(), plain.Panorama->GetOutput()), 0.6);
}

TEST(PanoramaPass, MissingTextureImagesWarnAndKeepThePlainColour)
{
  Pipeline p("DEB_LOD2_UUID_cda3726a-7346-4ba8-a393-90964d0c8697.gml", "", 600);
  p.Triangulator->Update();
  vtkNew<vtkPolyData> moved;
  moved->ShallowCopy(p.Triangulator->GetOutput());
  vtkNew<vtkStringArray> nowhere;
  nowhere->SetName("TextureFiles");
  for (int i = 0; i < 18; ++i)
    nowhere->InsertNextValue("/nonexistent/appearance/tex" + std::to_string(i) + ".jpg");
  moved->GetFieldData()->AddArray(nowhere);
  p.Panorama->SetInputData(0, moved);
  std::string warning;
  vtkNew<vtkCallbackCommand> cb;
  cb->SetClientData(&warning);
  cb->SetCallback([](vtkObject*, unsigned long, void* cd, void* call) {
    *static_cast<std::string*>(cd) += static_cast<const char*>(call);
  });
  p.Panorama->GetPanoramaPass()->AddObserver(vtkCommand::WarningEvent, cb);
  p.Panorama->Update();
  EXPECT_NE(warning.find("18 of 18 texture images could not be read"), std::string::npos)
    << warning;
  Pipeline plain("DEB_LOD2_UUID_cda3726a-7346-4ba8-a393-90964d0c8697.gml", "", 600);
  plain.Panorama->GetPanoramaPass()->UseTexturesOff();
  plain.Panorama->Update();
  EXPECT_EQ(DifferentFraction(p.Panorama->GetOutput(), plain.Panorama->GetOutput()), 0.0);
}

// The GPU frustum overlay marks exactly the pixels whose G-buffer position a
// CPU test puts inside the detail camera's frustum (it washes out the rest).
TEST(PanoramaPass, FrustumOverlayCoversTheExpectedPixels)
{
  Pipeline p("CityGML_v2.gml", "", 800);
  PanoramaWindow view(p);
  vtkRenderWindow* window = view.Window;
  vtkPanoramaPass* pass = view.Pass;
  const int W = view.Width, H = view.Height;
  vtkNew<vtkImageData> gbuffer;
  ASSERT_TRUE(pass->ReadBack(vtkOpenGLRenderWindow::SafeDownCast(window), gbuffer));
  auto grab = [&window]() {
    vtkNew<vtkWindowToImageFilter> g;
    g->SetInput(window);
    g->ReadFrontBufferOff();
    g->Update();
    vtkSmartPointer<vtkImageData> img = vtkSmartPointer<vtkImageData>::New();
    img->DeepCopy(g->GetOutput());
    return img;
  };
  auto plain = grab();

  // A perspective detail camera looking at the building from the south-east.
  vtkNew<vtkCamera> detail;
  double b[6];
  p.Reader->GetOutput()->GetBounds(b);
  detail->SetFocalPoint(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]));
  detail->SetPosition(b[1] + 6, b[2] - 10, b[5] + 2);
  detail->SetViewUp(0, 0, 1);
  detail->SetViewAngle(35);
  detail->SetClippingRange(1, 100);
  const double aspect = 1.5;
  vtkMatrix4x4* m = detail->GetCompositeProjectionTransformMatrix(aspect, -1, 1);
  pass->SetFrustum(m);
  window->Render();
  EXPECT_FALSE(pass->GetLastRenderSynthesized()) << "the overlay needs no new synthesis";
  auto tinted = grab();

  auto* pos = vtkFloatArray::SafeDownCast(gbuffer->GetPointData()->GetArray("WorldPosition"));
  auto* cam = vtkIntArray::SafeDownCast(gbuffer->GetPointData()->GetArray("CameraId"));
  vtkDataArray* c0 = plain->GetPointData()->GetScalars();
  vtkDataArray* c1 = tinted->GetPointData()->GetScalars();
  long expected = 0, shown = 0, mismatch = 0;
  for (vtkIdType i = 0; i < static_cast<vtkIdType>(W) * H; ++i)
  {
    bool inside = false;
    if (cam->GetValue(i) >= 0)
    {
      double P[4] = { pos->GetComponent(i, 0), pos->GetComponent(i, 1), pos->GetComponent(i, 2),
        1 },
             q[4];
      m->MultiplyPoint(P, q);
      inside =
        q[3] > 0 && std::fabs(q[0]) <= q[3] && std::fabs(q[1]) <= q[3] && std::fabs(q[2]) <= q[3];
    }
    bool changed = false;
    for (int k = 0; k < 3; ++k)
      changed |= std::fabs(c0->GetComponent(i, k) - c1->GetComponent(i, k)) > 2;
    // Covered pixels outside the frustum are washed out; inside ones keep their colour.
    const bool outside = cam->GetValue(i) >= 0 && !inside;
    expected += inside;
    shown += changed;
    mismatch += outside != changed;
  }
  EXPECT_GT(expected, 0.05 * W * H);
  EXPECT_LT(expected, 0.95 * W * H);
  EXPECT_LE(mismatch, 0.001 * W * H) << expected << " inside, " << shown << " washed out";
}

TEST(PanoramaPass, OversizedPanoramaIsAnError)
{
  Pipeline p("Building_LOD2-EPSG25832.gml", "", 100000);
  std::string message;
  vtkNew<vtkCallbackCommand> cb;
  cb->SetClientData(&message);
  cb->SetCallback([](vtkObject*, unsigned long, void* cd, void* call) {
    *static_cast<std::string*>(cd) += static_cast<const char*>(call);
  });
  p.Panorama->GetPanoramaPass()->AddObserver(vtkCommand::ErrorEvent, cb);
  p.Panorama->AddObserver(vtkCommand::ErrorEvent, cb);
  p.Panorama->Update();
  EXPECT_NE(message.find("GL_MAX_TEXTURE_SIZE"), std::string::npos) << message;
}

TEST(GBufferEXRWriter, RoundTripWithGeoreference)
{
  Pipeline p("CityGML_v2.gml", "", 400);
  p.Panorama->Update();
  vtkImageData* image = p.Panorama->GetOutput();
  const std::string file = std::string(URBANLENS_TEMP_DIR) + "/gbuffer_roundtrip.exr";
  vtkNew<vtkGBufferEXRWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(file.c_str());
  writer->SetCompression(vtkGBufferEXRWriter::PIZ);
  writer->SetNumberOfThreads(2);
  writer->Write();
  ASSERT_STREQ(writer->GetLastError(), "");

  Imf::InputFile in(file.c_str());
  const Imath::Box2i dw = in.header().dataWindow();
  const int W = dw.max.x - dw.min.x + 1, H = dw.max.y - dw.min.y + 1;
  int dims[3];
  image->GetDimensions(dims);
  ASSERT_EQ(W, dims[0]);
  ASSERT_EQ(H, dims[1]);
  EXPECT_EQ(in.header().compression(), Imf::PIZ_COMPRESSION);
  // Each channel in the type its values need, and nothing else.
  const std::pair<const char*, Imf::PixelType> channels[] = { { "R", Imf::HALF },
    { "G", Imf::HALF }, { "B", Imf::HALF }, { "A", Imf::HALF }, { "P.x", Imf::FLOAT },
    { "P.y", Imf::FLOAT }, { "P.z", Imf::FLOAT }, { "N.x", Imf::FLOAT }, { "N.y", Imf::FLOAT },
    { "N.z", Imf::FLOAT }, { "Z", Imf::FLOAT }, { "CameraId", Imf::UINT } };
  int count = 0;
  for (auto it = in.header().channels().begin(); it != in.header().channels().end(); ++it)
    ++count;
  EXPECT_EQ(count, 12);
  for (const auto& c : channels)
  {
    const Imf::Channel* channel = in.header().channels().findChannel(c.first);
    ASSERT_NE(channel, nullptr) << c.first;
    EXPECT_EQ(channel->type, c.second) << c.first;
  }
  const auto* origin = in.header().findTypedAttribute<Imf::V3dAttribute>("urbanlens.origin");
  ASSERT_NE(origin, nullptr);
  EXPECT_DOUBLE_EQ(origin->value().x, p.Reader->GetLocalOrigin()[0]);
  EXPECT_DOUBLE_EQ(origin->value().y, p.Reader->GetLocalOrigin()[1]);
  const auto* srs = in.header().findTypedAttribute<Imf::StringAttribute>("urbanlens.srsName");
  ASSERT_NE(srs, nullptr);
  EXPECT_EQ(srs->value(), "urn:adv:crs:DE_DHDN_3GK4*DE_DHHN92_NH");

  // Every channel back, read by OpenEXR into planes of its own type.
  const std::size_t n = static_cast<std::size_t>(W) * H;
  std::vector<std::vector<float>> floats(11, std::vector<float>(n));
  std::vector<unsigned int> ids(n);
  Imf::FrameBuffer fb;
  for (int c = 0; c < 11; ++c)
    fb.insert(channels[c].first,
      Imf::Slice(
        Imf::FLOAT, reinterpret_cast<char*>(floats[c].data()), sizeof(float), sizeof(float) * W));
  fb.insert("CameraId",
    Imf::Slice(Imf::UINT, reinterpret_cast<char*>(ids.data()), sizeof(unsigned int),
      sizeof(unsigned int) * W));
  in.setFrameBuffer(fb);
  in.readPixels(dw.min.y, dw.max.y);
  vtkPointData* pd = image->GetPointData();
  auto* color = vtkUnsignedCharArray::SafeDownCast(pd->GetArray("Color"));
  vtkDataArray* sources[3] = { pd->GetArray("WorldPosition"), pd->GetArray("Normal"),
    pd->GetArray("Depth") };
  auto* cam = vtkIntArray::SafeDownCast(pd->GetArray("CameraId"));
  auto same = [](float a, float b) { return a == b || (std::isnan(a) && std::isnan(b)); };
  // Equal pixel for pixel (colour: the 8-bit value back), and not only
  // NaN = NaN: most of the building's panorama is covered.
  long covered = 0, wrong = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
    {
      const vtkIdType v = static_cast<vtkIdType>(H - 1 - y) * W + x; // EXR is top down
      const std::size_t e = static_cast<std::size_t>(y) * W + x;
      for (int k = 0; k < 4; ++k)
        wrong += std::lround(floats[k][e] * 255.0f) != color->GetValue(4 * v + k);
      for (int k = 0; k < 7; ++k)
      {
        vtkDataArray* a = sources[k < 3 ? 0 : k < 6 ? 1 : 2];
        wrong += !same(static_cast<float>(a->GetComponent(v, k % 3)), floats[4 + k][e]);
      }
      wrong += ids[e] != static_cast<unsigned int>(cam->GetValue(v));
      covered += cam->GetValue(v) >= 0 && std::isfinite(floats[4][e]);
    }
  EXPECT_EQ(wrong, 0);
  EXPECT_GT(covered, static_cast<long>(W) * H / 2);
  // Background is the int -1's bits.
  EXPECT_GT(std::count(ids.begin(), ids.end(), 0xFFFFFFFFu), 0);
}

// Only the layers asked for are written, and a bad input is one error
// naming the file, with nothing left behind.
TEST(GBufferEXRWriter, OnlyTheLayersAskedFor)
{
  Pipeline p("CityGML_v2.gml", "", 200);
  p.Panorama->Update();
  const std::string file = std::string(URBANLENS_TEMP_DIR) + "/gbuffer_layers.exr";
  int layers = 0;
  ASSERT_TRUE(vtkGBufferEXRWriter::LayersFromNames("depth,camera", layers));
  EXPECT_FALSE(vtkGBufferEXRWriter::LayersFromNames("depth,colour", layers));
  EXPECT_EQ(layers, vtkGBufferEXRWriter::DepthLayer | vtkGBufferEXRWriter::CameraIdLayer);
  vtkNew<vtkGBufferEXRWriter> writer;
  writer->SetInputData(p.Panorama->GetOutput());
  writer->SetFileName(file.c_str());
  writer->SetLayers(layers);
  writer->SetCompression(vtkGBufferEXRWriter::NoCompression);
  writer->Write();
  ASSERT_STREQ(writer->GetLastError(), "");
  {
    Imf::InputFile in(file.c_str());
    std::vector<std::string> names;
    for (auto it = in.header().channels().begin(); it != in.header().channels().end(); ++it)
      names.push_back(it.name());
    EXPECT_EQ(names, (std::vector<std::string>{ "CameraId", "Z" }));
    EXPECT_EQ(in.header().compression(), Imf::NO_COMPRESSION);
  }
  std::ostringstream text;
  writer->Print(text);
  for (const char* setting : { "Layers: depth camera", "Compression: none", "NumberOfThreads: 0" })
    EXPECT_NE(text.str().find(setting), std::string::npos) << setting << " missing from\n"
                                                           << text.str();

  vtkNew<vtkImageData> empty;
  empty->SetDimensions(4, 4, 1);
  const std::string bad = std::string(URBANLENS_TEMP_DIR) + "/gbuffer_bad.exr";
  std::remove(bad.c_str());
  vtkNew<vtkGBufferEXRWriter> refused;
  refused->SetInputData(empty);
  refused->SetFileName(bad.c_str());
  refused->Write();
  EXPECT_NE(std::string(refused->GetLastError())
              .find(bad + ": the image lacks the 4-component unsigned char point array 'Color'"),
    std::string::npos)
    << refused->GetLastError();
  struct stat st;
  EXPECT_NE(::stat(bad.c_str(), &st), 0);
}
}

// The viewport object against the display itself: zoomed and panned, the
// screen pixel that PanoramaToDisplay names shows the read-back colour of
// that panorama pixel, and DisplayToPanorama brings it back.
TEST(PanoramaViewport, MapsBothWaysAsTheDisplayDraws)
{
  Pipeline p("CityGML_v2.gml", "", 400);
  PanoramaWindow view(p);
  vtkPanoramaPass* pass = view.Pass;
  vtkNew<vtkImageData> gbuffer;
  ASSERT_TRUE(pass->ReadBack(vtkOpenGLRenderWindow::SafeDownCast(view.Window), gbuffer));
  const int W = view.Width, H = view.Height;
  view.Window->Render(); // (as the frustum test's first grab does)
  pass->SetDisplayZoom(2.5);
  pass->SetDisplayCenter(0.3 * W, 0.6 * H);
  view.Window->Render();
  EXPECT_FALSE(pass->GetLastRenderSynthesized());
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(view.Window);
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkImageData* screen = grab->GetOutput();
  int dims[3];
  screen->GetDimensions(dims);
  vtkPanoramaViewport* viewport = pass->GetViewport();
  vtkDataArray* shown = screen->GetPointData()->GetScalars();
  vtkDataArray* colour = gbuffer->GetPointData()->GetArray("Color");
  long checked = 0, same = 0;
  for (int py = 0; py < H; py += 2)
    for (int px = 0; px < W; px += 5)
    {
      double x, y;
      ASSERT_TRUE(viewport->PanoramaToDisplay(px + 0.5, py + 0.5, x, y));
      const int sx = static_cast<int>(std::floor(x)), sy = static_cast<int>(std::floor(y));
      if (sx < 0 || sy < 0 || sx >= dims[0] || sy >= dims[1])
        continue;
      double qx, qy;
      ASSERT_TRUE(viewport->DisplayToPanorama(x, y, qx, qy));
      EXPECT_NEAR(qx, px + 0.5, 1e-9);
      EXPECT_NEAR(qy, py + 0.5, 1e-9);
      const vtkIdType s = static_cast<vtkIdType>(sy) * dims[0] + sx,
                      g = static_cast<vtkIdType>(py) * W + px;
      if (colour->GetComponent(g, 3) == 0)
        continue; // background: the display shows the background colour there
      ++checked;
      bool equal = true;
      for (int k = 0; k < 3; ++k)
        equal &= std::fabs(shown->GetComponent(s, k) - colour->GetComponent(g, k)) <= 1;
      same += equal;
    }
  EXPECT_GT(checked, 150);
  EXPECT_GE(same, checked * 99 / 100) << same << " of " << checked;
}

// The colour rule, by hand-made cells: a material wins (where shown), then
// the surface type's palette colour, then the fallback.
TEST(PanoramaAppearance, MaterialThenSurfaceTypeThenFallback)
{
  vtkNew<vtkUnsignedCharArray> materials;
  materials->SetNumberOfComponents(4);
  const unsigned char m[3][4] = { { 1, 2, 3, 200 }, { 9, 9, 9, 0 }, { 9, 9, 9, 0 } };
  for (const auto& v : m)
    materials->InsertNextTypedTuple(v);
  vtkNew<vtkUnsignedCharArray> types;
  for (unsigned char t : { 1, 2, 42 })
    types->InsertNextValue(t);
  const unsigned char fallback[4] = { 10, 20, 30, 255 };
  unsigned char rgba[4], roof[3], other[3];
  vtkUrbanLensPalette::GetSurfaceColor(2, roof);
  vtkUrbanLensPalette::GetSurfaceColor(0, other);
  vtkPanoramaAppearance::GetCellColor(materials, types, fallback, 0, rgba);
  EXPECT_EQ(std::vector<int>(rgba, rgba + 4), std::vector<int>({ 1, 2, 3, 200 }));
  vtkPanoramaAppearance::GetCellColor(materials, types, fallback, 1, rgba);
  EXPECT_EQ(std::vector<int>(rgba, rgba + 4), std::vector<int>({ roof[0], roof[1], roof[2], 255 }));
  vtkPanoramaAppearance::GetCellColor(materials, types, fallback, 2, rgba);
  EXPECT_EQ(std::vector<int>(rgba, rgba + 3), std::vector<int>({ other[0], other[1], other[2] }))
    << "an unknown type is 'other'";
  vtkPanoramaAppearance::GetCellColor(nullptr, nullptr, fallback, 1, rgba);
  EXPECT_EQ(std::vector<int>(rgba, rgba + 4), std::vector<int>({ 10, 20, 30, 255 }));
  // The panorama's roof red and wall stone, as the regression images show them.
  EXPECT_EQ(std::vector<int>(roof, roof + 3), std::vector<int>({ 184, 78, 58 }));
  double wall[3];
  vtkUrbanLensPalette::GetSurfaceColor(1, wall);
  EXPECT_DOUBLE_EQ(wall[0], 236 / 255.0);
}

// The CPU half on a scene whose answer is known: one camera looking along +y
// at a unit square (two triangles) inside its box and a triangle behind its
// far plane; an invisible actor contributes nothing.
TEST(PanoramaSceneBuilder, KeepsWhatTheCameraSeesAndDropsWhatItCannot)
{
  vtkMCOPCameraTable::Camera camera;
  camera.WindowWidth = 4;
  camera.WindowHeight = 4;
  camera.ClipNear = 0.1;
  camera.ClipFar = 10;
  camera.ViewportX1 = 40;
  vtkSmartPointer<vtkTable> rig = vtkMCOPCameraTable::New({ camera }, 40, 40);
  auto polydata = [](double y) {
    vtkNew<vtkPoints> pts;
    for (const auto& p : std::vector<std::array<double, 3>>{
           { -0.5, y, -0.5 }, { 0.5, y, -0.5 }, { 0.5, y, 0.5 }, { -0.5, y, 0.5 } })
      pts->InsertNextPoint(p.data());
    vtkNew<vtkCellArray> cells;
    const vtkIdType a[3] = { 0, 1, 2 }, b[3] = { 0, 2, 3 };
    cells->InsertNextCell(3, a);
    cells->InsertNextCell(3, b);
    auto pd = vtkSmartPointer<vtkPolyData>::New();
    pd->SetPoints(pts);
    pd->SetPolys(cells);
    return pd;
  };
  vtkNew<vtkPolyDataMapper> seenMapper, behindMapper, hiddenMapper;
  seenMapper->SetInputData(polydata(5));    // inside [0.1, 10] along +y
  behindMapper->SetInputData(polydata(20)); // beyond the far plane
  hiddenMapper->SetInputData(polydata(3));
  vtkNew<vtkActor> seen, behind, hidden;
  seen->SetMapper(seenMapper);
  seen->GetProperty()->SetDiffuseColor(1, 0, 0);
  behind->SetMapper(behindMapper);
  hidden->SetMapper(hiddenMapper);
  hidden->VisibilityOff();
  vtkProp* props[3] = { seen, behind, hidden };
  vtkNew<vtkPanoramaSceneBuilder> builder;
  builder->SetCulling(vtkPanoramaSceneBuilder::ClipCulling);
  ASSERT_TRUE(builder->Build(rig, props, 3)) << builder->GetErrorMessage();
  EXPECT_EQ(builder->GetNumberOfBuiltProps(), 2);
  EXPECT_EQ(builder->GetNumberOfCameras(), 1);
  ASSERT_EQ(builder->GetNumberOfVertices(), 6u) << "the square's two triangles, not the one behind";
  // The pass's clip rows: x = right . p / half width, right = direction x up.
  const auto& t = builder->GetCameraTexels();
  ASSERT_EQ(t.size(), 20u);
  EXPECT_FLOAT_EQ(t[0], 0.5f);   // right (1, 0, 0) / half width 2
  EXPECT_FLOAT_EQ(t[6], 0.5f);   // up (0, 0, 1) / half height 2
  EXPECT_FLOAT_EQ(t[13], 1.0f);  // viewport to NDC x1
  EXPECT_FLOAT_EQ(t[16], -1.0f); // viewport to NDC y0: the full height
  EXPECT_FLOAT_EQ(t[17], 1.0f);
  vtkTable* none = nullptr;
  EXPECT_FALSE(builder->Build(none, props, 3));
  rig->RemoveColumnByName("Direction");
  EXPECT_FALSE(builder->Build(rig, props, 3));
  EXPECT_NE(builder->GetErrorMessage().find("Direction"), std::string::npos)
    << builder->GetErrorMessage();
}

// PrintSelf shows every setting, the display's and the thematic state too
// (a setting missing from it is invisible when debugging a pipeline).
TEST(PanoramaPass, PrintSelfShowsEverySetting)
{
  vtkNew<vtkPanoramaPass> pass;
  pass->SetDisplayZoom(3.5);
  pass->SetDisplayCenter(12.25, 7.5);
  pass->SetMarkers({ { { 1, 2, 3, 4 } } });
  vtkNew<vtkMatrix4x4> frustum;
  pass->SetFrustum(frustum);
  pass->SetThematicArray("Height");
  pass->SetThematicRange(-2, 9);
  std::ostringstream out;
  pass->Print(out);
  const std::string text = out.str();
  for (const char* setting : { "CameraRig", "SlabCulling", "HiddenCulling", "UseTextures",
         "DisplayColor", "Background", "Zoom: 3.5", "Center: 12.25 7.5", "ShowFrustum: On",
         "Markers: 1", "Thematic: array", "ThematicArray: Height", "ThematicRange: -2 9",
         "ColorTable", "Culling: Hidden", "SpatialIndex: On", "PhotoSize", "LastSynthesisTime",
         "TargetCapacity", "KeepTargets: On", "GBuffers: On" })
    EXPECT_NE(text.find(setting), std::string::npos) << setting << " missing from\n" << text;
}

// Setting an older rig table again (its modification time below that of the
// rig built last) must rebuild the scene: the pass must compare which
// objects it built from, not only whether a time stamp grew.
TEST(PanoramaPass, AnOlderRigSetAgainIsRebuilt)
{
  Pipeline p("berlin_open_data_sample_data.citygml", "BLDG_0003000f001c079c", 600);
  PanoramaWindow view(p); // built from the rig's output
  vtkNew<vtkTable> older;
  older->DeepCopy(p.Cameras());
  p.Rig->SetBuildingIndex(p.Building == 0 ? 1 : 0);
  p.Rig->Update();
  vtkNew<vtkTable> newer;
  newer->DeepCopy(p.Cameras());
  ASSERT_LT(older->GetMTime(), newer->GetMTime());
  auto* win = vtkOpenGLRenderWindow::SafeDownCast(view.Window);
  auto render = [&](vtkTable* rig, vtkImageData* image) {
    view.Pass->SetCameraRig(rig);
    view.Window->Render();
    ASSERT_TRUE(view.Pass->ReadBack(win, image));
  };
  vtkNew<vtkImageData> first, other, again;
  render(older, first);
  render(newer, other);
  render(older, again);
  // The two rigs show different buildings; the last picture must be the first's.
  ASSERT_NE(first->GetNumberOfPoints(), other->GetNumberOfPoints());
  ASSERT_EQ(first->GetNumberOfPoints(), again->GetNumberOfPoints());
  for (const char* name : { "Color", "CameraId", "Depth", "WorldPosition" })
    EXPECT_EQ(
      DifferentValues(first->GetPointData()->GetArray(name), again->GetPointData()->GetArray(name)),
      0)
      << name;
}

// The marks go into the gaps only: every pixel of every camera's rectangle
// keeps its colour to the bit, a tick hangs below every camera boundary,
// the labels and numbers add ink in the gaps, and a strip (no gaps) or an
// image of another size is left alone.
TEST(PanoramaLayoutMarks, TicksAtEveryCameraBoundaryAndNothingInsideTheCameras)
{
  Pipeline p("berlin_open_data_sample_data.citygml", BerlinCourtyard, 900, vtkMCOPCameraRig::Rows);
  p.Panorama->Update();
  vtkImageData* image = p.Panorama->GetOutput();
  auto* color = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetArray("Color"));
  ASSERT_TRUE(color);
  vtkNew<vtkUnsignedCharArray> before;
  before->DeepCopy(color);
  std::vector<vtkMCOPCameraTable::Camera> cams;
  std::string error;
  ASSERT_TRUE(vtkMCOPCameraTable::Read(p.Cameras(), cams, error)) << error;
  int dims[3];
  image->GetDimensions(dims);
  const int W = dims[0], H = dims[1];
  vtkNew<vtkPanoramaLayoutMarks> marks;
  marks->FacadeNumbersOn();
  ASSERT_TRUE(marks->Draw(image, p.Cameras()));
  std::vector<char> inCamera(static_cast<std::size_t>(W) * H, 0);
  for (const auto& c : cams)
    for (int j = c.ViewportY0; j < c.ViewportY1; ++j)
      for (int i = c.ViewportX0; i < c.ViewportX1; ++i)
        inCamera[static_cast<std::size_t>(j) * W + i] = 1;
  long changedInGaps = 0;
  for (vtkIdType px = 0; px < static_cast<vtkIdType>(W) * H; ++px)
  {
    bool same = true;
    for (int k = 0; k < 4; ++k)
      same = same && color->GetValue(4 * px + k) == before->GetValue(4 * px + k);
    if (inCamera[px])
      ASSERT_TRUE(same) << "pixel " << px % W << "," << px / W << " of a camera changed";
    else
      changedInGaps += !same;
  }
  for (const auto& c : cams)
    for (int x : { c.ViewportX0, c.ViewportX1 - 1 })
    {
      const vtkIdType below = static_cast<vtkIdType>(c.ViewportY0 - 1) * W + x;
      EXPECT_EQ(color->GetValue(4 * below), 60) << "no tick below the boundary at x = " << x;
      EXPECT_EQ(color->GetValue(4 * below + 3), 255);
    }
  // Ticks alone: 2 per camera, 5 px each; the labels and numbers are more.
  EXPECT_GT(changedInGaps, static_cast<long>(cams.size()) * 2 * 5 + 200);

  // A strip has no gaps: nothing to draw, nothing changed.
  Pipeline strip("berlin_open_data_sample_data.citygml", BerlinCourtyard, 600);
  strip.Panorama->Update();
  vtkNew<vtkUnsignedCharArray> stripBefore;
  stripBefore->DeepCopy(strip.Panorama->GetOutput()->GetPointData()->GetArray("Color"));
  ASSERT_TRUE(marks->Draw(strip.Panorama->GetOutput(), strip.Cameras()));
  auto* stripColor = strip.Panorama->GetOutput()->GetPointData()->GetArray("Color");
  for (vtkIdType v = 0; v < stripBefore->GetNumberOfValues(); ++v)
    ASSERT_EQ(stripBefore->GetValue(v), stripColor->GetVariantValue(v).ToUnsignedChar());
  EXPECT_FALSE(marks->Draw(strip.Panorama->GetOutput(), p.Cameras())) << "another panorama's table";
}

// Extent, spacing, origin and every point array of two images (NaN equal to
// NaN): the arrays of `expected` must all be in `image`, bit for bit.
void ExpectSameImage(vtkImageData* expected, vtkImageData* image, const std::string& route)
{
  int ea[6], eb[6];
  expected->GetExtent(ea);
  image->GetExtent(eb);
  for (int k = 0; k < 6; ++k)
    EXPECT_EQ(ea[k], eb[k]) << route << ": extent component " << k;
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_DOUBLE_EQ(expected->GetSpacing()[k], image->GetSpacing()[k])
      << route << ": spacing " << k;
    EXPECT_DOUBLE_EQ(expected->GetOrigin()[k], image->GetOrigin()[k]) << route << ": origin " << k;
  }
  vtkPointData* pa = expected->GetPointData();
  ASSERT_EQ(pa->GetNumberOfArrays(), 5) << route;
  for (int i = 0; i < pa->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* x = pa->GetArray(i);
    vtkDataArray* y = image->GetPointData()->GetArray(x->GetName());
    ASSERT_NE(y, nullptr) << route << ": no " << x->GetName();
    EXPECT_EQ(x->GetDataType(), y->GetDataType()) << route << ": " << x->GetName();
    ASSERT_EQ(x->GetNumberOfTuples(), y->GetNumberOfTuples()) << route << ": " << x->GetName();
    ASSERT_EQ(x->GetNumberOfComponents(), y->GetNumberOfComponents())
      << route << ": " << x->GetName();
    EXPECT_EQ(DifferentValues(x, y), 0) << route << ": " << x->GetName();
  }
}

std::string FileBytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The output port works like any VTK source's (issue 15): a writer and an
// image filter connected to it get the image the SetInputData route gets,
// with the extent from the rig's PanoramaSize and the pixel size (the rig's
// PixelSize) as spacing, and the upstream output stays whole.
TEST(MCOPPanorama, OutputPortFeedsWritersAndFilters)
{
  Pipeline p("FZK-Haus-LoD2-KIT-IAI-KHH-B36-V1__v3.gml", "", 500);
  const std::string connected = std::string(URBANLENS_TEMP_DIR) + "/PanoramaConnected.vti";
  const std::string copied = std::string(URBANLENS_TEMP_DIR) + "/PanoramaCopied.vti";
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetInputConnection(p.Panorama->GetOutputPort());
  writer->SetFileName(connected.c_str());
  ASSERT_EQ(writer->Write(), 1);

  // The independent expectation: the rig's own table.
  int width = 0, height = 0;
  ASSERT_TRUE(vtkMCOPCameraTable::GetPanoramaSize(p.Cameras(), width, height));
  const double pixel = p.Cameras()->GetFieldData()->GetArray("PixelSize")->GetTuple1(0);
  const double bottom = p.Cameras()->GetFieldData()->GetArray("WindowBottom")->GetTuple1(0);
  ASSERT_GT(width, 100);
  vtkImageData* output = p.Panorama->GetOutput();
  int extent[6];
  output->GetExtent(extent);
  EXPECT_EQ(extent[0], 0);
  EXPECT_EQ(extent[1], width - 1);
  EXPECT_EQ(extent[2], 0);
  EXPECT_EQ(extent[3], height - 1);
  EXPECT_EQ(extent[4], 0);
  EXPECT_EQ(extent[5], 0);
  EXPECT_DOUBLE_EQ(output->GetSpacing()[0], pixel);
  EXPECT_DOUBLE_EQ(output->GetSpacing()[1], pixel);
  EXPECT_DOUBLE_EQ(output->GetOrigin()[0], 0.5 * pixel);
  EXPECT_DOUBLE_EQ(output->GetOrigin()[1], bottom + 0.5 * pixel);

  // The SetInputData route: a copy of the output written on its own.
  vtkNew<vtkImageData> copy;
  copy->DeepCopy(output);
  vtkNew<vtkXMLImageDataWriter> copyWriter;
  copyWriter->SetInputData(copy);
  copyWriter->SetFileName(copied.c_str());
  ASSERT_EQ(copyWriter->Write(), 1);

  vtkNew<vtkXMLImageDataReader> reader;
  reader->SetFileName(connected.c_str());
  reader->Update();
  ExpectSameImage(copy, reader->GetOutput(), "connected writer");
  vtkNew<vtkXMLImageDataReader> copyReader;
  copyReader->SetFileName(copied.c_str());
  copyReader->Update();
  ExpectSameImage(copy, copyReader->GetOutput(), "SetInputData writer");

  // A filter on the port: the alpha channel of Color, pixel by pixel.
  vtkNew<vtkImageExtractComponents> alpha;
  alpha->SetInputConnection(p.Panorama->GetOutputPort());
  alpha->SetComponents(3);
  alpha->Update();
  vtkDataArray* a = alpha->GetOutput()->GetPointData()->GetScalars();
  vtkDataArray* colour = copy->GetPointData()->GetArray("Color");
  ASSERT_NE(a, nullptr);
  ASSERT_EQ(a->GetNumberOfTuples(), colour->GetNumberOfTuples());
  long long differ = 0, covered = 0;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    differ += a->GetTuple1(i) != colour->GetComponent(i, 3);
    covered += colour->GetComponent(i, 3) != 0;
  }
  EXPECT_EQ(differ, 0);
  EXPECT_GT(covered, a->GetNumberOfTuples() / 4);
  // The filter's update left the panorama's own output as it was.
  ExpectSameImage(copy, p.Panorama->GetOutput(), "panorama after the filter");
}

// Nothing run-dependent (timings) in the output: rendering again writes the
// same bytes, while the timings are still there through the accessors.
TEST(MCOPPanorama, WritingTwiceGivesTheSameBytes)
{
  Pipeline p("FZK-Haus-LoD2-KIT-IAI-KHH-B36-V1__v3.gml", "", 400);
  std::string bytes[2];
  for (int run = 0; run < 2; ++run)
  {
    const std::string path =
      std::string(URBANLENS_TEMP_DIR) + "/PanoramaRun" + std::to_string(run) + ".vti";
    p.Panorama->Modified(); // render again, not reuse the output
    vtkNew<vtkXMLImageDataWriter> writer;
    writer->SetInputConnection(p.Panorama->GetOutputPort());
    writer->SetFileName(path.c_str());
    ASSERT_EQ(writer->Write(), 1);
    bytes[run] = FileBytes(path);
    EXPECT_GT(p.Panorama->GetLastSynthesisTime(), 0.0);
    EXPECT_GT(p.Panorama->GetLastTriangleCount(), 0);
  }
  ASSERT_GT(bytes[0].size(), 1000u);
  EXPECT_TRUE(bytes[0] == bytes[1]) << "the two .vti files differ";
}

TEST(MCOPPanorama, PrintSelfShowsEverySetting)
{
  vtkNew<vtkMCOPPanorama> panorama;
  panorama->SetBackground(0.25, 0.5, 0.75);
  panorama->SetSlabCulling(false);
  std::ostringstream out;
  panorama->Print(out);
  const std::string text = out.str();
  for (const char* setting : { "SlabCulling: Off", "HiddenCulling: On", "Background: 0.25 0.5 0.75",
         "RenderWindow", "LastSetupTime", "LastSynthesisTime", "LastReadBackTime",
         "LastTriangleCount", "PanoramaPass" })
    EXPECT_NE(text.find(setting), std::string::npos) << setting << " missing from\n" << text;
}

namespace
{
// The window's pixels as they are shown (RGB).
vtkSmartPointer<vtkImageData> Grab(vtkRenderWindow* window)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkSmartPointer<vtkImageData> image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  return image;
}
}

// One pass from building to building (panorama --all, the app's overview)
// keeps its render targets while the next panorama fits them and grows
// them when it does not: a smaller panorama drawn into the larger targets
// is the one a fresh pass draws, in every G-buffer array to the bit and on
// screen pixel for pixel (the display samples the panorama's share).
TEST(PanoramaPass, TargetsAreKeptForSmallerPanoramasAndGrownForLarger)
{
  Pipeline big("berlin_open_data_sample_data.citygml", "BLDG_0003000f001c079c", 900, Rows);
  Pipeline small("FZK-Haus-LoD2-KIT-IAI-KHH-B36-V1__v3.gml", "", 500);
  Pipeline wide("berlin_open_data_sample_data.citygml", "BLDG_0003000f001c079c", 1400, Strip);
  PanoramaWindow shared(big);
  int capacity[2];
  shared.Pass->GetTargetCapacity(capacity);
  EXPECT_EQ(capacity[0], shared.Width);
  EXPECT_EQ(capacity[1], shared.Height);
  vtkOpenGLRenderWindow* win = vtkOpenGLRenderWindow::SafeDownCast(shared.Window);
  for (Pipeline* next : { &small, &wide })
  {
    PanoramaWindow fresh(*next);
    // The shared pass shows the next building in a window of its size.
    shared.Pass->SetCameraRig(next->Cameras());
    shared.Mapper->SetInputConnection(next->Triangulator->GetOutputPort());
    shared.Window->SetSize(fresh.Width, fresh.Height);
    shared.Window->Render();
    shared.Pass->GetTargetCapacity(capacity);
    if (next == &small)
    {
      // Kept: the small house fits the Berlin building's targets.
      int bigSize[2] = { 0, 0 };
      vtkMCOPCameraTable::GetPanoramaSize(big.Cameras(), bigSize[0], bigSize[1]);
      EXPECT_EQ(capacity[0], bigSize[0]);
      EXPECT_EQ(capacity[1], bigSize[1]);
      ASSERT_LT(fresh.Width * fresh.Height, capacity[0] * capacity[1] / 2);
    }
    else
    {
      // Grown: wider than the targets (and within twice the pixels asked).
      EXPECT_GE(capacity[0], fresh.Width);
      EXPECT_GE(capacity[1], fresh.Height);
    }
    vtkNew<vtkImageData> kept, own;
    ASSERT_TRUE(shared.Pass->ReadBack(win, kept));
    ASSERT_TRUE(fresh.Pass->ReadBack(vtkOpenGLRenderWindow::SafeDownCast(fresh.Window), own));
    ExpectSameImage(own, kept, next == &small ? "kept targets" : "grown targets");
    vtkSmartPointer<vtkImageData> a = Grab(shared.Window), b = Grab(fresh.Window);
    auto* pa = vtkDataArray::SafeDownCast(a->GetPointData()->GetScalars());
    auto* pb = vtkDataArray::SafeDownCast(b->GetPointData()->GetScalars());
    ASSERT_TRUE(pa && pb);
    ASSERT_EQ(pa->GetNumberOfValues(), pb->GetNumberOfValues());
    EXPECT_EQ(DifferentValues(pa, pb), 0) << "the screen differs";
  }
}

// A picture alone: without the G-buffers the colour is the same to the bit,
// the read-back has nothing but Color, and the targets hold 8 bytes a pixel
// instead of 40. A stage that reads the G-buffers (a style, the frustum
// overlay) brings them back, equal to those of a pass that always had them.
TEST(PanoramaPass, WithoutGBuffersTheColourIsTheSameInAFifthOfTheMemory)
{
  Pipeline p("berlin_open_data_sample_data.citygml", "BLDG_0003000f001c079c", 900, Rows);
  PanoramaWindow with(p), without(p, false);
  vtkOpenGLRenderWindow* win = vtkOpenGLRenderWindow::SafeDownCast(without.Window);
  vtkNew<vtkImageData> all, color;
  ASSERT_TRUE(with.Pass->ReadBack(vtkOpenGLRenderWindow::SafeDownCast(with.Window), all));
  ASSERT_TRUE(without.Pass->ReadBack(win, color));
  EXPECT_FALSE(without.Pass->GetDrewGBuffers());
  const long long pixels = static_cast<long long>(with.Width) * with.Height;
  EXPECT_EQ(with.Pass->GetTargetBytes(), 40 * pixels);
  EXPECT_EQ(without.Pass->GetTargetBytes(), 8 * pixels);
  EXPECT_EQ(color->GetPointData()->GetNumberOfArrays(), 1);
  auto* a = vtkDataArray::SafeDownCast(all->GetPointData()->GetArray("Color"));
  auto* b = vtkDataArray::SafeDownCast(color->GetPointData()->GetArray("Color"));
  ASSERT_TRUE(a && b);
  ASSERT_EQ(a->GetNumberOfValues(), b->GetNumberOfValues());
  EXPECT_EQ(DifferentValues(a, b), 0);
  EXPECT_GT(a->GetRange(3)[1], 0) << "something was drawn";
  vtkSmartPointer<vtkImageData> shownWith = Grab(with.Window), shownWithout = Grab(without.Window);
  EXPECT_EQ(DifferentValues(vtkDataArray::SafeDownCast(shownWith->GetPointData()->GetScalars()),
              vtkDataArray::SafeDownCast(shownWithout->GetPointData()->GetScalars())),
    0)
    << "the screen";

  // The frustum overlay reads the positions: they are drawn again.
  vtkNew<vtkMatrix4x4> frustum; // identity: a unit cube of the world
  without.Pass->SetFrustum(frustum);
  without.Window->Render();
  EXPECT_TRUE(without.Pass->GetDrewGBuffers());
  EXPECT_EQ(without.Pass->GetTargetBytes(), 40 * pixels);
  vtkNew<vtkImageData> again;
  ASSERT_TRUE(without.Pass->ReadBack(win, again));
  for (const char* name : { "WorldPosition", "CameraId", "Normal", "Depth" })
  {
    auto* x = vtkDataArray::SafeDownCast(all->GetPointData()->GetArray(name));
    auto* y = vtkDataArray::SafeDownCast(again->GetPointData()->GetArray(name));
    ASSERT_TRUE(x && y) << name;
    EXPECT_EQ(DifferentValues(x, y), 0) << name << " drawn again for the frustum";
  }
  // Overlay off and G-buffers off again: a new synthesis has Color alone.
  without.Pass->SetFrustum(nullptr);
  without.Pass->Invalidate();
  without.Window->Render();
  ASSERT_TRUE(without.Pass->ReadBack(win, again));
  EXPECT_EQ(again->GetPointData()->GetNumberOfArrays(), 1) << "no stale G-buffer array";
}

// ---- A building in a block: its shared (party) walls.
namespace
{
using Ring = vtkBuildingPolygonBuilder::Ring;

// A convex prism as the reader would deliver it: `profile` (convex, in the
// plane across `axis`, as (u, z)) from s0 to s1 along the axis (0: x, 1: y).
// Rings are turned outward; sloped sides are roofs, the bottom the ground.
void AddPrism(vtkBuildingPolygonBuilder* builder, const std::string& name, int axis, double s0,
  double s1, const std::vector<std::array<double, 2>>& profile)
{
  auto point = [axis](double s, double u, double z) {
    return axis == 0 ? std::array<double, 3>{ s, u, z } : std::array<double, 3>{ u, s, z };
  };
  std::vector<Ring> rings;
  Ring a, b;
  for (const auto& p : profile)
  {
    a.push_back(point(s0, p[0], p[1]));
    b.push_back(point(s1, p[0], p[1]));
  }
  rings.push_back(a);
  rings.push_back(b);
  for (std::size_t k = 0; k < profile.size(); ++k)
  {
    const auto& p = profile[k];
    const auto& q = profile[(k + 1) % profile.size()];
    rings.push_back({ point(s0, p[0], p[1]), point(s0, q[0], q[1]), point(s1, q[0], q[1]),
      point(s1, p[0], p[1]) });
  }
  Vec3 centre = { 0, 0, 0 };
  int corners = 0;
  for (const Ring& r : rings)
    for (const auto& p : r)
    {
      for (int c = 0; c < 3; ++c)
        centre[c] += p[c];
      ++corners;
    }
  for (double& c : centre)
    c /= corners;
  int index = 0;
  for (Ring& r : rings)
  {
    Vec3 n = { 0, 0, 0 }, mid = { 0, 0, 0 };
    for (std::size_t k = 0; k < r.size(); ++k)
    {
      const auto& p = r[k];
      const auto& q = r[(k + 1) % r.size()];
      n[0] += (p[1] - q[1]) * (p[2] + q[2]);
      n[1] += (p[2] - q[2]) * (p[0] + q[0]);
      n[2] += (p[0] - q[0]) * (p[1] + q[1]);
      for (int c = 0; c < 3; ++c)
        mid[c] += p[c] / r.size();
    }
    if (Dot(n, { mid[0] - centre[0], mid[1] - centre[1], mid[2] - centre[2] }) < 0)
      std::reverse(r.begin(), r.end());
    const double len = std::sqrt(Dot(n, n));
    const double nz = std::fabs(n[2]) / len;
    const int type = nz < 1e-6 ? vtkCityGMLBuildingReader::WallSurface
      : mid[2] < 1e-9          ? vtkCityGMLBuildingReader::GroundSurface
                               : vtkCityGMLBuildingReader::RoofSurface;
    builder->AddPolygon(r, type, name + "_s" + std::to_string(index++));
  }
}

// A terraced row of four houses along x, sharing their walls: `west`
// (taller and deeper, its gable covering the own building's west gable),
// the own building, `east` (a shed roof rising away from the shared wall,
// lower than the own gable: what of it lies within the near slab covers a
// band of that gable) and `far`. The own building is added last, so that
// every neighbour's coplanar wall is drawn before its own.
struct TerracedRow
{
  int Own = -1;
  int NeighbourSurfaces = 0;
  vtkSmartPointer<vtkPolyData> Polygons;
  TerracedRow()
  {
    vtkNew<vtkBuildingPolygonBuilder> builder;
    builder->AddBuilding("west");
    AddPrism(builder, "west", 0, 0, 6, { { 0, 0 }, { 12, 0 }, { 12, 7 }, { 6, 11 }, { 0, 7 } });
    builder->AddBuilding("east");
    AddPrism(builder, "east", 1, 0, 10, { { 12, 0 }, { 18, 0 }, { 18, 10 }, { 12, 5 } });
    builder->AddBuilding("far");
    AddPrism(builder, "far", 0, 18, 24, { { 0, 0 }, { 10, 0 }, { 10, 5 }, { 5, 8 }, { 0, 5 } });
    this->NeighbourSurfaces = 7 + 6 + 7;
    this->Own = builder->AddBuilding("own");
    AddPrism(builder, "own", 0, 6, 12, { { 0, 0 }, { 10, 0 }, { 10, 6 }, { 5, 9 }, { 0, 6 } });
    this->Polygons = builder->Build();
  }
};

struct Rendered
{
  vtkNew<vtkImageData> Plain, Edges; // the colour as drawn; the surface ids (edge style)
};

// The own building's panorama over `polygons`, with the rig of `rigSource`
// (the own building's façades: the same cameras in the row and alone).
void RenderOwn(vtkPolyData* polygons, vtkTable* rig, bool neighboursBehind, Rendered& out)
{
  vtkNew<vtkCityGMLTriangulator> triangulator;
  triangulator->SetInputData(polygons);
  vtkNew<vtkMCOPPanorama> panorama;
  panorama->SetInputConnection(0, triangulator->GetOutputPort());
  panorama->SetInputData(1, rig);
  panorama->GetPanoramaPass()->GetSceneBuilder()->SetNeighboursBehindFacade(neighboursBehind);
  panorama->Update();
  out.Plain->DeepCopy(panorama->GetOutput());
  panorama->GetStylization()->SetStyleToEdges();
  panorama->GetStylization()->SetSurfaceEdges(true);
  panorama->Update();
  out.Edges->DeepCopy(panorama->GetOutput());
}

// The polygons of one building of a reader's output, as if written alone
// (its BuildingIndex kept, so that the same rig names it).
vtkSmartPointer<vtkPolyData> OnlyBuilding(vtkPolyData* all, int building)
{
  vtkDataArray* index = all->GetCellData()->GetArray("BuildingIndex");
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(all->GetPoints());
  out->GetFieldData()->ShallowCopy(all->GetFieldData());
  out->GetPointData()->ShallowCopy(all->GetPointData());
  vtkNew<vtkCellArray> polys;
  out->GetCellData()->CopyAllocate(all->GetCellData());
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < all->GetNumberOfCells(); ++c)
  {
    if (static_cast<int>(index->GetTuple1(c)) != building)
      continue;
    all->GetCellPoints(c, ids);
    out->GetCellData()->CopyData(all->GetCellData(), c, polys->InsertNextCell(ids));
  }
  out->SetPolys(polys);
  return out;
}

// Pixels the building covers when alone where the panorama in its block
// shows something else: another colour, position, camera, normal, depth,
// or (surfaceOffset >= 0) another surface than alone's number plus the offset.
struct Difference
{
  long long Covered = 0, Differing = 0, OtherSurface = 0;
};
Difference CompareOwnPixels(Rendered& alone, Rendered& block, int surfaceOffset)
{
  Difference d;
  auto arrays = [](vtkImageData* image, const char* name) {
    return vtkDataArray::SafeDownCast(image->GetPointData()->GetArray(name));
  };
  vtkDataArray* c0 = arrays(alone.Plain, "Color");
  vtkDataArray* c1 = arrays(block.Plain, "Color");
  const char* names[] = { "WorldPosition", "CameraId", "Normal", "Depth" };
  const vtkIdType n = c0->GetNumberOfTuples();
  EXPECT_EQ(n, c1->GetNumberOfTuples());
  vtkDataArray* s0 = arrays(alone.Edges, "SurfaceId");
  vtkDataArray* s1 = arrays(block.Edges, "SurfaceId");
  EXPECT_TRUE(s0 && s1);
  for (vtkIdType i = 0; i < n && i < c1->GetNumberOfTuples(); ++i)
  {
    if (c0->GetComponent(i, 3) == 0)
      continue;
    ++d.Covered;
    bool same = true;
    for (int k = 0; k < 4; ++k)
      same = same && c0->GetComponent(i, k) == c1->GetComponent(i, k);
    for (const char* name : names)
    {
      vtkDataArray* a = arrays(alone.Edges, name);
      vtkDataArray* b = arrays(block.Edges, name);
      for (int k = 0; k < a->GetNumberOfComponents(); ++k)
        same = same && std::fabs(a->GetComponent(i, k) - b->GetComponent(i, k)) <= 1e-4;
    }
    if (s0 && s1 && surfaceOffset >= 0 && s1->GetTuple1(i) != s0->GetTuple1(i) + surfaceOffset)
      ++d.OtherSurface;
    if (!same)
      ++d.Differing;
  }
  return d;
}
}

// The issue's rule: wherever the own building is coplanar with or behind a
// neighbour at its own façade, its own surface wins, in the colour and in
// every G-buffer, surface ids included. The oracle is the building alone:
// every pixel it covers must come out the same in the row.
TEST(PanoramaBlock, SharedWallsShowTheBuildingsOwnSurfaces)
{
  TerracedRow row;
  vtkNew<vtkFacadeExtractor> extractor;
  extractor->SetInputData(row.Polygons);
  vtkNew<vtkMCOPCameraRig> rig;
  rig->SetInputConnection(extractor->GetOutputPort(1));
  rig->SetBuildingIndex(row.Own);
  rig->SetMaximumSize(800);
  rig->Update();
  vtkTable* cameras = rig->GetOutput();
  ASSERT_EQ(cameras->GetNumberOfRows(), 4) << "a house of four walls, two of them shared";

  Rendered own, before, after;
  RenderOwn(OnlyBuilding(row.Polygons, row.Own), cameras, true, own);
  // The building is the row's fourth, alone too (its index kept).
  auto* index = vtkIntArray::SafeDownCast(cameras->GetColumnByName("BuildingIndex"));
  ASSERT_NE(index, nullptr);
  for (vtkIdType r = 0; r < cameras->GetNumberOfRows(); ++r)
    EXPECT_EQ(index->GetValue(r), row.Own);
  RenderOwn(row.Polygons, cameras, false, before);
  RenderOwn(row.Polygons, cameras, true, after);
  const Difference b = CompareOwnPixels(own, before, row.NeighbourSurfaces);
  const Difference a = CompareOwnPixels(own, after, row.NeighbourSurfaces);
  std::cout << "terraced row: " << a.Covered
            << " pixels of the building; neighbours in front: " << b.Differing << " differ, "
            << b.OtherSurface << " show another surface; behind its façades: " << a.Differing
            << " differ, " << a.OtherSurface << " show another surface\n";
  EXPECT_GT(a.Covered, 10000);
  EXPECT_GT(b.OtherSurface, 0) << "the test's row must show the neighbour without the rule";
  EXPECT_EQ(a.Differing, 0);
  EXPECT_EQ(a.OtherSurface, 0);
  if (std::getenv("URBANLENS_BLOCK_SCREENSHOTS"))
  {
    for (auto* pair : { &before, &after })
    {
      vtkNew<vtkPNGWriter> png;
      png->SetInputData(pair->Plain);
      const std::string name = std::string(URBANLENS_TEMP_DIR) + "/TerracedRow" +
        (pair == &before ? "Before" : "After") + ".png";
      png->SetFileName(name.c_str());
      png->Write();
    }
  }
}

// The issue's real case: the Berlin building's party wall (façade 0). Its
// panorama in the district equals its panorama written alone in every
// pixel of the building (surface numbers aside: the district numbers its
// neighbours' surfaces too).
TEST(PanoramaBlock, BerlinPartyWallEqualsTheBuildingAlone)
{
  Pipeline p("berlin_open_data_sample_data.citygml", "BLDG_0003000e002837e8", 1200, Rows);
  vtkTable* bt = p.Extractor->GetBuildingTable();
  ASSERT_EQ(bt->GetValueByName(p.Building, "BuildingId").ToString(), "BLDG_0003000e002837e8");
  p.Rig->Update();
  p.Reader->Update();
  vtkPolyData* district = p.Reader->GetOutput();
  vtkSmartPointer<vtkPolyData> alone = OnlyBuilding(district, p.Building);
  Rendered own, before, after;
  RenderOwn(alone, p.Cameras(), true, own);
  RenderOwn(district, p.Cameras(), false, before);
  RenderOwn(district, p.Cameras(), true, after);
  const Difference b = CompareOwnPixels(own, before, -1);
  const Difference a = CompareOwnPixels(own, after, -1);
  std::cout << "Berlin BLDG_0003000e002837e8: " << a.Covered
            << " pixels of the building; neighbours in front: " << b.Differing
            << " differ; behind its façades: " << a.Differing << " differ\n";
  EXPECT_GT(a.Covered, 10000);
  EXPECT_GT(b.Differing, 0) << "the party wall showed the neighbour before";
  EXPECT_EQ(a.Differing, 0);
}

// The pass's draw leaves the GL state as it found it: an unusual state set
// before (scissor box and test, viewport, depth test, function and mask,
// blending, culling, depth clamping) reads back the same from GL itself after
// a fresh synthesis.
TEST(PanoramaPass, SynthesisRestoresTheGLStateItSets)
{
  Pipeline p("FZK-Haus-LoD2-KIT-IAI-KHH-B36-V1__v3.gml", "", 500);
  PanoramaWindow w(p);
  auto* win = vtkOpenGLRenderWindow::SafeDownCast(w.Window);
  ASSERT_TRUE(win);
  win->MakeCurrent();
  vtkOpenGLState* ostate = win->GetState();
  ostate->vtkglEnable(GL_SCISSOR_TEST);
  ostate->vtkglScissor(1, 2, 30, 40);
  ostate->vtkglViewport(5, 6, 70, 80);
  ostate->vtkglDisable(GL_DEPTH_TEST);
  ostate->vtkglDepthFunc(GL_GREATER);
  ostate->vtkglDepthMask(GL_FALSE);
  ostate->vtkglEnable(GL_BLEND);
  ostate->vtkglEnable(GL_CULL_FACE);
  glEnable(GL_DEPTH_CLAMP); // not in vtkOpenGLState's cache
  struct State
  {
    GLboolean Scissor, Depth, Blend, Cull, Clamp, Clip0, DepthMask;
    GLint ScissorBox[4], Viewport[4], DepthFunc, DrawFramebuffer, ReadFramebuffer;
  };
  auto now = [] {
    State s;
    s.Scissor = glIsEnabled(GL_SCISSOR_TEST);
    s.Depth = glIsEnabled(GL_DEPTH_TEST);
    s.Blend = glIsEnabled(GL_BLEND);
    s.Cull = glIsEnabled(GL_CULL_FACE);
    s.Clamp = glIsEnabled(GL_DEPTH_CLAMP);
    s.Clip0 = glIsEnabled(GL_CLIP_DISTANCE0);
    glGetBooleanv(GL_DEPTH_WRITEMASK, &s.DepthMask);
    glGetIntegerv(GL_SCISSOR_BOX, s.ScissorBox);
    glGetIntegerv(GL_VIEWPORT, s.Viewport);
    glGetIntegerv(GL_DEPTH_FUNC, &s.DepthFunc);
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &s.DrawFramebuffer);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &s.ReadFramebuffer);
    return s;
  };
  const State before = now();
  ASSERT_EQ(before.Depth, GL_FALSE); // the state above took
  ASSERT_EQ(before.Clamp, GL_TRUE);

  // The synthesis alone (no display pass, which draws with its own state).
  w.Pass->DisplayColorOff();
  w.Pass->Invalidate();
  std::vector<vtkProp*> props;
  vtkPropCollection* collection = w.Renderer->GetViewProps();
  collection->InitTraversal();
  while (vtkProp* prop = collection->GetNextProp())
    props.push_back(prop);
  vtkRenderState state(w.Renderer);
  state.SetPropArrayAndCount(props.data(), static_cast<int>(props.size()));
  w.Pass->Render(&state);
  ASSERT_TRUE(w.Pass->GetLastRenderSynthesized());

  const State after = now();
  EXPECT_EQ(after.Scissor, before.Scissor);
  EXPECT_EQ(after.Depth, before.Depth);
  EXPECT_EQ(after.Blend, before.Blend);
  EXPECT_EQ(after.Cull, before.Cull);
  EXPECT_EQ(after.Clamp, before.Clamp);
  EXPECT_EQ(after.Clip0, before.Clip0);
  EXPECT_EQ(after.DepthMask, before.DepthMask);
  EXPECT_EQ(after.DepthFunc, before.DepthFunc);
  for (int k = 0; k < 4; ++k)
  {
    EXPECT_EQ(after.ScissorBox[k], before.ScissorBox[k]) << k;
    EXPECT_EQ(after.Viewport[k], before.Viewport[k]) << k;
  }
  EXPECT_EQ(after.DrawFramebuffer, before.DrawFramebuffer);
  EXPECT_EQ(after.ReadFramebuffer, before.ReadFramebuffer);
  glDisable(GL_DEPTH_CLAMP);
}
