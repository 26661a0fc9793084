# SPDX-License-Identifier: BSD-3-Clause
# matplotlib's published colour tables, compiled in as one C string.
vtk_encode_string(
  INPUT         "data/ColorMaps.txt"
  NAME          vtkThematicColorMapsData
  HEADER_OUTPUT _colormaps_header
  SOURCE_OUTPUT _colormaps_source)

vtk_module_add_module(UrbanLens::Thematic
  CLASSES vtkThematicColorMap vtkFacadeRasters vtkFacadeRasterReader vtkSolarExposure vtkSolarExposureWriter
          vtkFacadeAtlas
  SOURCES "${_colormaps_source}"
  PRIVATE_HEADERS "${_colormaps_header}")
vtk_module_find_package(PACKAGE OpenEXR VERSION 3)
vtk_module_link(UrbanLens::Thematic PRIVATE OpenEXR::OpenEXR)
