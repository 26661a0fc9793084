// SPDX-License-Identifier: BSD-3-Clause
// Crease lines drawn inside the surfaces (vtkMultiStylePass'
// LinesInSurfaces) against an oracle that does not rasterise: hand-built
// convex buildings (two boxes and a gable-roofed house, their faces
// polygons with their own points, wound either way, triangulated) in a
// parallel view;
// every crease edge sampled in 3-D, each sample's visibility decided on the
// CPU (an adjacent face turned to the camera, and no other building on the
// ray towards it: slabs of the convex bodies' face planes), and projected
// with the camera's own composite matrix. Pixels at a visible sample show
// the line colour; pixels farther than a few pixels from every visible
// sample show paper or background (so a triangulation's diagonal and a
// crease behind another building are not drawn); with f_l = 0 the lines are
// gone. A regression image of the Berlin district in the default mode.
//
// Baselines live in ../Data/Baseline; URBANLENS_UPDATE_BASELINES=1 rewrites
// them and skips the comparison (look at every image you write).
#include "vtkCityGMLBuildingReader.h"
#include "vtkCityGMLTriangulator.h"
#include "vtkCityView.h"
#include "vtkCreaseLines.h"
#include "vtkFocusStyleWeights.h"
#include "vtkMultiStylePass.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStringArray.h"
#include "vtkTesting.h"
#include "vtkTriangleFilter.h"
#include "vtkTrivialProducer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{
using P3 = std::array<double, 3>;
using Face = std::vector<P3>;

struct Body
{
  std::vector<Face> Faces;
  P3 Centre{ 0, 0, 0 };
  std::vector<P3> Normals; // outward, from the centre (not from the winding)
};

P3 Sub(const P3& a, const P3& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
double Dot(const P3& a, const P3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
P3 Cross(const P3& a, const P3& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}

void Finish(Body& body)
{
  P3 c{ 0, 0, 0 };
  int n = 0;
  for (const Face& f : body.Faces)
    for (const P3& p : f)
    {
      for (int k = 0; k < 3; ++k)
        c[k] += p[k];
      ++n;
    }
  for (int k = 0; k < 3; ++k)
    c[k] /= n;
  body.Centre = c;
  for (const Face& f : body.Faces)
  {
    P3 nrm = Cross(Sub(f[1], f[0]), Sub(f[2], f[0]));
    const double len = std::sqrt(Dot(nrm, nrm));
    for (double& v : nrm)
      v /= len;
    if (Dot(nrm, Sub(f[0], c)) < 0)
      for (double& v : nrm)
        v = -v;
    body.Normals.push_back(nrm);
  }
}

Body MakeBox(double x0, double x1, double y0, double y1, double z0, double z1)
{
  Body b;
  // Wound every which way on purpose: the lines must not depend on it.
  b.Faces = { { { x0, y0, z0 }, { x1, y0, z0 }, { x1, y1, z0 }, { x0, y1, z0 } },
    { { x0, y0, z1 }, { x1, y0, z1 }, { x1, y1, z1 }, { x0, y1, z1 } },
    { { x0, y0, z0 }, { x0, y0, z1 }, { x1, y0, z1 }, { x1, y0, z0 } },
    { { x0, y1, z0 }, { x1, y1, z0 }, { x1, y1, z1 }, { x0, y1, z1 } },
    { { x0, y0, z0 }, { x0, y1, z0 }, { x0, y1, z1 }, { x0, y0, z1 } },
    { { x1, y0, z0 }, { x1, y0, z1 }, { x1, y1, z1 }, { x1, y1, z0 } } };
  Finish(b);
  return b;
}

// A gable-roofed house, ridge along x at the middle of y.
Body MakeHouse(double x0, double x1, double y0, double y1, double eaves, double ridge)
{
  Body b;
  const double ym = 0.5 * (y0 + y1);
  b.Faces = { { { x0, y0, 0 }, { x0, y1, 0 }, { x1, y1, 0 }, { x1, y0, 0 } },
    { { x0, y0, 0 }, { x1, y0, 0 }, { x1, y0, eaves }, { x0, y0, eaves } },
    { { x0, y1, 0 }, { x0, y1, eaves }, { x1, y1, eaves }, { x1, y1, 0 } },
    { { x0, y0, 0 }, { x0, y0, eaves }, { x0, ym, ridge }, { x0, y1, eaves }, { x0, y1, 0 } },
    { { x1, y0, 0 }, { x1, y1, 0 }, { x1, y1, eaves }, { x1, ym, ridge }, { x1, y0, eaves } },
    { { x0, y0, eaves }, { x1, y0, eaves }, { x1, ym, ridge }, { x0, ym, ridge } },
    { { x0, y1, eaves }, { x0, ym, ridge }, { x1, ym, ridge }, { x1, y1, eaves } } };
  Finish(b);
  return b;
}

vtkSmartPointer<vtkPolyData> ToPolyData(const std::vector<Body>& bodies)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIntArray> building;
  building->SetName("BuildingIndex");
  vtkNew<vtkStringArray> ids;
  ids->SetName("BuildingIds");
  for (std::size_t b = 0; b < bodies.size(); ++b)
  {
    for (const Face& f : bodies[b].Faces)
    {
      std::vector<vtkIdType> ring;
      for (const P3& p : f)
        ring.push_back(points->InsertNextPoint(p.data()));
      polys->InsertNextCell(static_cast<vtkIdType>(ring.size()), ring.data());
      building->InsertNextValue(static_cast<int>(b));
    }
    ids->InsertNextValue("B" + std::to_string(b));
  }
  pd->SetPoints(points);
  pd->SetPolys(polys);
  pd->GetCellData()->AddArray(building);
  pd->GetFieldData()->AddArray(ids);
  return pd;
}

// Does the ray p + t d (t > 0) enter the convex body? Clipped against each
// face plane (outward normal n through a face point q).
bool RayHits(const Body& body, const P3& p, const P3& d)
{
  double t0 = 1e-3, t1 = 1e9;
  for (std::size_t f = 0; f < body.Faces.size(); ++f)
  {
    const P3& n = body.Normals[f];
    const double dist = Dot(n, Sub(p, body.Faces[f][0])); // > 0 outside
    const double rate = Dot(n, d);
    if (std::abs(rate) < 1e-12)
    {
      if (dist > 0)
        return false;
      continue;
    }
    const double t = -dist / rate;
    if (rate < 0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
  }
  return t0 < t1 - 1e-6;
}

struct Sample
{
  double X, Y; // window coordinates, pixels (pixel i spans [i, i + 1))
  bool Visible;
  bool Hidden; // turned to the camera but behind another building
};

struct Scene
{
  std::vector<Body> Bodies;
  vtkNew<vtkTrivialProducer> Source;
  vtkNew<vtkTriangleFilter> Triangles;
  vtkNew<vtkCityView> View;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  int W = 320, H = 240;
  double Background[3] = { 0.55, 0.75, 0.95 };

  // Triangulated first (as the city command's input is): then the quads'
  // diagonals are edges of two coplanar triangles, which must not be drawn.
  explicit Scene(bool triangulated = true)
  {
    this->Bodies = { MakeBox(0, 20, 0, 12, 0, 10), MakeHouse(30, 46, 0, 10, 6, 10),
      MakeBox(8, 14, -12, -8, 0, 16) };
    this->Source->SetOutput(ToPolyData(this->Bodies));
    this->Triangles->SetInputConnection(this->Source->GetOutputPort());
    this->View->SetInputConnection(
      triangulated ? this->Triangles->GetOutputPort() : this->Source->GetOutputPort());
    this->View->GetWeights()->AddFocusPoint(-1000, 0, 0);
    this->View->GetPass()->SetCreaseLineWidth(1.0);
    this->Window->SetOffScreenRendering(true);
    this->Window->SetMultiSamples(0);
    this->Window->SetSize(this->W, this->H);
    this->Renderer->SetBackground(this->Background);
    this->Window->AddRenderer(this->Renderer);
    this->View->Install(this->Renderer);
    vtkCamera* c = this->Renderer->GetActiveCamera();
    c->ParallelProjectionOn();
    c->SetFocalPoint(23, 0, 6);
    c->SetPosition(23 - 45, -100, 6 + 60);
    c->SetViewUp(0, 0, 1);
    c->OrthogonalizeViewUp();
    this->Renderer->ResetCamera();
    c->SetParallelScale(0.75 * c->GetParallelScale());
    this->Renderer->ResetCameraClippingRange();
  }

  vtkSmartPointer<vtkUnsignedCharArray> Render()
  {
    this->Window->Render();
    auto pixels = vtkSmartPointer<vtkUnsignedCharArray>::New();
    this->Window->GetPixelData(0, 0, this->W - 1, this->H - 1, 0, pixels);
    return pixels;
  }

  void Write(const std::string& name)
  {
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(this->Window);
    grab->ReadFrontBufferOff();
    vtkNew<vtkPNGWriter> png;
    png->SetInputConnection(grab->GetOutputPort());
    png->SetFileName((std::string(URBANLENS_TEMP_DIR) + "/" + name).c_str());
    png->Write();
  }

  // The crease edges sampled every quarter pixel, the ends' 2 pixels left out.
  std::vector<Sample> Samples()
  {
    vtkCamera* c = this->Renderer->GetActiveCamera();
    vtkMatrix4x4* m =
      c->GetCompositeProjectionTransformMatrix(static_cast<double>(this->W) / this->H, -1.0, 1.0);
    double pos[3], fp[3];
    c->GetPosition(pos);
    c->GetFocalPoint(fp);
    P3 towards = Sub({ pos[0], pos[1], pos[2] }, { fp[0], fp[1], fp[2] });
    const double len = std::sqrt(Dot(towards, towards));
    for (double& v : towards)
      v /= len;
    auto project = [&](const P3& p, double& x, double& y) {
      const double in[4] = { p[0], p[1], p[2], 1.0 };
      double out[4];
      m->MultiplyPoint(in, out);
      x = (out[0] / out[3] + 1.0) * 0.5 * this->W;
      y = (out[1] / out[3] + 1.0) * 0.5 * this->H;
    };
    std::vector<Sample> samples;
    for (std::size_t b = 0; b < this->Bodies.size(); ++b)
    {
      const Body& body = this->Bodies[b];
      for (std::size_t f = 0; f < body.Faces.size(); ++f)
      {
        const Face& face = body.Faces[f];
        for (std::size_t k = 0; k < face.size(); ++k)
        {
          const P3& a = face[k];
          const P3& e = face[(k + 1) % face.size()];
          // The other face with this edge (convex, closed: exactly one).
          int other = -1;
          for (std::size_t g = 0; g < body.Faces.size() && other < 0; ++g)
          {
            if (g == f)
              continue;
            const Face& h = body.Faces[g];
            for (std::size_t j = 0; j < h.size(); ++j)
            {
              const P3& u = h[j];
              const P3& v = h[(j + 1) % h.size()];
              if ((u == a && v == e) || (u == e && v == a))
                other = static_cast<int>(g);
            }
          }
          if (other < static_cast<int>(f))
            continue; // each edge once
          double ax, ay, ex, ey;
          project(a, ax, ay);
          project(e, ex, ey);
          const double pixels = std::hypot(ex - ax, ey - ay);
          const bool turned =
            Dot(body.Normals[f], towards) > 0.02 || Dot(body.Normals[other], towards) > 0.02;
          for (double s = 2.0; s <= pixels - 2.0; s += 0.25)
          {
            const double t = s / pixels;
            const P3 p{ a[0] + t * (e[0] - a[0]), a[1] + t * (e[1] - a[1]),
              a[2] + t * (e[2] - a[2]) };
            bool covered = false;
            for (std::size_t o = 0; o < this->Bodies.size(); ++o)
              covered = covered || (o != b && RayHits(this->Bodies[o], p, towards));
            Sample smp;
            project(p, smp.X, smp.Y);
            smp.Visible = turned && !covered;
            smp.Hidden = turned && covered;
            samples.push_back(smp);
          }
        }
      }
    }
    return samples;
  }

  // The fans' diagonals of faces turned to the camera, not behind another
  // building, sampled at their middle part.
  std::vector<Sample> Diagonals()
  {
    vtkCamera* c = this->Renderer->GetActiveCamera();
    vtkMatrix4x4* m =
      c->GetCompositeProjectionTransformMatrix(static_cast<double>(this->W) / this->H, -1.0, 1.0);
    double pos[3], fp[3];
    c->GetPosition(pos);
    c->GetFocalPoint(fp);
    P3 towards = Sub({ pos[0], pos[1], pos[2] }, { fp[0], fp[1], fp[2] });
    const double len = std::sqrt(Dot(towards, towards));
    for (double& v : towards)
      v /= len;
    std::vector<Sample> out;
    for (std::size_t b = 0; b < this->Bodies.size(); ++b)
      for (std::size_t f = 0; f < this->Bodies[b].Faces.size(); ++f)
      {
        const Face& face = this->Bodies[b].Faces[f];
        if (Dot(this->Bodies[b].Normals[f], towards) <= 0.02)
          continue;
        for (std::size_t k = 0; k + 2 < face.size(); ++k)
          for (double t = 0.3; t <= 0.7; t += 0.02)
          {
            // The diagonals from corner k to k + 2 (for quads: both).
            P3 p;
            for (int i = 0; i < 3; ++i)
              p[i] = face[k][i] + t * (face[k + 2][i] - face[k][i]);
            bool covered = false;
            for (std::size_t o = 0; o < this->Bodies.size(); ++o)
              covered = covered || (o != b && RayHits(this->Bodies[o], p, towards));
            if (covered)
              continue;
            const double in[4] = { p[0], p[1], p[2], 1.0 };
            double q[4];
            m->MultiplyPoint(in, q);
            out.push_back({ (q[0] / q[3] + 1.0) * 0.5 * this->W,
              (q[1] / q[3] + 1.0) * 0.5 * this->H, true, false });
          }
      }
    return out;
  }
};

const unsigned char* At(vtkUnsignedCharArray* px, int w, int x, int y)
{
  return px->GetPointer(3 * (static_cast<vtkIdType>(y) * w + x));
}

// The line colour (0.12, 0.12, 0.14) at three quarters or more of the pixel.
bool Dark(const unsigned char* c)
{
  return c[0] < 120 && c[1] < 120 && c[2] < 120;
}

// Any of the 2 x 2 pixels whose centres surround the point is dark.
bool DarkNear(vtkUnsignedCharArray* px, int w, int h, double x, double y)
{
  const int x0 = static_cast<int>(std::floor(x - 0.5)), y0 = static_cast<int>(std::floor(y - 0.5));
  for (int dy = 0; dy <= 1; ++dy)
    for (int dx = 0; dx <= 1; ++dx)
    {
      const int i = x0 + dx, j = y0 + dy;
      if (i >= 0 && j >= 0 && i < w && j < h && Dark(At(px, w, i, j)))
        return true;
    }
  return false;
}

// Pixels within `radius` of a visible sample.
std::vector<char> NearVisible(const std::vector<Sample>& samples, int w, int h, double radius)
{
  std::vector<char> mask(static_cast<std::size_t>(w) * h, 0);
  for (const Sample& s : samples)
  {
    if (!s.Visible)
      continue;
    for (int j = static_cast<int>(s.Y - radius - 1); j <= static_cast<int>(s.Y + radius + 1); ++j)
      for (int i = static_cast<int>(s.X - radius - 1); i <= static_cast<int>(s.X + radius + 1); ++i)
        if (i >= 0 && j >= 0 && i < w && j < h &&
          std::hypot(i + 0.5 - s.X, j + 0.5 - s.Y) <= radius)
          mask[static_cast<std::size_t>(j) * w + i] = 1;
  }
  return mask;
}

// Samples a couple of pixels away from a change of visibility along their
// edge (where an occluder's silhouette crosses it).
std::vector<Sample> AwayFromTransitions(const std::vector<Sample>& samples)
{
  std::vector<Sample> out;
  for (std::size_t i = 0; i < samples.size(); ++i)
  {
    bool steady = true;
    for (std::size_t j = i >= 12 ? i - 12 : 0; j < std::min(samples.size(), i + 13); ++j)
      if (std::hypot(samples[j].X - samples[i].X, samples[j].Y - samples[i].Y) < 3.0 &&
        samples[j].Visible != samples[i].Visible)
        steady = false;
    if (steady)
      out.push_back(samples[i]);
  }
  return out;
}
}

TEST(CreaseLinesInSurfaces, VisibleCreasesAreDrawnAndNothingElse)
{
  Scene scene;
  ASSERT_EQ(scene.View->GetCreaseLineMode(), vtkMultiStylePass::LinesInSurfaces);
  scene.View->GetPass()->SetFixedWeights(0, 0, 1);
  auto px = scene.Render();
  scene.Write("TestCityViewCreaseLinesOracle.png");
  const std::vector<Sample> samples = scene.Samples();
  const std::vector<Sample> steady = AwayFromTransitions(samples);
  const std::vector<char> nearLine = NearVisible(samples, scene.W, scene.H, 2.5);

  int visible = 0, drawn = 0;
  for (const Sample& s : steady)
    if (s.Visible)
    {
      ++visible;
      drawn += DarkNear(px, scene.W, scene.H, s.X, s.Y);
    }
  EXPECT_GT(visible, 1500) << "the scene shows its creases";
  EXPECT_GE(drawn, visible * 99 / 100) << drawn << " of " << visible << " visible crease samples";

  // A crease behind the tall box: that box's paper, where no visible crease is near.
  int hidden = 0, hiddenDrawn = 0;
  for (const Sample& s : steady)
  {
    const int i = static_cast<int>(s.X), j = static_cast<int>(s.Y);
    if (!s.Hidden || i < 0 || j < 0 || i >= scene.W || j >= scene.H ||
      nearLine[static_cast<std::size_t>(j) * scene.W + i])
      continue;
    ++hidden;
    hiddenDrawn += Dark(At(px, scene.W, i, j));
  }
  EXPECT_GT(hidden, 50) << "part of a crease is behind the tall box";
  EXPECT_EQ(hiddenDrawn, 0) << "of " << hidden << " hidden crease samples";

  // The quads' diagonals (whichever way they were cut, one of the two is an
  // edge of two coplanar triangles; the other crosses the face): never drawn.
  int diagonal = 0, diagonalDrawn = 0;
  for (const Sample& s : scene.Diagonals())
  {
    const int i = static_cast<int>(s.X), j = static_cast<int>(s.Y);
    if (i < 0 || j < 0 || i >= scene.W || j >= scene.H ||
      nearLine[static_cast<std::size_t>(j) * scene.W + i])
      continue;
    ++diagonal;
    diagonalDrawn += Dark(At(px, scene.W, i, j));
  }
  EXPECT_GT(diagonal, 100) << "the faces' diagonals are in view";
  EXPECT_EQ(diagonalDrawn, 0) << "of " << diagonal << " diagonal samples";

  // Everywhere farther than 2.5 pixels from a visible crease: paper or background.
  const double paper[3] = { 0.97, 0.97, 0.95 };
  int far = 0, wrong = 0;
  for (int j = 0; j < scene.H; ++j)
    for (int i = 0; i < scene.W; ++i)
    {
      if (nearLine[static_cast<std::size_t>(j) * scene.W + i])
        continue;
      const unsigned char* c = At(px, scene.W, i, j);
      bool isPaper = true, isBackground = true;
      for (int k = 0; k < 3; ++k)
      {
        isPaper = isPaper && std::abs(c[k] - 255.0 * paper[k]) <= 3.0;
        isBackground = isBackground && std::abs(c[k] - 255.0 * scene.Background[k]) <= 3.0;
      }
      ++far;
      wrong += !isPaper && !isBackground;
    }
  EXPECT_GT(far, scene.W * scene.H / 2);
  EXPECT_EQ(wrong, 0) << "pixels far from every visible crease neither paper nor background";
}

TEST(CreaseLinesInSurfaces, LinesVanishWhereTheLineWeightIsZero)
{
  Scene scene(false); // polygons: fanned by vtkCreaseLines itself
  const std::vector<Sample> steady = AwayFromTransitions(scene.Samples());
  auto drawnShare = [&](double phong, double gooch, double line) {
    scene.View->GetPass()->SetFixedWeights(phong, gooch, line);
    auto px = scene.Render();
    int visible = 0, drawn = 0;
    for (const Sample& s : steady)
      if (s.Visible)
      {
        ++visible;
        drawn += DarkNear(px, scene.W, scene.H, s.X, s.Y);
      }
    return visible ? static_cast<double>(drawn) / visible : 0.0;
  };
  // Gooch's tones are never as dark as the lines in all three channels
  // (the cool tone's blue is at least 0.55).
  EXPECT_EQ(drawnShare(0, 1, 0), 0.0) << "f_l = 0: no lines";
  EXPECT_GE(drawnShare(0, 0, 1), 0.99) << "f_l = 1: the lines";
  scene.Write("TestCityViewCreaseLinesGooch.png");
  // Hidden lines (vtkCityView::SetLinesVisible) are gone too.
  scene.View->SetLinesVisible(false);
  EXPECT_EQ(drawnShare(0, 0, 1), 0.0) << "lines hidden";
}

namespace
{
void CompareWithBaseline(vtkRenderWindow* window, const std::string& name)
{
  window->Render();
  const std::string baseline = std::string(URBANLENS_BASELINE_DIR) + "/" + name + ".png";
  if (std::getenv("URBANLENS_UPDATE_BASELINES"))
  {
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    grab->ReadFrontBufferOff();
    vtkNew<vtkPNGWriter> png;
    png->SetInputConnection(grab->GetOutputPort());
    png->SetFileName(baseline.c_str());
    png->Write();
    GTEST_SKIP() << "baseline written: " << baseline;
  }
  const char* argv[] = { name.c_str(), "-V", baseline.c_str(), "-T", URBANLENS_TEMP_DIR };
  int argc = 5;
  EXPECT_EQ(vtkTesting::Test(argc, const_cast<char**>(argv), window, 10), vtkTesting::PASSED)
    << "compare " << URBANLENS_TEMP_DIR << "/" << name << ".png with " << baseline;
}
}

TEST(CreaseLinesInSurfaces, RegressionImageOfTheDistrict)
{
  vtkNew<vtkCityGMLBuildingReader> reader;
  reader->SetFileName(
    (std::string(URBANLENS_DATA_DIR) + "/berlin_open_data_sample_data.citygml").c_str());
  vtkNew<vtkCityGMLTriangulator> triangles;
  triangles->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkCityView> view;
  view->SetInputConnection(triangles->GetOutputPort());
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(true);
  window->SetMultiSamples(0);
  window->SetSize(640, 480);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1, 1, 1);
  window->AddRenderer(renderer);
  view->Install(renderer);
  view->GetWeights()->AddFocusBuilding("BLDG_0003000e002837ee");
  view->GetWeights()->SetZones(25, 70, 160);
  triangles->Update();
  double b[6];
  triangles->GetOutput()->GetBounds(b);
  const double centre[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  view->LookAt(renderer, centre, 215.0, 40.0, 0.0);
  CompareWithBaseline(window, "TestCityViewLinesInSurfaces");
}
