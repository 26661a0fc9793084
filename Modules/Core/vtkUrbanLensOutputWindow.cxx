// SPDX-License-Identifier: BSD-3-Clause
#include "vtkUrbanLensOutputWindow.h"

#include "vtkLogger.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkUrbanLensMessages.h"

#include <cstring>
#include <iostream>

vtkStandardNewMacro(vtkUrbanLensOutputWindow);

vtkUrbanLensOutputWindow::vtkUrbanLensOutputWindow()
{
  this->SetProgramName("urbanlens");
}

vtkUrbanLensOutputWindow::~vtkUrbanLensOutputWindow()
{
  this->SetProgramName(nullptr);
}

std::string vtkUrbanLensOutputWindow::LineFor(
  const char* programName, const char* kind, const char* text)
{
  if (!text || std::strstr(text, "returned failure for request"))
    return std::string();
  std::string message = vtkUrbanLensMessages::MessageOf(text);
  // vtkGenericWarningMacro's header has no object: "Generic Warning: In
  // FILE, line N" alone on the first line.
  const std::size_t nl = message.find('\n');
  if (message.compare(0, 16, "Generic Warning:") == 0 && nl != std::string::npos)
    message = message.substr(nl + 1);
  return std::string(programName ? programName : "") + ": " + kind + ": " +
    message.substr(0, message.find('\n'));
}

void vtkUrbanLensOutputWindow::DisplayText(const char* text)
{
  const char* kind = "vtk";
  switch (this->GetCurrentMessageType())
  {
    case MESSAGE_TYPE_ERROR:
      kind = "error";
      break;
    case MESSAGE_TYPE_WARNING:
    case MESSAGE_TYPE_GENERIC_WARNING:
      kind = "warning";
      break;
    default:
      break;
  }
  const std::string line = LineFor(this->ProgramName, kind, text);
  if (!line.empty())
    std::cerr << line << std::endl;
}

void vtkUrbanLensOutputWindow::Install(const char* programName)
{
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  vtkNew<vtkUrbanLensOutputWindow> window;
  window->SetProgramName(programName);
  vtkOutputWindow::SetInstance(window);
}

void vtkUrbanLensOutputWindow::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ProgramName: " << (this->ProgramName ? this->ProgramName : "(none)") << "\n";
}
