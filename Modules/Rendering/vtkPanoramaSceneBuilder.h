// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPanoramaSceneBuilder
 * @brief   The CPU half of the panorama: actors -> triangles clipped, culled and ordered per
 * camera.
 *
 * Given the camera table of vtkMCOPCameraRig and the props of a renderer,
 * it gathers the triangles of every visible vtkActor (vtkPolyDataMapper
 * input, triangles or convex polygons, in world coordinates), colours
 * them by vtkPanoramaAppearance (materials, surface types, photo layers)
 * and hands each camera the pieces of them it can see (Culling): the
 * vertex stream of vtkPanoramaPass's one draw. It also packs the cameras'
 * view-projections for the vertex shader (CameraTexels per camera).
 * No OpenGL here: what it builds can be checked on the CPU.
 */
#ifndef vtkPanoramaSceneBuilder_h
#define vtkPanoramaSceneBuilder_h

#include "UrbanLensRenderingModule.h"
#include "vtkObject.h"

#include <memory>
#include <string>
#include <utility>
#include <vector>

class vtkPanoramaAppearance;
class vtkProp;
class vtkTable;

namespace urbanlens
{
struct Vertex;
}

class URBANLENSRENDERING_EXPORT vtkPanoramaSceneBuilder : public vtkObject
{
public:
  static vtkPanoramaSceneBuilder* New();
  vtkTypeMacro(vtkPanoramaSceneBuilder, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** What the CPU does before the GPU draws (vtkPanoramaPass's SlabCulling and HiddenCulling). */
  enum CullingModes
  {
    NoCulling = 0, ///< every triangle for every camera as it is, for the GPU to clip
    ClipCulling,   ///< clipped to each camera's box; edge-on ones and slivers left out
    HiddenCulling  ///< and pieces hidden at every pixel left out too
  };

  ///@{
  /** Default HiddenCulling. */
  vtkSetClampMacro(Culling, int, NoCulling, HiddenCulling);
  vtkGetMacro(Culling, int);
  ///@}

  ///@{
  /**
   * Whether each camera looks only at the triangles an R-tree finds near
   * its box (default on) or at every triangle. The pieces are the same to
   * the bit; off is the benchmark's baseline.
   */
  vtkSetMacro(SpatialIndex, bool);
  vtkGetMacro(SpatialIndex, bool);
  vtkBooleanMacro(SpatialIndex, bool);
  ///@}

  ///@{
  /**
   * Whether hidden culling settles the pixels surely inside or outside a
   * piece a row at a time (default on) or tests every pixel of its box.
   * The pieces are the same to the bit; off is the benchmark's baseline.
   */
  vtkSetMacro(RowSpans, bool);
  vtkGetMacro(RowSpans, bool);
  vtkBooleanMacro(RowSpans, bool);
  ///@}

  ///@{
  /**
   * Whether a camera sees the other buildings' surfaces only behind its
   * façade plane, by NeighbourTolerance (default on). A shared (party)
   * wall's camera stands inside the neighbour: without this the
   * neighbour's coplanar wall z-fights with the building's own, the roof
   * edges that end on the wall show as dotted lines, and what of the
   * neighbour lies within the near slab cuts notches into the wall. The
   * building's own geometry (balconies, eaves within the near slab) is
   * still seen from the near plane on. Needs the reader's BuildingIndex
   * cell array and the rig's BuildingIndex column; off is the earlier
   * picture, for comparison.
   */
  vtkSetMacro(NeighboursBehindFacade, bool);
  vtkGetMacro(NeighboursBehindFacade, bool);
  vtkBooleanMacro(NeighboursBehindFacade, bool);
  /** How far behind the façade plane (m) neighbours' surfaces start to show (default 0.05). */
  vtkSetClampMacro(NeighbourTolerance, double, 0.0, 100.0);
  vtkGetMacro(NeighbourTolerance, double);
  ///@}

  ///@{
  /** Point or cell array whose first component becomes the vertices' thematic value (none: empty).
   */
  void SetThematicArray(const std::string& name);
  const std::string& GetThematicArray() const { return this->ThematicArray; }
  ///@}

  /** The colour rule and photo layers (one of its own by default). */
  vtkPanoramaAppearance* GetAppearance() { return this->Appearance; }

  /**
   * What a build depends on: the rig, each actor and its input, each with
   * its modification time. A rebuild is due when the stamp differs from the
   * one built, in any object or time: setting an older rig (or polydata)
   * again is a change although no time grew. The neighbour rule enters as
   * its settings.
   */
  using InputStamp = std::vector<std::pair<const vtkObject*, vtkMTimeType>>;
  InputStamp GetInputStamp(vtkTable* rig, vtkProp** props, int count) const;

  /**
   * Builds the cameras and the vertex stream. `rig` must have the columns of
   * vtkMCOPCameraRig and its PanoramaSize; returns false (and sets
   * GetErrorMessage) otherwise.
   */
  bool Build(vtkTable* rig, vtkProp** props, int count);

  /**
   * Texels (RGBA float) per camera in GetCameraTexels(): world -> clip rows
   * x, y, z; viewport (NDC x0, x1, near, far); viewport (NDC y0, y1, 0, 0):
   * the camera's rectangle of UrbanLensMCOPCameraTable.
   */
  static constexpr int CameraTexels = 5;

  ///@{
  /** Results of the last Build(). */
  const std::vector<urbanlens::Vertex>& GetVertices() const;
  std::size_t GetNumberOfVertices() const;
  const std::vector<float>& GetCameraTexels() const;
  int GetNumberOfCameras() const;
  int GetNumberOfBuiltProps() const { return this->BuiltProps; }
  /** Warnings of the last Build() (e.g. unreadable photographs), one a line. */
  const std::vector<std::string>& GetWarnings() const { return this->Warnings; }
  /** Whether ThematicArray is set and some built geometry lacks it. */
  bool GetThematicArrayMissing() const { return this->ThematicArrayMissing; }
  const std::string& GetErrorMessage() const { return this->ErrorMessage; }
  ///@}

protected:
  vtkPanoramaSceneBuilder();
  ~vtkPanoramaSceneBuilder() override;

private:
  vtkPanoramaSceneBuilder(const vtkPanoramaSceneBuilder&) = delete;
  void operator=(const vtkPanoramaSceneBuilder&) = delete;

  int Culling = HiddenCulling;
  bool SpatialIndex = true;
  bool RowSpans = true;
  bool NeighboursBehindFacade = true;
  double NeighbourTolerance = 0.05;
  std::string ThematicArray;
  vtkPanoramaAppearance* Appearance;
  int BuiltProps = 0;
  bool ThematicArrayMissing = false;
  std::vector<std::string> Warnings;
  std::string ErrorMessage;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
