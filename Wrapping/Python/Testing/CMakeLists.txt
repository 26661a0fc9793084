# SPDX-License-Identifier: BSD-3-Clause
# Python tests run the interpreter VTK was built for (Debian: /usr/bin/python3)
# on the package in the build tree. They need numpy for vtk.util.numpy_support:
# without it they are not registered (and CMake says so), never passed.
execute_process(
  COMMAND "${Python3_EXECUTABLE}" -c "import numpy"
  RESULT_VARIABLE _numpy_missing OUTPUT_QUIET ERROR_QUIET)
if (_numpy_missing)
  message(WARNING "numpy is missing for ${Python3_EXECUTABLE} (python3-numpy): "
    "the Python tests are not registered")
  return ()
endif ()

set(_python_env "PYTHONPATH=${URBANLENS_PYTHON_BUILD_DIR}")

add_test(NAME Python.Pipeline
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestUrbanLensPython.py" "${URBANLENS_DATA_DIR}")
set_tests_properties(Python.Pipeline PROPERTIES
  ENVIRONMENT "${_python_env}" TIMEOUT 300)

# The documentation's example, run as a reader would run it, so that it
# cannot silently stop working.
add_test(NAME Python.DocumentationExample
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/Documentation/python/panorama.py"
    "${URBANLENS_DATA_DIR}/Building_LOD2-EPSG25832.gml" "${CMAKE_BINARY_DIR}/Testing/Temporary/python-example")
set_tests_properties(Python.DocumentationExample PROPERTIES
  ENVIRONMENT "${_python_env}" TIMEOUT 300)
urbanlens_test_labels(Python.Pipeline Python.DocumentationExample RENDERING)
