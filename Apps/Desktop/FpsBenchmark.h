// SPDX-License-Identifier: BSD-3-Clause
// Interactive-rate benchmark of the desktop app (a benchmark, not a test):
// frames per second while orbiting the detail view and while HoverCam
// follows the mouse over the overview, each view at a given size.
#ifndef FpsBenchmark_h
#define FpsBenchmark_h

#include <QString>

#include <string>
#include <vector>

class CityWindow;
class MainWindow;

/** Runs both measurements and returns a Markdown section with the table. */
QString RunFpsBenchmark(MainWindow& window, int width, int height, int frames);

/**
 * The city window at city scale: opens `file` in `window` (its view
 * `width` x `height`), focuses on `focus`, and returns a Markdown section
 * with what the user waits for: the open (read, triangulation, the view's
 * set-up), the first frame, and the orbit's ms per frame (median of
 * `frames`). Empty where the file does not open.
 */
QString RunCityFpsBenchmark(CityWindow& window, const QString& file,
  const std::vector<std::string>& focus, int width, int height, int frames);

#endif
