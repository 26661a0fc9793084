add_executable(urbanlens
  urbanlens.cxx
  JsonWriter.cxx
  CityLoader.cxx
  CommandInfo.cxx
  CommandPanorama.cxx
  Display.cxx)
find_package(X11 REQUIRED)
target_link_libraries(urbanlens PRIVATE UrbanLens::IO UrbanLens::Facades UrbanLens::Rendering
  VTK::CommonCore VTK::CommonDataModel VTK::IOImage X11::X11)
install(TARGETS urbanlens RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
