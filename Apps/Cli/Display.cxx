// SPDX-License-Identifier: BSD-3-Clause
#include "Display.h"

#include <X11/Xlib.h>

#include <cstdlib>
#include <iostream>
#include <string>
#include <unistd.h>
#include <vector>

namespace
{
bool CanOpenDisplay()
{
  const char* name = std::getenv("DISPLAY");
  if (!name || !*name)
    return false;
  ::Display* display = XOpenDisplay(nullptr);
  if (!display)
    return false;
  XCloseDisplay(display);
  return true;
}

bool InPath(const char* program)
{
  const char* path = std::getenv("PATH");
  std::string p = path ? path : "";
  std::size_t start = 0;
  while (start <= p.size())
  {
    std::size_t end = p.find(':', start);
    std::string dir = p.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (!dir.empty() && ::access((dir + "/" + program).c_str(), X_OK) == 0)
      return true;
    if (end == std::string::npos)
      break;
    start = end + 1;
  }
  return false;
}
}

bool EnsureDisplay(int argc, char* argv[])
{
  if (CanOpenDisplay())
    return true;
  if (!std::getenv("URBANLENS_NO_XVFB") && !std::getenv("URBANLENS_UNDER_XVFB") &&
    InPath("xvfb-run"))
  {
    ::setenv("URBANLENS_UNDER_XVFB", "1", 1);
    std::vector<char*> args = { const_cast<char*>("xvfb-run"), const_cast<char*>("-a"),
      const_cast<char*>("-s"), const_cast<char*>("-screen 0 1280x1024x24 -noreset") };
    for (int i = 0; i < argc; ++i)
      args.push_back(argv[i]);
    args.push_back(nullptr);
    ::execvp("xvfb-run", args.data());
  }
  std::cerr << "urbanlens: error: no X display to render with (DISPLAY is "
            << (std::getenv("DISPLAY") ? "unreachable" : "unset")
            << "); run under xvfb-run -a, or install xvfb\n";
  return false;
}
