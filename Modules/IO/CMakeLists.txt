# SPDX-License-Identifier: BSD-3-Clause
set(classes
  vtkCityModelReader
  vtkCityGMLBuildingReader
  vtkCityJSONBuildingReader
  vtkUrbanLensCRS
  vtkGBufferEXRWriter
  vtkUrbanLensLocalFrame
  vtkCityObjectInfo
  vtkCityObjectTree
  vtkMeasurementWriter
  vtkBuildingPartitioner
  vtkPanoramaTileWriter
  vtkUrbanLensPNGWriter)

vtk_module_add_module(UrbanLens::IO
  CLASSES ${classes}
  # The readers' rooms (design.md, "Reading"): the parsed form, the CityGML
  # parser, and the stages vtkCityModelReader runs after any parser.
  SOURCES GBufferEXRChannels.cxx UrbanLensPNGStream.cxx
    UrbanLensCityGMLParser.cxx UrbanLensCityGMLStream.cxx UrbanLensCitySelection.cxx
    UrbanLensParsedCity.cxx
    UrbanLensCitySurfaces.cxx UrbanLensCoordinateChecks.cxx UrbanLensCityOutput.cxx
  PRIVATE_HEADERS GBufferEXRChannels.h UrbanLensPNGStream.h UrbanLensParsedCity.h
    UrbanLensCityGMLParser.h UrbanLensCitySelection.h UrbanLensCitySurfaces.h
    UrbanLensCoordinateChecks.h UrbanLensCityOutput.h)
# The third-party packages through vtk_module_find_package, so that the
# installed UrbanLensConfig.cmake finds them as well (GeographicLib's find
# module: the top-level CMakeLists.txt puts it on CMAKE_MODULE_PATH). PROJ
# (Debian's libproj-dev) defines every CRS and datum shift; zlib reads .gml.gz.
vtk_module_find_package(PACKAGE GeographicLib)
vtk_module_find_package(PACKAGE OpenEXR VERSION 3)
vtk_module_find_package(PACKAGE PROJ CONFIG_MODE)
vtk_module_find_package(PACKAGE ZLIB)
vtk_module_find_package(PACKAGE PNG)
vtk_module_include(UrbanLens::IO PRIVATE "${GeographicLib_INCLUDE_DIRS}")
vtk_module_link(UrbanLens::IO PRIVATE ${GeographicLib_LIBRARIES})
vtk_module_link(UrbanLens::IO PRIVATE OpenEXR::OpenEXR PROJ::proj ZLIB::ZLIB PNG::PNG)
