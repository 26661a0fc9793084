# SPDX-License-Identifier: BSD-3-Clause
# Test registration with the labels every test carries, set in one place:
#   urbanlens_gtest(<target> [RENDERING | RENDERING_TESTS <gtest filter>] [TIMEOUT <s>] [WINDOWS])
#   urbanlens_test_labels(<test>... [RENDERING])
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
