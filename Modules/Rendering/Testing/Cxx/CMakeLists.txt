# SPDX-License-Identifier: BSD-3-Clause
add_executable(TestPanorama TestPanorama.cxx)
target_link_libraries(TestPanorama PRIVATE
  UrbanLens::Rendering UrbanLens::Facades UrbanLens::IO VTK::TestingRendering VTK::RenderingOpenGL2 VTK::opengl VTK::IOImage
  VTK::IOXML VTK::ImagingCore OpenEXR::OpenEXR GTest::gtest_main)
target_compile_definitions(TestPanorama PRIVATE
  URBANLENS_DATA_DIR="${URBANLENS_DATA_DIR}"
  URBANLENS_BASELINE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline"
  URBANLENS_TEMP_DIR="${CMAKE_BINARY_DIR}/Testing/Temporary")
urbanlens_gtest(TestPanorama RENDERING)

# The CPU geometry of the pass (private header of the module): no display.
add_executable(TestPanoramaGeometry TestPanoramaGeometry.cxx)
target_link_libraries(TestPanoramaGeometry PRIVATE UrbanLens::Rendering GTest::gtest_main)
target_include_directories(TestPanoramaGeometry PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../..")
urbanlens_gtest(TestPanoramaGeometry)

# The stylization stage: edges against a CPU reference, one image per style.
add_executable(TestPanoramaStylization TestPanoramaStylization.cxx)
target_link_libraries(TestPanoramaStylization PRIVATE
  UrbanLens::Rendering UrbanLens::Facades UrbanLens::IO VTK::TestingRendering VTK::IOImage GTest::gtest_main)
target_compile_definitions(TestPanoramaStylization PRIVATE
  URBANLENS_DATA_DIR="${URBANLENS_DATA_DIR}"
  URBANLENS_BASELINE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline"
  URBANLENS_TEMP_DIR="${CMAKE_BINARY_DIR}/Testing/Temporary")
urbanlens_gtest(TestPanoramaStylization RENDERING)

# Tile-based synthesis: PNG and tiled OpenEXR from pieces against the whole panorama.
add_executable(TestPanoramaTiles TestPanoramaTiles.cxx)
target_link_libraries(TestPanoramaTiles PRIVATE
  UrbanLens::Rendering UrbanLens::Facades UrbanLens::IO VTK::IOImage OpenEXR::OpenEXR GTest::gtest_main)
target_compile_definitions(TestPanoramaTiles PRIVATE
  URBANLENS_DATA_DIR="${URBANLENS_DATA_DIR}"
  URBANLENS_TEMP_DIR="${CMAKE_BINARY_DIR}/Testing/Temporary")
urbanlens_gtest(TestPanoramaTiles RENDERING)

# The row layout's marks as overlay geometry, against the camera table: no display.
add_executable(TestPanoramaLayoutOverlay TestPanoramaLayoutOverlay.cxx)
target_link_libraries(TestPanoramaLayoutOverlay PRIVATE
  UrbanLens::Rendering UrbanLens::Facades UrbanLens::IO GTest::gtest_main)
target_compile_definitions(TestPanoramaLayoutOverlay PRIVATE URBANLENS_DATA_DIR="${URBANLENS_DATA_DIR}")
urbanlens_gtest(TestPanoramaLayoutOverlay)
