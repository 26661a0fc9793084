# SPDX-License-Identifier: BSD-3-Clause
# Shaders live in glsl/ and are compiled in as C strings (VTK's own way).
include("${VTK_DIR}/vtkEncodeString.cmake")
set(shader_sources)
set(shader_headers)
foreach (shader IN ITEMS vtkPanoramaSynthesisVS vtkPanoramaSynthesisFS vtkPanoramaDisplayFS
    vtkPanoramaStylizationFS)
  vtk_encode_string(
    INPUT "glsl/${shader}.glsl"
    HEADER_OUTPUT header
    SOURCE_OUTPUT source)
  list(APPEND shader_sources "${source}")
  list(APPEND shader_headers "${header}")
endforeach ()

vtk_module_add_module(UrbanLens::Rendering
  CLASSES vtkPanoramaPass vtkMCOPPanorama vtkUrbanLensPalette vtkPanoramaAppearance
    vtkPanoramaSceneBuilder vtkPanoramaViewport vtkPanoramaDisplayPass vtkPanoramaStylization vtkPanoramaLayoutMarks
    vtkPanoramaLayoutOverlay
  SOURCES PanoramaGeometry.cxx vtkPanoramaArrayTexture.cxx vtkPanoramaPassReadBack.cxx ${shader_sources}
  PRIVATE_HEADERS PanoramaGeometry.h PanoramaTarget.h vtkPanoramaArrayTexture.h vtkPanoramaPassInternals.h
    ${shader_headers})
