# SPDX-License-Identifier: BSD-3-Clause
set(_baseline "${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline")
urbanlens_add_test(TestPanorama RENDERING BASELINE "${_baseline}"
  LIBRARIES UrbanLens::Rendering UrbanLens::Facades UrbanLens::IO UrbanLens::Core UrbanLens::Fixtures
    VTK::TestingRendering VTK::RenderingOpenGL2 VTK::opengl VTK::IOImage VTK::IOXML VTK::ImagingCore OpenEXR::OpenEXR)

# The CPU geometry of the pass (private header of the module): no display.
urbanlens_add_test(TestPanoramaGeometry LIBRARIES UrbanLens::Rendering INCLUDES "${CMAKE_CURRENT_SOURCE_DIR}/../..")

# The stylization stage: edges against a CPU reference, one image per style.
urbanlens_add_test(TestPanoramaStylization RENDERING BASELINE "${_baseline}"
  LIBRARIES UrbanLens::Rendering UrbanLens::Facades UrbanLens::IO VTK::TestingRendering VTK::IOImage)

# Tile-based synthesis: PNG and tiled OpenEXR from pieces against the whole panorama.
urbanlens_add_test(TestPanoramaTiles RENDERING
  LIBRARIES UrbanLens::Rendering UrbanLens::Facades UrbanLens::IO VTK::IOImage OpenEXR::OpenEXR)

# The row layout's marks as overlay geometry, against the camera table: no display.
urbanlens_add_test(TestPanoramaLayoutOverlay LIBRARIES UrbanLens::Rendering UrbanLens::Facades UrbanLens::IO)
