// SPDX-License-Identifier: BSD-3-Clause
// Interactive-rate benchmark of the desktop app (a benchmark, not a test):
// frames per second while orbiting the detail view and while HoverCam
// follows the mouse over the overview, each view at a given size.
#ifndef FpsBenchmark_h
#define FpsBenchmark_h

#include <QString>

class MainWindow;

/** Runs both measurements and returns a Markdown section with the table. */
QString RunFpsBenchmark(MainWindow& window, int width, int height, int frames);

#endif
