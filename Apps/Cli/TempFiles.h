// SPDX-License-Identifier: BSD-3-Clause
// Temporary files of this process (vtkUrbanLensFileSet names them "*.part<pid>*")
// are removed when a signal ends the process, so a killed batch leaves no
// half-written file behind. The normal exit paths remove their own.
#ifndef TempFiles_h
#define TempFiles_h

#include <string>

/**
 * Watches `directory` (up to 8 in all): on SIGINT, SIGTERM, SIGHUP or
 * SIGQUIT every entry whose name holds ".part<this pid>" is unlinked, then
 * the signal ends the process as it would have. Only async-signal-safe calls
 * run in the handler (getdents64, unlinkat, raise).
 */
void RemoveTemporariesOnSignal(const std::string& directory);

#endif
