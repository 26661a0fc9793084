# SPDX-License-Identifier: BSD-3-Clause
# The Qt desktop app: widgets and wiring over the UrbanLens modules.
find_package(Qt5 COMPONENTS Widgets Concurrent Test REQUIRED)
set(CMAKE_AUTOMOC ON)
# MainWindow keeps the widgets and the wiring; each feature is a controller.
add_library(UrbanLensApp STATIC MainWindow.cxx MainWindowViews.cxx MainWindowPanels.cxx
  MeasurementController.cxx ThematicController.cxx SolarJob.cxx ObjectController.cxx
  FlightController.cxx MenuController.cxx AppCells.cxx
  OverviewStyle.cxx DetailStyle.cxx CityWindow.cxx CityWindowPanel.cxx CityWindowSetups.cxx
  AppOptions.cxx ErrorReporter.cxx Readout.cxx IdentifyPanel.cxx OverviewLabels.cxx
  OpenJob.cxx ReadingLog.cxx)
target_include_directories(UrbanLensApp PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(UrbanLensApp PRIVATE URBANLENS_VERSION="${PROJECT_VERSION}")
target_link_libraries(UrbanLensApp PUBLIC
  UrbanLens::Core UrbanLens::Session UrbanLens::IO UrbanLens::Facades UrbanLens::Rendering UrbanLens::Interaction UrbanLens::Thematic UrbanLens::CityView
  VTK::GUISupportQt VTK::RenderingAnnotation VTK::RenderingFreeType VTK::IOImage VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::FiltersGeneral VTK::FiltersGeometry
  Qt5::Widgets Qt5::Concurrent)
# Object factories (OpenGL render window, FreeType text for the legends).
vtk_module_autoinit(TARGETS UrbanLensApp MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
add_executable(UrbanLens_program main.cxx FpsBenchmark.cxx)
target_link_libraries(UrbanLens_program PRIVATE UrbanLensApp)
target_include_directories(UrbanLens_program PRIVATE "${CMAKE_SOURCE_DIR}/Apps")
# bin/UrbanLens is the launcher (huge pages for malloc), the program is in libexec.
urbanlens_add_launcher(UrbanLens UrbanLens_program)

if (URBANLENS_BUILD_TESTING)
  # Testing/Cxx: the project's bad-input corpus (HostileCorpus.h).
  urbanlens_add_test(TestUrbanLensApp SOURCES Testing/Cxx/TestUrbanLensApp.cxx Testing/Cxx/TestAppControllers.cxx
    Testing/Cxx/TestAppLayout.cxx Testing/Cxx/TestAppOpening.cxx NO_MAIN
    RENDERING WINDOWS TIMEOUT 120 BASELINE "${CMAKE_CURRENT_SOURCE_DIR}/Testing/Data/Baseline"
    LIBRARIES UrbanLensApp Qt5::Test ZLIB::ZLIB INCLUDES "${CMAKE_SOURCE_DIR}/Testing/Cxx" "${CMAKE_SOURCE_DIR}/Testing/Tools")

  # The command line is parsed before any display is opened: --help and an
  # unknown argument must work with DISPLAY unset.
  add_test(NAME UrbanLens.HelpWithoutDisplay COMMAND sh -c
    "out=$(env -u DISPLAY -u WAYLAND_DISPLAY \"$0\" --help) && echo \"$out\" | grep -q '^usage: UrbanLens'"
    $<TARGET_FILE:UrbanLens>)
  add_test(NAME UrbanLens.UnknownArgumentWithoutDisplay COMMAND sh -c
    "err=$(env -u DISPLAY -u WAYLAND_DISPLAY \"$0\" --no-such-option 2>&1); rc=$?; test $rc -eq 2 && echo \"$err\" | grep -q \"unexpected argument '--no-such-option'\""
    $<TARGET_FILE:UrbanLens>)
  add_test(NAME UrbanLens.BadCrsWithoutDisplay COMMAND sh -c
    "err=$(env -u DISPLAY -u WAYLAND_DISPLAY \"$0\" x.gml --crs EPSG:99999999 2>&1); rc=$?; test $rc -eq 2 && echo \"$err\" | grep -q \"crs 'EPSG:99999999'\""
    $<TARGET_FILE:UrbanLens>)
  add_test(NAME UrbanLens.HelpNamesGzip COMMAND sh -c
    "env -u DISPLAY -u WAYLAND_DISPLAY \"$0\" --help | grep -q 'gzip-compressed as .gz'"
    $<TARGET_FILE:UrbanLens>)
  urbanlens_test_labels(UrbanLens.HelpWithoutDisplay UrbanLens.UnknownArgumentWithoutDisplay
    UrbanLens.BadCrsWithoutDisplay UrbanLens.HelpNamesGzip)
  # The console as the CLI's (issue 28): a reader warning nobody observes is
  # one "UrbanLens: warning:" line naming the file, not VTK's logger line
  # with colour codes, source position and object address.
  add_test(NAME UrbanLens.WarningsAreCleanConsoleLines COMMAND sh -c
    "\"$0\" \"$1\" --building BLDG_0003000e002837ee --screenshot \"$2.png\" 2>\"$2.err\"; rc=$?; cat \"$2.err\"; test $rc -eq 0 && grep -q '^UrbanLens: warning: .*berlin_open_data_sample_data.citygml: 12 polygon(s) could not be triangulated' \"$2.err\" && ! grep -q 'WARN|\\|Warning: In\\|(0x' \"$2.err\" && ! grep -q \"$(printf '\\033')\" \"$2.err\""
    $<TARGET_FILE:UrbanLens> "${URBANLENS_DATA_DIR}/berlin_open_data_sample_data.citygml"
    "${CMAKE_BINARY_DIR}/Testing/Temporary/app-console")
  urbanlens_test_labels(UrbanLens.WarningsAreCleanConsoleLines RENDERING)

  urbanlens_add_test(TestCityWindow SOURCES Testing/Cxx/TestCityWindow.cxx NO_MAIN RENDERING WINDOWS TIMEOUT 120
    LIBRARIES UrbanLensApp Qt5::Test)
endif ()
