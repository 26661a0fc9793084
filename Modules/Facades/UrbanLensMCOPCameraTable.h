// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   UrbanLensMCOPCameraTable
 * @brief   The camera table of an MCOP panorama, as one documented type.
 *
 * vtkMCOPCameraRig writes it; vtkPanoramaPass, vtkFacadeRasters, the
 * benchmark and the tests read or write it through this class, so that
 * its columns are typed once. One row per camera:
 *
 * - FacadeRow (int): the row in vtkFacadeExtractor's façade table (-1: none)
 * - BuildingIndex, FacadeIndex (int): the façade's building and its place in the footprint
 * - Position, FocalPoint, ViewUp, Direction (double x 3): the orthographic camera (local frame, m)
 * - WindowWidth, WindowHeight (double): the view window (m)
 * - ClipNear, ClipFar (double): distances from the camera (m)
 * - ViewportX0, ViewportX1 (int): the camera's pixel columns [x0, x1) of the panorama
 * - ViewportY0, ViewportY1 (int): its pixel rows [y0, y1) (origin bottom left; absent or
 *   y1 = -1: the full height)
 * - Ring (int): the footprint ring of its façades (0 outer; absent: 0)
 * - LayoutRow (int): the row of the layout it is drawn in, 0 at the top (absent: 0)
 * - FacadeCount (int): façades it covers, rows FacadeRow .. FacadeRow + count - 1 (absent: 1)
 *
 * The rectangle [x0, x1) x [y0, y1) is the camera's place in the shared
 * target, and this class is the one place that reads it: synthesis
 * squeezes the camera's window into it, and CameraAt, PixelToWindow and
 * Along are what picking, navigation and the app use to go from a pixel
 * to a camera, to its window and along the footprint across row ends.
 *
 * Field data: `PanoramaSize` (int x 2: width, height in pixels); the rig
 * adds `PixelSize`, `WindowBottom`, `WindowTop`, the layout (`Layout`,
 * `LayoutRows`: ring, kind, y0, y1 and first and last camera of every
 * row) and the georeference.
 *
 * FacadeFrame is the other half of the contract: 16 floats per camera that
 * the panorama's thematic shader reads (vtkFacadeRasters::BuildTextures
 * packs them, glsl/vtkPanoramaSynthesisFS.glsl unpacks them).
 */
#ifndef UrbanLensMCOPCameraTable_h
#define UrbanLensMCOPCameraTable_h

#include "UrbanLensFacadesModule.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <string>
#include <vector>

class vtkTable;

class URBANLENSFACADES_EXPORT UrbanLensMCOPCameraTable
{
public:
  /** One row of the table. */
  struct Camera
  {
    int FacadeRow = -1;
    int BuildingIndex = -1;
    int FacadeIndex = -1;
    double Position[3] = { 0, 0, 0 };
    double FocalPoint[3] = { 0, 0, 0 };
    double ViewUp[3] = { 0, 0, 1 };
    double Direction[3] = { 0, 1, 0 };
    double WindowWidth = 0;
    double WindowHeight = 0;
    double ClipNear = 0;
    double ClipFar = 0;
    int ViewportX0 = 0;
    int ViewportX1 = 0;
    int ViewportY0 = 0;
    int ViewportY1 = -1; // -1: the panorama's full height (as Read gives it)
    int Ring = 0;
    int LayoutRow = 0;
    int FacadeCount = 1;
  };

  /**
   * The façade frame of one camera for the thematic mapping, packed as 16
   * floats (four RGBA texels): origin (the façade's left-bottom corner) xyz,
   * width; right xyz, height; up xyz, raster layer (-1: none); raster
   * columns, rows, on-plane tolerance (m), unused.
   */
  struct FacadeFrame
  {
    double Origin[3] = { 0, 0, 0 };
    double Width = 0;
    double Right[3] = { 1, 0, 0 };
    double Height = 0;
    double Up[3] = { 0, 0, 1 };
    int Layer = -1;
    int RasterSize[2] = { 0, 0 };
    double Tolerance = 0;
    static constexpr int Floats = 16;
    void Pack(float out[Floats]) const;
  };

  /** A table of `cameras` with PanoramaSize (width, height). */
  static vtkSmartPointer<vtkTable> New(const std::vector<Camera>& cameras, int width, int height);

  /** Adds the columns of `cameras` to `table` (which has none of them yet). */
  static void AddColumns(vtkTable* table, const std::vector<Camera>& cameras);

  /** Sets (or replaces) the PanoramaSize field array. */
  static void SetPanoramaSize(vtkTable* table, int width, int height);

  /** PanoramaSize of `table`; false (0 x 0) where it has none. */
  static bool GetPanoramaSize(vtkTable* table, int& width, int& height);

  /**
   * Reads every row. Position, Direction, ViewUp, WindowWidth,
   * WindowHeight, ClipNear, ClipFar, ViewportX0 and ViewportX1 are needed
   * (false and `error` naming the first missing column otherwise); the
   * others default as in Camera.
   */
  static bool Read(vtkTable* table, std::vector<Camera>& cameras, std::string& error);

  /** The camera whose rectangle holds panorama pixel (px, py) (continuous, bottom left); -1: none.
   */
  static int CameraAt(const std::vector<Camera>& cameras, double px, double py);

  /** Panorama pixel (px, py) in camera `c`'s window: (x, y) in metres from the window's centre. */
  static void PixelToWindow(const Camera& c, double px, double py, double& x, double& y);

  /** The inverse of PixelToWindow. */
  static void WindowToPixel(const Camera& c, double x, double y, double& px, double& py);

  /**
   * Moves `dx` pixel columns along the footprint from pixel (px, py) of
   * camera `camera`: past a camera's end into the next camera of the same
   * ring of the same building (in the next row where the row ends), at the same height of the
   * window; a ring is closed, so past its last camera comes its first
   * (negative dx: backwards). Returns the camera reached (its pixel in
   * outPx, outPy), or -1 where `camera` is not in the table.
   */
  static int Along(const std::vector<Camera>& cameras, int camera, double px, double py, double dx,
    double& outPx, double& outPy);
};

#endif
