add_executable(urbanlens
  urbanlens.cxx
  JsonWriter.cxx
  CityLoader.cxx
  CommandInfo.cxx
  CommandPanorama.cxx
  CommandBench.cxx
  CommandSolar.cxx
  CommandCity.cxx
  BenchCity.cxx
  Display.cxx
  TempFiles.cxx
  OutputFiles.cxx)
find_package(X11 REQUIRED)
target_link_libraries(urbanlens PRIVATE UrbanLens::IO UrbanLens::Facades UrbanLens::Rendering UrbanLens::Thematic UrbanLens::CityView OpenEXR::OpenEXR
  VTK::CommonCore VTK::CommonDataModel VTK::IOImage VTK::IOCityGML VTK::ImagingCore
  VTK::RenderingOpenGL2 VTK::opengl VTK::glew X11::X11)
target_include_directories(urbanlens PRIVATE "${CMAKE_SOURCE_DIR}/Apps")
target_compile_definitions(urbanlens PRIVATE URBANLENS_SOURCE_DATA_DIR="${CMAKE_SOURCE_DIR}/Data")
install(TARGETS urbanlens RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
