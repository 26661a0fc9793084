// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkThematicColorMap
 * @brief   The colour maps users expect for thematic data, as 256-entry tables.
 *
 * Presets: "viridis", "inferno", "plasma", "magma", "cividis" (the
 * perceptually uniform maps of matplotlib: its published 256-entry tables,
 * data/ColorMaps.txt, rounded to 8 bits), "coolwarm" (Moreland's diverging
 * map: VTK's diverging colour space between his end points) and "grey".
 * NaN means "no data" and gets its own colour.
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

  /** A vtkLookupTable over [minimum, maximum] with the NaN colour set (nullptr for an unknown
   * name). */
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
