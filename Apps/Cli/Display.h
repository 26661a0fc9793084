// SPDX-License-Identifier: BSD-3-Clause
// Debian's VTK renders through X (no OSMesa/EGL). Rendering commands make
// sure a display is reachable first, so they never die in VTK's X abort.
#ifndef Display_h
#define Display_h

/**
 * Returns true when an X display can be opened. Otherwise, unless
 * URBANLENS_NO_XVFB is set, re-executes the program under `xvfb-run -a`
 * (does not return on success); failing that prints one error line and
 * returns false.
 */
bool EnsureDisplay(int argc, char* argv[]);

#endif
