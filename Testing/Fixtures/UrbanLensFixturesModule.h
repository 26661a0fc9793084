// SPDX-License-Identifier: BSD-3-Clause
// The fixtures are a static library linked into the tests and the bench, never
// installed: nothing to export.
#ifndef UrbanLensFixturesModule_h
#define UrbanLensFixturesModule_h
#define URBANLENSFIXTURES_EXPORT
#endif
