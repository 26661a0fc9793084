# SPDX-License-Identifier: BSD-3-Clause
# MakeCity: a synthetic LoD2 CityGML city of N buildings for measurements at
# city scale (Documentation/cityview.md); `urbanlens bench` uses the same
# generator (MakeCity.h) for its 100 000-building row.
add_executable(MakeCity MakeCity.cxx)
set_target_properties(MakeCity PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
