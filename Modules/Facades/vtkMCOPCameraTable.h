/**
 * @class   vtkMCOPCameraTable
 * @brief   The camera table of an MCOP panorama, as one documented type.
 *
 * vtkMCOPCameraRig writes it; vtkPanoramaPass, vtkFacadeRasters, the
 * benchmark and the tests read or write it through this class, so that
 * its columns are typed once. One row per camera:
 *
 * | column | type | meaning |
 * |---|---|---|
 * | FacadeRow | int | row in vtkFacadeExtractor's façade table (-1: none) |
 * | BuildingIndex, FacadeIndex | int | the façade's building and its place in the footprint |
 * | Position, FocalPoint, ViewUp, Direction | double x 3 | the orthographic camera (local frame, m) |
 * | WindowWidth, WindowHeight | double | the view window (m) |
 * | ClipNear, ClipFar | double | distances from the camera (m) |
 * | ViewportX0, ViewportX1 | int | the camera's pixel columns [x0, x1) of the panorama |
 *
 * Field data: `PanoramaSize` (int x 2: width, height in pixels); the rig
 * adds `PixelSize`, `WindowBottom`, `WindowTop` and the georeference.
 *
 * FacadeFrame is the other half of the contract: 16 floats per camera that
 * the panorama's thematic shader reads (vtkFacadeRasters::BuildTextures
 * packs them, glsl/vtkPanoramaSynthesisFS.glsl unpacks them).
 */
#ifndef vtkMCOPCameraTable_h
#define vtkMCOPCameraTable_h

#include "UrbanLensFacadesModule.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <string>
#include <vector>

class vtkTable;

class URBANLENSFACADES_EXPORT vtkMCOPCameraTable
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
};

#endif
