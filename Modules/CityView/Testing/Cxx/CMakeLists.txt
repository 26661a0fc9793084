# SPDX-License-Identifier: BSD-3-Clause
# Weights, ranks, crease lines and style geometry: no display.
urbanlens_add_test(TestFocusStyleWeights
  LIBRARIES UrbanLens::CityView UrbanLens::Facades UrbanLens::IO VTK::FiltersSources
  INCLUDES "${CMAKE_CURRENT_SOURCE_DIR}/../..")

# The pass: GPU weights against the CPU and a ray cast, regression images.
urbanlens_add_test(TestMultiStylePass RENDERING BASELINE "${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline"
  LIBRARIES UrbanLens::CityView UrbanLens::Facades UrbanLens::IO VTK::TestingRendering VTK::RenderingOpenGL2
    VTK::FiltersSources VTK::FiltersCore VTK::IOImage
  INCLUDES "${CMAKE_CURRENT_SOURCE_DIR}/../..")

# Semantic foci against the files' text; the setup document.
urbanlens_add_test(TestCityViewSetup LIBRARIES UrbanLens::CityView UrbanLens::IO)

# Crease lines inside the surfaces against CPU-projected crease edges of hand-built buildings.
urbanlens_add_test(TestCityViewCreaseLines RENDERING BASELINE "${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline"
  LIBRARIES UrbanLens::CityView UrbanLens::Facades UrbanLens::IO VTK::TestingRendering VTK::RenderingOpenGL2
    VTK::FiltersCore VTK::IOImage
  INCLUDES "${CMAKE_CURRENT_SOURCE_DIR}/../..")

# Importance-driven level of detail: the forms drawn against separate reads, a hand-built block.
urbanlens_add_test(TestBuildingLevelOfDetail
  LIBRARIES UrbanLens::CityView UrbanLens::Facades UrbanLens::IO)
