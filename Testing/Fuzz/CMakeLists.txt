# SPDX-License-Identifier: BSD-3-Clause
# libFuzzer targets (clang only: configure with URBANLENS_FUZZ=ON, as
# scripts/sanitize.sh does, which also instruments the modules with
# -fsanitize=fuzzer-no-link so that coverage reaches into them).
foreach (target IN ITEMS FuzzCityGML FuzzRasters FuzzBookmarks FuzzCityJSON FuzzCommandLine
  FuzzCitySetup)
  add_executable(${target} ${target}.cxx)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach ()
target_link_libraries(FuzzCityGML PRIVATE UrbanLens::IO UrbanLens::Facades)
target_link_libraries(FuzzRasters PRIVATE UrbanLens::Core UrbanLens::IO UrbanLens::Facades UrbanLens::Thematic ZLIB::ZLIB)
target_link_libraries(FuzzBookmarks PRIVATE UrbanLens::Interaction)
target_link_libraries(FuzzCityJSON PRIVATE UrbanLens::IO UrbanLens::Facades)
# Focus setups and queries against one real model of the project's samples.
target_link_libraries(FuzzCitySetup PRIVATE UrbanLens::IO UrbanLens::Facades UrbanLens::CityView)
target_compile_definitions(FuzzCitySetup PRIVATE
  URBANLENS_FUZZ_CITY_MODEL="${CMAKE_SOURCE_DIR}/Data/zurich-lod2-citygml1.xml")
# The command-line front end: the program's own command sources (all but
# its main), built with its includes, definitions and libraries.
find_package(CLI11 CONFIG REQUIRED)
find_package(X11 REQUIRED)
find_package(TinyGLTF CONFIG REQUIRED) # the export command's glTF encoder
get_target_property(_cli_sources urbanlens_program SOURCES)
list(REMOVE_ITEM _cli_sources urbanlens.cxx)
list(TRANSFORM _cli_sources PREPEND "${CMAKE_SOURCE_DIR}/Apps/Cli/")
target_sources(FuzzCommandLine PRIVATE ${_cli_sources})
target_include_directories(FuzzCommandLine PRIVATE "${CMAKE_SOURCE_DIR}/Apps/Cli"
  $<TARGET_PROPERTY:urbanlens_program,INCLUDE_DIRECTORIES>)
target_compile_definitions(FuzzCommandLine PRIVATE
  $<TARGET_PROPERTY:urbanlens_program,COMPILE_DEFINITIONS>)
target_link_libraries(FuzzCommandLine PRIVATE
  $<TARGET_PROPERTY:urbanlens_program,LINK_LIBRARIES> ZLIB::ZLIB)
add_executable(MakeFuzzSeeds MakeFuzzSeeds.cxx)
target_link_libraries(MakeFuzzSeeds PRIVATE ZLIB::ZLIB)
