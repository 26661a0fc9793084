vtk_module_add_module(UrbanLens::Thematic
  CLASSES vtkThematicColorMap vtkFacadeRasters vtkSolarExposure vtkFacadeAtlas)
vtk_module_link(UrbanLens::Thematic PRIVATE OpenEXR::OpenEXR JsonCpp::JsonCpp)
