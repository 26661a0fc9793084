// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkUrbanLensMessages
 * @brief   The message of a VTK error or warning text, as one line for a user.
 *
 * vtkErrorMacro and vtkWarningMacro send "ERROR: In FILE, line N\nCLASS
 * (ADDRESS): message" (or "Warning: ..."): the source position and the
 * object's address mean nothing to a user, and UrbanLens's messages name
 * the input file themselves. The CLI's message collector and output
 * window, the app's error boxes and the image reader all keep the message
 * alone through MessageOf().
 */
#ifndef vtkUrbanLensMessages_h
#define vtkUrbanLensMessages_h

#include "UrbanLensCoreModule.h"
#include "vtkObject.h"

#include <string>

class URBANLENSCORE_EXPORT vtkUrbanLensMessages : public vtkObject
{
public:
  static vtkUrbanLensMessages* New();
  vtkTypeMacro(vtkUrbanLensMessages, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The message of `text` (an ErrorEvent's or WarningEvent's call data, or
   * what the output window is given): VTK's "ERROR: In ...\nCLASS (ADDRESS): "
   * or "Warning: In ...\n..." header taken off where there is one, trailing
   * newlines and spaces too. Empty for null.
   */
  static std::string MessageOf(const char* text);

protected:
  vtkUrbanLensMessages() = default;
  ~vtkUrbanLensMessages() override = default;

private:
  vtkUrbanLensMessages(const vtkUrbanLensMessages&) = delete;
  void operator=(const vtkUrbanLensMessages&) = delete;
};

#endif
