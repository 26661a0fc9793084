add_executable(TestPanorama TestPanorama.cxx)
target_link_libraries(TestPanorama PRIVATE
  UrbanLens::Rendering UrbanLens::Facades UrbanLens::IO VTK::TestingRendering VTK::RenderingOpenGL2 VTK::IOImage
  VTK::IOXML VTK::ImagingCore OpenEXR::OpenEXR GTest::gtest_main)
target_compile_definitions(TestPanorama PRIVATE
  URBANLENS_DATA_DIR="${URBANLENS_DATA_DIR}"
  URBANLENS_BASELINE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline"
  URBANLENS_TEMP_DIR="${CMAKE_BINARY_DIR}/Testing/Temporary")
gtest_discover_tests(TestPanorama DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES PROPERTIES LABELS rendering)

# The CPU geometry of the pass (private header of the module): no display.
add_executable(TestPanoramaGeometry TestPanoramaGeometry.cxx)
target_link_libraries(TestPanoramaGeometry PRIVATE UrbanLens::Rendering GTest::gtest_main)
target_include_directories(TestPanoramaGeometry PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../..")
gtest_discover_tests(TestPanoramaGeometry DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES)
