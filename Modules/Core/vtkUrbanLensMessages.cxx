// SPDX-License-Identifier: BSD-3-Clause
#include "vtkUrbanLensMessages.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkUrbanLensMessages);

std::string vtkUrbanLensMessages::MessageOf(const char* text)
{
  std::string t = text ? text : "";
  // The header ends at the first "): " after its first line: the object's
  // "CLASS (ADDRESS)". A message may hold "): " itself.
  const std::size_t nl = t.find('\n');
  if (nl != std::string::npos && (t.compare(0, 5, "ERROR") == 0 || t.compare(0, 7, "Warning") == 0))
  {
    const std::size_t object = t.find("): ", nl);
    if (object != std::string::npos)
      t = t.substr(object + 3);
  }
  while (!t.empty() && (t.back() == '\n' || t.back() == ' '))
    t.pop_back();
  return t;
}

void vtkUrbanLensMessages::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent); // no settings
}
