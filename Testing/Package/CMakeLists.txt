# SPDX-License-Identifier: BSD-3-Clause
# The installed package as another project sees it: ctest installs this build
# into a prefix under the build tree, then configures, builds and runs
# Testing/Package/Consumer against it with find_package(UrbanLens COMPONENTS ...).
set(_prefix "${CMAKE_BINARY_DIR}/Testing/Temporary/install-prefix")
set(_consumer "${CMAKE_BINARY_DIR}/Testing/Temporary/consumer")
set(_consumer_args -G "${CMAKE_GENERATOR}" "-DCMAKE_PREFIX_PATH=${_prefix}"
  "-DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}" "-DCMAKE_C_COMPILER=${CMAKE_C_COMPILER}"
  "-DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}"
  # The consumer builds as this build does: a sanitized build's libraries
  # need a sanitized executable (their runtime) to link against.
  "-DCMAKE_CXX_FLAGS=${CMAKE_CXX_FLAGS}" "-DCMAKE_C_FLAGS=${CMAKE_C_FLAGS}"
  "-DCMAKE_EXE_LINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}")
add_test(NAME Package.Install
  COMMAND "${CMAKE_COMMAND}" "-DBUILD=${CMAKE_BINARY_DIR}" "-DPREFIX=${_prefix}" "-DCONSUMER=${_consumer}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/Install.cmake")
add_test(NAME Package.ConsumerConfigure
  COMMAND "${CMAKE_COMMAND}" -S "${CMAKE_CURRENT_SOURCE_DIR}/Consumer" -B "${_consumer}" ${_consumer_args})
add_test(NAME Package.ConsumerBuild COMMAND "${CMAKE_COMMAND}" --build "${_consumer}")
add_test(NAME Package.ConsumerRun
  COMMAND "${_consumer}/consumer" "${URBANLENS_DATA_DIR}/CityGML_v2.gml")
# A component that does not exist must fail the configuration, naming itself
# (the message comes from UrbanLensConfig.cmake, so another failure cannot
# pass for it).
add_test(NAME Package.MissingComponentFails
  COMMAND "${CMAKE_COMMAND}" -S "${CMAKE_CURRENT_SOURCE_DIR}/Consumer" -B "${_consumer}-missing" ${_consumer_args}
    -DURBANLENS_EXTRA_COMPONENT=Nonexistent)
set_tests_properties(Package.MissingComponentFails PROPERTIES
  PASS_REGULAR_EXPRESSION "UrbanLens has no component Nonexistent"
  FAIL_REGULAR_EXPRESSION "Configuring done")
# The version file: 0.1 is this version; 0.2 (SameMinorVersion) is not.
add_test(NAME Package.IncompatibleVersionFails
  COMMAND "${CMAKE_COMMAND}" -S "${CMAKE_CURRENT_SOURCE_DIR}/Consumer" -B "${_consumer}-version" ${_consumer_args}
    -DURBANLENS_REQUEST_VERSION=0.2)
set_tests_properties(Package.IncompatibleVersionFails PROPERTIES
  PASS_REGULAR_EXPRESSION "UrbanLensConfig.cmake, version: ${PROJECT_VERSION}"
  FAIL_REGULAR_EXPRESSION "Configuring done"
  FIXTURES_REQUIRED UrbanLensInstalled)
# The installed command: bin/urbanlens (the launcher, on Linux) starts the
# installed program, which finds the installed libraries.
add_test(NAME Package.InstalledCommandRuns COMMAND "${_prefix}/${CMAKE_INSTALL_BINDIR}/urbanlens" --version)
set_tests_properties(Package.InstalledCommandRuns PROPERTIES
  PASS_REGULAR_EXPRESSION "^urbanlens ${PROJECT_VERSION}\nmemory: huge pages for large allocations: "
  FIXTURES_REQUIRED UrbanLensInstalled)
# README.md's C++ example and its CMakeLists.txt, taken from README.md when
# the test runs and built as they stand there against the install tree; the
# run writes the panorama's .vti (it renders: an X server).
set(_readme "${CMAKE_BINARY_DIR}/Testing/Temporary/readme-snippet")
add_test(NAME Package.ReadmeSnippetExtract
  COMMAND "${CMAKE_COMMAND}" "-DREADME=${CMAKE_SOURCE_DIR}/README.md" "-DOUT=${_readme}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/ReadmeSnippet.cmake")
add_test(NAME Package.ReadmeSnippetConfigure
  COMMAND "${CMAKE_COMMAND}" -S "${_readme}" -B "${_readme}/build" ${_consumer_args})
add_test(NAME Package.ReadmeSnippetBuild COMMAND "${CMAKE_COMMAND}" --build "${_readme}/build")
add_test(NAME Package.ReadmeSnippetRun
  COMMAND sh -c "rm -f panorama.vti && \"$0\" \"$1\" && grep -q '<VTKFile type=\"ImageData\"' panorama.vti"
    "${_readme}/build/panorama" "${URBANLENS_DATA_DIR}/CityGML_v2.gml")
set_tests_properties(Package.ReadmeSnippetRun PROPERTIES WORKING_DIRECTORY "${_readme}")
set_tests_properties(Package.ReadmeSnippetExtract PROPERTIES
  FIXTURES_REQUIRED UrbanLensInstalled FIXTURES_SETUP UrbanLensReadmeExtracted)
set_tests_properties(Package.ReadmeSnippetConfigure PROPERTIES
  FIXTURES_REQUIRED "UrbanLensInstalled;UrbanLensReadmeExtracted" FIXTURES_SETUP UrbanLensReadmeConfigured)
set_tests_properties(Package.ReadmeSnippetBuild PROPERTIES
  FIXTURES_REQUIRED "UrbanLensInstalled;UrbanLensReadmeConfigured" FIXTURES_SETUP UrbanLensReadmeBuilt)
set_tests_properties(Package.ReadmeSnippetRun PROPERTIES
  FIXTURES_REQUIRED "UrbanLensInstalled;UrbanLensReadmeBuilt")
set(_package_tests Package.Install Package.ConsumerConfigure Package.ConsumerBuild Package.ConsumerRun
  Package.MissingComponentFails Package.IncompatibleVersionFails Package.InstalledCommandRuns
  Package.ReadmeSnippetExtract Package.ReadmeSnippetConfigure Package.ReadmeSnippetBuild
  Package.ReadmeSnippetRun)
# The Python package from the install tree: importable, and loading the
# installed libraries (its relative runpath), not the build tree's.
if (_urbanlens_wrap_python)
  add_test(NAME Package.PythonFromInstall
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Consumer/import_installed.py"
      "${_prefix}" "${URBANLENS_DATA_DIR}/CityGML_v2.gml")
  set_tests_properties(Package.PythonFromInstall PROPERTIES
    ENVIRONMENT "PYTHONPATH=${_prefix}/${URBANLENS_PYTHON_DESTINATION}"
    FIXTURES_REQUIRED UrbanLensInstalled)
  list(APPEND _package_tests Package.PythonFromInstall)
endif ()
set_tests_properties(Package.Install PROPERTIES FIXTURES_SETUP UrbanLensInstalled)
set_tests_properties(Package.ConsumerConfigure Package.MissingComponentFails PROPERTIES
  FIXTURES_REQUIRED UrbanLensInstalled)
set_tests_properties(Package.ConsumerConfigure PROPERTIES FIXTURES_SETUP UrbanLensConsumerConfigured)
set_tests_properties(Package.ConsumerBuild PROPERTIES
  FIXTURES_REQUIRED "UrbanLensInstalled;UrbanLensConsumerConfigured" FIXTURES_SETUP UrbanLensConsumerBuilt)
set_tests_properties(Package.ConsumerRun PROPERTIES
  FIXTURES_REQUIRED "UrbanLensInstalled;UrbanLensConsumerBuilt")
set_tests_properties(${_package_tests} PROPERTIES TIMEOUT 300)
urbanlens_test_labels(${_package_tests})
urbanlens_test_labels(Package.ReadmeSnippetRun RENDERING)
