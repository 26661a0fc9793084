# SPDX-License-Identifier: BSD-3-Clause
# Package.Install: a fresh install of the build into PREFIX, with the
# consumer's build trees removed, so that nothing left from an earlier run
# (a file since deleted, a cached UrbanLens_DIR) can make the tests pass.
file(REMOVE_RECURSE "${PREFIX}" "${CONSUMER}" "${CONSUMER}-missing" "${CONSUMER}-version")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD}" --prefix "${PREFIX}"
  RESULT_VARIABLE _result OUTPUT_QUIET)
if (_result)
  message(FATAL_ERROR "cmake --install ${BUILD} --prefix ${PREFIX}: ${_result}")
endif ()
