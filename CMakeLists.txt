# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.16)
# Whether this build folder was configured before (see URBANLENS_BUILD_BENCHMARKS).
if (DEFINED CACHE{UrbanLens_BINARY_DIR})
  set(_urbanlens_configured_before ON)
endif ()
# C is enabled because VTK's MPI lookup in find_package(VTK) needs it.
project(UrbanLens VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

option(BUILD_SHARED_LIBS "Build the UrbanLens modules as shared libraries" ON)
option(URBANLENS_BUILD_TESTING "Build the test suite" ON)
option(URBANLENS_BUILD_BENCHMARKS "Build the bench into the CLI (urbanlens bench, scripts/bench.sh)" ON)
# The option did nothing and defaulted to OFF before the bench had its own
# target: a build folder configured then holds that OFF though nobody chose
# it. It is turned ON once there; a folder's first configuration takes
# -DURBANLENS_BUILD_BENCHMARKS=OFF as given.
if (_urbanlens_configured_before AND NOT DEFINED CACHE{_URBANLENS_BENCHMARKS_OPTION_REAL}
    AND NOT URBANLENS_BUILD_BENCHMARKS)
  message(STATUS "URBANLENS_BUILD_BENCHMARKS: OFF from before the bench was optional, turned ON")
  set(URBANLENS_BUILD_BENCHMARKS ON CACHE BOOL "Build the bench into the CLI (urbanlens bench, scripts/bench.sh)" FORCE)
endif ()
set(_URBANLENS_BENCHMARKS_OPTION_REAL ON CACHE INTERNAL "URBANLENS_BUILD_BENCHMARKS builds or leaves out the bench")
option(URBANLENS_FUZZ "Build the libFuzzer targets (clang; see scripts/sanitize.sh)" OFF)
set(URBANLENS_WRAP_PYTHON AUTO CACHE STRING
  "Python wrapping (import urbanlens): AUTO builds it when VTK's Python wrapping is installed")
set_property(CACHE URBANLENS_WRAP_PYTHON PROPERTY STRINGS AUTO ON OFF)

include(GNUInstallDirs)
# Installed programs find the module libraries beside them.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMath CommonTransforms
  FiltersCore FiltersGeneral FiltersGeometry FiltersModeling FiltersSources
  IOCore IOGeometry IOImage IOXML IOParallelXML IOCityGML expat jsoncpp ImagingCore opengl glew
  GUISupportQt InteractionWidgets RenderingAnnotation RenderingFreeType
  RenderingCore RenderingOpenGL2 InteractionStyle
  TestingCore TestingRendering)

set(URBANLENS_GEOGRAPHICLIB_MODULE_DIR /usr/share/cmake/geographiclib)
list(APPEND CMAKE_MODULE_PATH "${URBANLENS_GEOGRAPHICLIB_MODULE_DIR}")
find_package(GeographicLib REQUIRED)
find_package(CGAL REQUIRED)
find_package(citygml REQUIRED)
find_package(OpenEXR 3 REQUIRED)
# libpng and libjpeg directly: VTK 9.1's readers crash (PNG) or leak (JPEG)
# on broken files.
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)

if (URBANLENS_BUILD_TESTING)
  enable_testing()
  include(CTest)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  include(cmake/UrbanLensTesting.cmake)
  set(URBANLENS_DATA_DIR "${CMAKE_SOURCE_DIR}/Data")
  set(URBANLENS_TEST_DATA_DIR "${CMAKE_SOURCE_DIR}/Testing/Data")
  # The tests' scratch folder (URBANLENS_TEMP_DIR): ctest makes it on its
  # first run, a test binary started by hand before that would find none.
  file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/Testing/Temporary")
endif ()

vtk_module_find_modules(_urbanlens_module_files "${CMAKE_CURRENT_SOURCE_DIR}/Modules")
vtk_module_scan(
  MODULE_FILES      ${_urbanlens_module_files}
  REQUEST_MODULES   UrbanLens::Core UrbanLens::IO UrbanLens::Facades UrbanLens::Rendering UrbanLens::Interaction UrbanLens::Thematic UrbanLens::CityView UrbanLens::Session
  PROVIDES_MODULES  _urbanlens_modules
  ENABLE_TESTS      ${URBANLENS_BUILD_TESTING})

vtk_module_build(
  MODULES             ${_urbanlens_modules}
  INSTALL_EXPORT      UrbanLens
  INSTALL_HEADERS     ON
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/urbanlens"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/UrbanLens"
  VERSION             "${PROJECT_VERSION}"
  SOVERSION           "0"
  TEST_DIRECTORY_NAME "Testing")

include(cmake/UrbanLensWrapPython.cmake)
if (_urbanlens_wrap_python)
  add_subdirectory(Wrapping/Python)
endif ()

# The installed config finds the third-party packages the modules link
# (vtk_module_find_package in Modules/*/CMakeLists.txt).
vtk_module_export_find_packages(
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/UrbanLens"
  FILE_NAME         "UrbanLens-vtk-module-find-packages.cmake"
  MODULES           ${_urbanlens_modules})

# Buildings made in code for the tests and the bench: not installed.
add_subdirectory(Testing/Fixtures)
include(cmake/UrbanLensLauncher.cmake)
if (URBANLENS_BUILD_BENCHMARKS)
  add_subdirectory(Apps/Bench)
endif ()
add_subdirectory(Apps/Cli)
add_subdirectory(Apps/Desktop)
if (URBANLENS_BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
if (URBANLENS_FUZZ)
  add_subdirectory(Testing/Fuzz)
endif ()

# Exported package: find_package(UrbanLens [COMPONENTS IO Facades ...]) gives
# UrbanLens::IO, UrbanLens::Facades, ...; the components are the modules.
string(REPLACE "UrbanLens::" "" URBANLENS_COMPONENTS "${_urbanlens_modules}")
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/UrbanLensConfig.cmake.in
  "${CMAKE_BINARY_DIR}/UrbanLensConfig.cmake"
  INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/UrbanLens")
write_basic_package_version_file("${CMAKE_BINARY_DIR}/UrbanLensConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_BINARY_DIR}/UrbanLensConfig.cmake"
              "${CMAKE_BINARY_DIR}/UrbanLensConfigVersion.cmake"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/UrbanLens")

include(cmake/UrbanLensCPack.cmake)
