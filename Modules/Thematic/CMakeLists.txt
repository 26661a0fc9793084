vtk_module_add_module(UrbanLens::Thematic
  CLASSES vtkThematicColorMap vtkFacadeRasters vtkSolarExposure)
vtk_module_link(UrbanLens::Thematic PRIVATE OpenEXR::OpenEXR JsonCpp::JsonCpp)
