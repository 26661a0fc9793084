// SPDX-License-Identifier: BSD-3-Clause
// `MakeCity N OUT.gml [SEED]`: writes a synthetic LoD2 CityGML 2.0 city of N
// buildings (see MakeCity.h), e.g. 100000 for the city-scale measurements
// of Documentation/cityview.md (about 350 MB).
#include "MakeCity.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

int main(int argc, char* argv[])
{
  char* end = nullptr;
  const long long count = argc >= 3 ? std::strtoll(argv[1], &end, 10) : 0;
  if (argc < 3 || argc > 4 || !end || *end || count < 1 || count > 100000000)
  {
    std::fprintf(stderr, "usage: MakeCity N OUT.gml [SEED] (N from 1 to 100000000)\n");
    return 2;
  }
  std::uint64_t seed = 24;
  if (argc == 4)
  {
    seed = std::strtoull(argv[3], &end, 10);
    if (!*argv[3] || *end)
    {
      std::fprintf(stderr, "MakeCity: the seed is a whole number, not '%s'\n", argv[3]);
      return 2;
    }
  }
  // Written beside the target and renamed when complete: no half-written city.
  const std::string temporary = std::string(argv[2]) + ".part";
  std::FILE* out = std::fopen(temporary.c_str(), "wb");
  if (!out)
  {
    std::fprintf(stderr, "MakeCity: %s: cannot be written: %s\n", argv[2], std::strerror(errno));
    return 1;
  }
  std::setvbuf(out, nullptr, _IOFBF, 1 << 20);
  urbanlens::CityMaker maker(seed);
  const bool written = maker.Write(out, count);
  if (std::fclose(out) != 0 || !written || std::rename(temporary.c_str(), argv[2]) != 0)
  {
    std::fprintf(stderr, "MakeCity: %s: the write failed: %s\n", argv[2], std::strerror(errno));
    std::remove(temporary.c_str());
    return 1;
  }
  return 0;
}
