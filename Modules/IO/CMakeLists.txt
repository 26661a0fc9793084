# SPDX-License-Identifier: BSD-3-Clause
set(classes
  vtkCityGMLBuildingReader
  vtkCityJSONBuildingReader
  vtkUrbanLensCRS
  vtkGBufferEXRWriter
  vtkBuildingPolygonBuilder
  vtkUrbanLensImageReader
  vtkUrbanLensLocalFrame
  vtkCityObjectInfo
  vtkCityObjectTree
  vtkMeasurementWriter
  vtkBuildingPartitioner
  vtkPanoramaTileWriter
  vtkUrbanLensHugePages
  vtkUrbanLensMessages
  vtkUrbanLensOutputWindow
  vtkUrbanLensFileSet
  vtkUrbanLensPNGWriter)

vtk_module_add_module(UrbanLens::IO
  CLASSES ${classes}
  SOURCES GBufferEXRChannels.cxx UrbanLensPNGStream.cxx UrbanLensJson.cxx
  HEADERS UrbanLensJson.h
  PRIVATE_HEADERS vtkCityGMLBuildingReaderInternal.h GBufferEXRChannels.h UrbanLensPNGStream.h)
vtk_module_include(UrbanLens::IO PRIVATE "${GeographicLib_INCLUDE_DIRS}")
vtk_module_link(UrbanLens::IO PRIVATE ${GeographicLib_LIBRARIES})
vtk_module_link(UrbanLens::IO PRIVATE OpenEXR::OpenEXR)
# PROJ (Debian's libproj-dev) defines every CRS and datum shift; zlib reads .gml.gz.
find_package(PROJ CONFIG REQUIRED)
find_package(ZLIB REQUIRED)
vtk_module_link(UrbanLens::IO PRIVATE PROJ::proj ZLIB::ZLIB PNG::PNG JPEG::JPEG)
