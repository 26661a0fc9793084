# SPDX-License-Identifier: BSD-3-Clause
# The pass's GLSL lives in .glsl files, compiled in as C strings.
set(_cityview_shaders)
foreach (_shader IN ITEMS vtkMultiStyleWeightsVS vtkMultiStyleWeightsFS vtkMultiStyleSurfaceFS vtkMultiStyleLineFS
    vtkMultiStyleCreaseFS)
  vtk_encode_string(
    INPUT         "glsl/${_shader}.glsl"
    HEADER_OUTPUT _header
    SOURCE_OUTPUT _source)
  list(APPEND _cityview_shaders "${_source}")
  list(APPEND _cityview_shader_headers "${_header}")
endforeach ()

vtk_module_add_module(UrbanLens::CityView
  CLASSES vtkFocusStyleWeights vtkCreaseLines vtkBuildingStyleGeometry vtkMultiStylePass vtkCityView
          vtkBuildingQuery vtkCityViewSetup vtkCityViewLegend vtkBuildingLevelOfDetail
  SOURCES FocusZones.cxx CityViewJson.cxx ${_cityview_shaders}
  PRIVATE_HEADERS FocusZones.h CityViewJson.h ${_cityview_shader_headers})
