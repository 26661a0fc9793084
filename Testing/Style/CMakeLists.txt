# SPDX-License-Identifier: BSD-3-Clause
# The tree as a whole: every source file carries the licence line, and the
# C++ is as .clang-format writes it (the formatter is in the install list).
add_test(NAME Style.LicenceHeaders
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DCHECK=licence
          -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckSources.cmake)
find_program(URBANLENS_CLANG_FORMAT NAMES clang-format-14 clang-format)
if(URBANLENS_CLANG_FORMAT)
  add_test(NAME Style.ClangFormat
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DCHECK=format
            -DCLANG_FORMAT=${URBANLENS_CLANG_FORMAT}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckSources.cmake)
endif()
set_tests_properties(Style.LicenceHeaders PROPERTIES LABELS "style")
if(TEST Style.ClangFormat)
  set_tests_properties(Style.ClangFormat PROPERTIES LABELS "style")
endif()
