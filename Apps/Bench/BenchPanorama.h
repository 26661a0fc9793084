// SPDX-License-Identifier: BSD-3-Clause
// The panorama's measured stages: vtkPanoramaPass against what a user would
// do with stock VTK (one orthographic render per façade, vtkWindowToImageFilter
// + vtkImageAppend) and against one single-camera render of the same pixels;
// first frames with their files written as the CLI writes them; building
// after building as `panorama --all` draws them.
#ifndef BenchPanorama_h
#define BenchPanorama_h

#include "BenchModels.h"
#include "BenchRows.h"

#include "vtkNew.h"
#include "vtkRenderWindow.h"

#include <string>

class vtkImageData;

namespace urbanlens
{
namespace bench
{

class PanoramaRunner
{
public:
  int Repeat = 5;
  bool OursOnly = false; // --ours-only: no stock, single or 1-camera baselines (profiling)
  std::string Scratch;   // folder of the first frames' files

  /** Opens the window that keeps the GL context for the run; Renderer() names its GPU. */
  PanoramaRunner();
  const std::string& Renderer() const { return this->RendererName; }

  /** Every stage and baseline of `m` at about `pixels` pixels; `stock`: the stock runs too. */
  PanoramaRow Measure(const Model& m, double pixels, bool stock, const std::string& label);

  /**
   * panorama --all: every building of `m` after the other through one pass
   * (a new rig each, the whole city's geometry), each read back; the targets
   * kept while they fit, or made anew at each size. Returns the whole batch's
   * wall time (ms); `buildings` gets their number.
   */
  double Batch(const Model& m, bool keepTargets, int maxSide, int& buildings);

private:
  struct Fresh
  {
    double Ms = NAN, Setup = NAN, ReadBack = NAN, Exr = NAN;
    double Render = NAN, Synthesis = NAN, ReadBackWall = NAN, Png = NAN; // wall times
  };
  void Ours(const Model& m, vtkTable* rig, PanoramaRow& row);
  double Stock(
    const Model& m, vtkTable* rig, int H, bool defaultMultisampling, double* cold = nullptr);
  Fresh FreshPanorama(
    const Model& m, vtkTable* rig, bool gbuffers, bool edges, bool exr, vtkImageData* image);
  double FirstFrame(const Model& m, vtkTable* rig, PanoramaRow& row);
  double FirstPicture(const Model& m, vtkTable* rig, bool gbuffers, PanoramaRow* stages = nullptr);
  void EncoderComparison(vtkImageData* image, PanoramaRow& row);
  double StockFirst(const Model& m, vtkTable* rig, int H, double* pngMs);
  double Single(const Model& m, int W, int H);

  vtkNew<vtkRenderWindow> Window;
  std::string RendererName;
};
}
}

#endif
