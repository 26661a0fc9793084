# SPDX-License-Identifier: BSD-3-Clause
urbanlens_add_test(TestThematic RENDERING BASELINE "${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline"
  LIBRARIES UrbanLens::Thematic UrbanLens::Rendering UrbanLens::Facades UrbanLens::IO UrbanLens::Fixtures
    VTK::RenderingCore VTK::IOImage OpenEXR::OpenEXR
  DEFINITIONS URBANLENS_COLORMAP_DATA="${CMAKE_CURRENT_SOURCE_DIR}/../../data/ColorMaps.txt")
urbanlens_add_test(TestFacadeAtlas LIBRARIES UrbanLens::Thematic UrbanLens::Facades UrbanLens::IO)
