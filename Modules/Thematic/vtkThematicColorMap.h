/**
 * @class   vtkThematicColorMap
 * @brief   The colour maps users expect for thematic data, as 256-entry tables.
 *
 * Presets: "viridis", "inferno", "plasma", "cividis" (the perceptually
 * uniform maps of matplotlib), "coolwarm" (Moreland's diverging map) and
 * "grey". Each is interpolated linearly in sRGB between its published key
 * colours (viridis #440154 #3b528b #21918c #5ec962 #fde725; inferno #000004
 * #420a68 #932667 #dd513a #fca50a #fcffa4; plasma #0d0887 #6a00a8 #b12a90
 * #e16462 #fca636 #f0f921; cividis #00204d #414d6b #7c7b78 #bcaf6f #ffea46;
 * coolwarm (59,76,192) (221,221,221) (180,4,38)), which stays within a few
 * levels of the full tables. NaN means "no data" and gets its own colour.
 */
#ifndef vtkThematicColorMap_h
#define vtkThematicColorMap_h

#include "UrbanLensThematicModule.h"
#include "vtkObject.h"

#include <string>
#include <vector>

class vtkLookupTable;

class URBANLENSTHEMATIC_EXPORT vtkThematicColorMap : public vtkObject
{
public:
  static vtkThematicColorMap* New();
  vtkTypeMacro(vtkThematicColorMap, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  static std::vector<std::string> GetPresetNames();

  /** 256 RGBA entries for `name`; false for an unknown name. */
  static bool GetTable(const std::string& name, unsigned char rgba[256 * 4]);

  /** A vtkLookupTable over [minimum, maximum] with the NaN colour set (nullptr for an unknown name). */
  static vtkLookupTable* NewLookupTable(const std::string& name, double minimum, double maximum);

  /** The no-data colour (a mid grey darker than any preset's middle). */
  static void GetNoDataColor(double rgb[3]);

protected:
  vtkThematicColorMap() = default;
  ~vtkThematicColorMap() override = default;

private:
  vtkThematicColorMap(const vtkThematicColorMap&) = delete;
  void operator=(const vtkThematicColorMap&) = delete;
};

#endif
