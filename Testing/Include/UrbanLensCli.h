// SPDX-License-Identifier: BSD-3-Clause
// Runs the urbanlens program as a user does, for the command-line tests.
#ifndef UrbanLensCli_h
#define UrbanLensCli_h

#include <json/json.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace urbanlens_test
{
struct Result
{
  int Code = -1;
  std::string Out, Err;
};

// Runs urbanlens with the arguments (already shell-quoted) and an optional
// environment prefix; captures stdout, stderr and the exit code.
inline Result Urbanlens(const std::string& args, const std::string& env = "")
{
  static int counter = 0;
  // ctest runs every case as its own process, two at a time: keep names apart.
  const std::string base = std::string(URBANLENS_TEMP_DIR) + "/cli" + std::to_string(::getpid()) +
    "_" + std::to_string(++counter);
  const std::string cmd =
    env + " '" + URBANLENS_EXECUTABLE + "' " + args + " >'" + base + ".out' 2>'" + base + ".err'";
  const int status = std::system(cmd.c_str());
  Result r;
  r.Code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  auto slurp = [](const std::string& f) {
    std::ifstream in(f);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  r.Out = slurp(base + ".out");
  r.Err = slurp(base + ".err");
  return r;
}

inline std::string Data(const std::string& f)
{
  return "'" + std::string(URBANLENS_DATA_DIR) + "/" + f + "'";
}

inline bool Exists(const std::string& path)
{
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

inline Json::Value Parse(const std::string& text)
{
  Json::Value v;
  Json::CharReaderBuilder b;
  std::string errors;
  std::istringstream in(text);
  EXPECT_TRUE(Json::parseFromStream(b, in, &v, &errors)) << errors << "\n" << text;
  return v;
}
}

#endif
