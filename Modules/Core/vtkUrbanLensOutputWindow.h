// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkUrbanLensOutputWindow
 * @brief   VTK's output window as one clean line per message on stderr.
 *
 * What no observer catches (a warning of a reader nobody watches, a VTK
 * class's own error) goes to VTK's output window, which by default prints
 * VTK's logger lines: colour codes, the source file and line, the object's
 * address, several lines per message. Installed with Install(), every such
 * message becomes one line "PROGRAM: error: MESSAGE", "PROGRAM: warning:
 * MESSAGE" or "PROGRAM: vtk: MESSAGE" (plain text), the message taken
 * through vtkUrbanLensMessages::MessageOf, the way the CLI prints what its
 * message collector gathered. The command-line program and the desktop app
 * both install it, so their consoles read alike.
 */
#ifndef vtkUrbanLensOutputWindow_h
#define vtkUrbanLensOutputWindow_h

#include "UrbanLensCoreModule.h"
#include "vtkOutputWindow.h"

#include <string>

class URBANLENSCORE_EXPORT vtkUrbanLensOutputWindow : public vtkOutputWindow
{
public:
  static vtkUrbanLensOutputWindow* New();
  vtkTypeMacro(vtkUrbanLensOutputWindow, vtkOutputWindow);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The name each line starts with ("urbanlens" by default). */
  vtkSetStringMacro(ProgramName);
  vtkGetStringMacro(ProgramName);
  ///@}

  void DisplayText(const char* text) override;

  /**
   * The line DisplayText prints for `text` (no newline); empty for a text
   * that is dropped: the executive's "returned failure for request" dump
   * only repeats the error that caused it, which is printed on its own.
   * `kind` is "error", "warning" or "vtk".
   */
  static std::string LineFor(const char* programName, const char* kind, const char* text);

  /**
   * Makes a new window for `programName` VTK's output window and turns off
   * vtkLogger's stderr output (the executive logs pipeline failures there
   * as multi-line dumps, again repeating an error already printed).
   */
  static void Install(const char* programName);

protected:
  vtkUrbanLensOutputWindow();
  ~vtkUrbanLensOutputWindow() override;

private:
  char* ProgramName = nullptr;

  vtkUrbanLensOutputWindow(const vtkUrbanLensOutputWindow&) = delete;
  void operator=(const vtkUrbanLensOutputWindow&) = delete;
};

#endif
