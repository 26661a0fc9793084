# SPDX-License-Identifier: BSD-3-Clause
# Test registration with the labels every test carries, set in one place:
#   urbanlens_add_test(<target> [SOURCES <file>...] [LIBRARIES <target>...] [NO_MAIN]
#     [BASELINE <dir>] [DEFINITIONS <name=value>...] [INCLUDES <dir>...] [DEPENDS <target>...]
#     [RENDERING | RENDERING_TESTS <gtest filter>] [TIMEOUT <s>] [WINDOWS])
#   urbanlens_gtest(<target> [RENDERING | RENDERING_TESTS <gtest filter>] [TIMEOUT <s>] [WINDOWS])
#   urbanlens_test_labels(<test>... [RENDERING])
# urbanlens_add_test builds a GoogleTest executable (SOURCES, default
# <target>.cxx; linked to LIBRARIES and gtest_main, or gtest alone with
# NO_MAIN where the test has its own main) with what every test may look
# for: URBANLENS_DATA_DIR (Data/), URBANLENS_TEST_DATA_DIR (Testing/Data/),
# URBANLENS_TEMP_DIR (the build's Testing/Temporary), Testing/Include on its
# include path, URBANLENS_BASELINE_DIR when BASELINE names the regression
# images; DEPENDS are built first (the programs a test runs); then it
# registers the tests with urbanlens_gtest.
# Every test gets the label of the part of the tree it is registered in (IO,
# Facades, Rendering, Thematic, Interaction, CityView from Modules/<name>/,
# App from Apps/Desktop, CLI from Testing/Cxx, Package from
# Testing/Package, Python from Wrapping/Python), as a directory label;
# RENDERING adds `rendering` for tests that need an X server and OpenGL
# (`ctest -LE rendering` runs the rest without a display); RENDERING_TESTS
# adds it only to the tests that match the filter (the CLI executables hold
# both kinds). WINDOWS: the tests show Qt windows and send them keys; they
# hold the resource lock `x_keyboard_focus`, so no two of them run at once:
# the suite shares one X server without a window manager, where the window
# activated last takes the keyboard focus, and a key sent to the other's
# window then reaches no shortcut.
#
# Why directory labels: gtest_discover_tests passes its PROPERTIES through a
# script that splits every list, so `LABELS "a;b"` became LABELS a and a
# property named b (the city tests had lost their `rendering` label that way).
# A test therefore gets at most one label through it.

function (_urbanlens_label_directory)
  file(RELATIVE_PATH _rel "${CMAKE_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}")
  if (_rel MATCHES "^Modules/([^/]+)")
    set(_label "${CMAKE_MATCH_1}")
  elseif (_rel MATCHES "^Apps/Desktop")
    set(_label App)
  elseif (_rel MATCHES "^Wrapping/Python")
    set(_label Python)
  elseif (_rel MATCHES "^Testing/Cxx")
    set(_label CLI)
  elseif (_rel MATCHES "^Testing/Package")
    set(_label Package)
  else ()
    message(FATAL_ERROR "No test label for tests registered in ${_rel}")
  endif ()
  get_property(_labels DIRECTORY PROPERTY LABELS)
  if (NOT _label IN_LIST _labels)
    set_property(DIRECTORY APPEND PROPERTY LABELS "${_label}")
  endif ()
endfunction ()

function (_urbanlens_discover target rendering timeout windows)
  set(_properties)
  if (rendering)
    list(APPEND _properties LABELS rendering)
  endif ()
  if (windows)
    list(APPEND _properties RESOURCE_LOCK x_keyboard_focus)
  endif ()
  if (timeout)
    list(APPEND _properties TIMEOUT "${timeout}")
  endif ()
  if (_properties)
    list(PREPEND _properties PROPERTIES)
  endif ()
  gtest_discover_tests("${target}" DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES ${ARGN} ${_properties})
endfunction ()

function (urbanlens_gtest target)
  cmake_parse_arguments(PARSE_ARGV 1 _ul "RENDERING;WINDOWS" "TIMEOUT;RENDERING_TESTS" "")
  _urbanlens_label_directory()
  if (_ul_RENDERING_TESTS)
    _urbanlens_discover("${target}" ON "${_ul_TIMEOUT}" "${_ul_WINDOWS}" TEST_FILTER "${_ul_RENDERING_TESTS}")
    _urbanlens_discover("${target}" OFF "${_ul_TIMEOUT}" "${_ul_WINDOWS}" TEST_FILTER "-${_ul_RENDERING_TESTS}")
  else ()
    _urbanlens_discover("${target}" "${_ul_RENDERING}" "${_ul_TIMEOUT}" "${_ul_WINDOWS}")
  endif ()
endfunction ()

function (urbanlens_test_labels)
  cmake_parse_arguments(PARSE_ARGV 0 _ul "RENDERING" "" "")
  _urbanlens_label_directory()
  if (_ul_RENDERING)
    set_tests_properties(${_ul_UNPARSED_ARGUMENTS} PROPERTIES LABELS rendering)
  endif ()
endfunction ()

function (urbanlens_add_test target)
  cmake_parse_arguments(PARSE_ARGV 1 _ul "RENDERING;WINDOWS;NO_MAIN" "TIMEOUT;RENDERING_TESTS;BASELINE"
    "SOURCES;LIBRARIES;DEFINITIONS;INCLUDES;DEPENDS")
  if (_ul_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "urbanlens_add_test(${target}): unknown arguments ${_ul_UNPARSED_ARGUMENTS}")
  endif ()
  if (NOT _ul_SOURCES)
    set(_ul_SOURCES "${target}.cxx")
  endif ()
  add_executable("${target}" ${_ul_SOURCES})
  if (_ul_NO_MAIN)
    set(_gtest GTest::gtest)
  else ()
    set(_gtest GTest::gtest_main)
  endif ()
  target_link_libraries("${target}" PRIVATE ${_ul_LIBRARIES} ${_gtest})
  target_compile_definitions("${target}" PRIVATE
    URBANLENS_DATA_DIR="${URBANLENS_DATA_DIR}"
    URBANLENS_TEST_DATA_DIR="${URBANLENS_TEST_DATA_DIR}"
    URBANLENS_TEMP_DIR="${CMAKE_BINARY_DIR}/Testing/Temporary"
    ${_ul_DEFINITIONS})
  if (_ul_BASELINE)
    target_compile_definitions("${target}" PRIVATE URBANLENS_BASELINE_DIR="${_ul_BASELINE}")
  endif ()
  target_include_directories("${target}" PRIVATE "${CMAKE_SOURCE_DIR}/Testing/Include" ${_ul_INCLUDES})
  if (_ul_DEPENDS)
    add_dependencies("${target}" ${_ul_DEPENDS})
  endif ()
  set(_flags)
  foreach (_flag IN ITEMS RENDERING WINDOWS)
    if (_ul_${_flag})
      list(APPEND _flags ${_flag})
    endif ()
  endforeach ()
  if (_ul_TIMEOUT)
    list(APPEND _flags TIMEOUT "${_ul_TIMEOUT}")
  endif ()
  if (_ul_RENDERING_TESTS)
    list(APPEND _flags RENDERING_TESTS "${_ul_RENDERING_TESTS}")
  endif ()
  urbanlens_gtest("${target}" ${_flags})
endfunction ()
