# SPDX-License-Identifier: BSD-3-Clause
# The tree as a whole: every source file carries the licence line.
add_test(NAME Style.LicenceHeaders
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DCHECK=licence
          -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckSources.cmake)
set_tests_properties(Style.LicenceHeaders PROPERTIES LABELS "style")
