set(classes
  vtkCityGMLBuildingReader
  vtkUrbanLensCRS
  vtkGBufferEXRWriter
  vtkBuildingPolygonBuilder
  vtkUrbanLensImageReader)

vtk_module_add_module(UrbanLens::IO
  CLASSES ${classes})
vtk_module_include(UrbanLens::IO PRIVATE "${GeographicLib_INCLUDE_DIRS}")
vtk_module_link(UrbanLens::IO PRIVATE ${GeographicLib_LIBRARIES})
vtk_module_link(UrbanLens::IO PRIVATE OpenEXR::OpenEXR)
vtk_module_link(UrbanLens::IO PRIVATE PNG::PNG JPEG::JPEG)
