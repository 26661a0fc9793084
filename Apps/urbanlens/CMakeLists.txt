add_executable(urbanlens
  urbanlens.cxx
  JsonWriter.cxx
  CityLoader.cxx
  CommandInfo.cxx)
target_link_libraries(urbanlens PRIVATE UrbanLens::IO UrbanLens::Facades VTK::CommonCore VTK::CommonDataModel)
install(TARGETS urbanlens RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
