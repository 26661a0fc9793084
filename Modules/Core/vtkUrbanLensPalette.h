// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkUrbanLensPalette
 * @brief   The one colour per CityGML surface type that every UrbanLens view shows.
 *
 * The reader's `SurfaceType` cell array codes a surface as 0 other, 1 wall,
 * 2 roof, 3 ground, 4 closure, 5 outer ceiling, 6 outer floor (see
 * vtkCityGMLBuildingReader). The panorama, the app's detail view and the
 * city view all colour a surface by this table, so that a wall looks the
 * same in each: walls light stone, roofs tile red, ground grey, closures
 * light blue. A code outside 0..6 gets the colour of "other".
 */
#ifndef vtkUrbanLensPalette_h
#define vtkUrbanLensPalette_h

#include "UrbanLensCoreModule.h"
#include "vtkObject.h"

class URBANLENSCORE_EXPORT vtkUrbanLensPalette : public vtkObject
{
public:
  static vtkUrbanLensPalette* New();
  vtkTypeMacro(vtkUrbanLensPalette, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Number of surface types with a colour of their own (codes 0 .. count - 1). */
  static constexpr int NumberOfSurfaceTypes =
    9; // the reader's SurfaceTypes, windows and doors included

  ///@{
  /** The colour of a surface type, in bytes or in [0, 1] (byte / 255). */
  static void GetSurfaceColor(int surfaceType, unsigned char rgb[3]);
  static void GetSurfaceColor(int surfaceType, double rgb[3]);
  ///@}

protected:
  vtkUrbanLensPalette() = default;
  ~vtkUrbanLensPalette() override = default;

private:
  vtkUrbanLensPalette(const vtkUrbanLensPalette&) = delete;
  void operator=(const vtkUrbanLensPalette&) = delete;
};

#endif
