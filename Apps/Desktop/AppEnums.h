// SPDX-License-Identifier: BSD-3-Clause
// The app's modes as named values: the controllers, the menus and the tests
// share them, so they live apart from any one class.
#ifndef AppEnums_h
#define AppEnums_h

struct AppEnums
{
  /** What a mouse action in the overview does (the Mode menu; keys 1 to 4 in this order). */
  enum Mode
  {
    Navigate, ///< click: fly to an orthogonal view
    HoverCam, ///< mouse move: the detail camera follows along the façades
    Sketch,   ///< drag: sketch a camera path, flown after release
    Measure   ///< two clicks: distance; shift-drag: area
  };
  static constexpr int NumberOfModes = 4;

  /** How a view colours the building (the Colouring panel's order). */
  enum Coloring
  {
    SurfaceColors = 0,
    PhotoColors = 1,
    ThematicColors = 2
  };

  /** Which of the two views the window shows (View > Maximise ...). */
  enum class ShownViews
  {
    Detail,
    Overview,
    Both
  };
};

#endif
