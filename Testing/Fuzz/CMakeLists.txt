# SPDX-License-Identifier: BSD-3-Clause
# libFuzzer targets (clang only: configure with URBANLENS_FUZZ=ON, as
# scripts/sanitize.sh does, which also instruments the modules with
# -fsanitize=fuzzer-no-link so that coverage reaches into them).
foreach (target IN ITEMS FuzzCityGML FuzzRasters FuzzBookmarks)
  add_executable(${target} ${target}.cxx)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach ()
target_link_libraries(FuzzCityGML PRIVATE UrbanLens::IO UrbanLens::Facades)
target_link_libraries(FuzzRasters PRIVATE UrbanLens::IO UrbanLens::Facades UrbanLens::Thematic ZLIB::ZLIB)
target_link_libraries(FuzzBookmarks PRIVATE UrbanLens::Interaction)
add_executable(MakeFuzzSeeds MakeFuzzSeeds.cxx)
target_link_libraries(MakeFuzzSeeds PRIVATE ZLIB::ZLIB)
