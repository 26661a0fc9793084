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
# The same building by its gml:id.
add_test(NAME Python.DocumentationExampleByGmlId
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/Documentation/python/panorama.py"
    "${URBANLENS_DATA_DIR}/Building_LOD2-EPSG25832.gml" "${CMAKE_BINARY_DIR}/Testing/Temporary/python-example-id"
    GML_7b1a5a6f-ddad-4c3d-a507-3eb9ee0a8e68)
set_tests_properties(Python.DocumentationExampleByGmlId PROPERTIES
  ENVIRONMENT "${_python_env}" TIMEOUT 300 PASS_REGULAR_EXPRESSION "camera 0: façade")
# What the file does not have, and a file that is no CityGML: one
# "panorama.py: error:" line naming the problem and exit status 1, never a
# traceback (a bad index used to end in AttributeError on a None output).
set(_bad_cases
  "BadIndex|Building_LOD2-EPSG25832.gml|7|building 7"
  "BadGmlId|Building_LOD2-EPSG25832.gml|NO_SUCH_BUILDING|has no building 'NO_SUCH_BUILDING'"
  "BadFile|SOURCES.md|0|SOURCES.md")
foreach (_case IN LISTS _bad_cases)
  string(REPLACE "|" ";" _case "${_case}")
  list(GET _case 0 _name)
  list(GET _case 1 _file)
  list(GET _case 2 _building)
  list(GET _case 3 _expected)
  add_test(NAME Python.DocumentationExample${_name}
    COMMAND sh -c "\"$0\" \"$1\" \"$2\" \"$3\" \"$4\" 2>\"$3.err\"; rc=$?; cat \"$3.err\"; test $rc -eq 1 && test $(wc -l < \"$3.err\") -eq 1 && grep -q -- \"^panorama.py: error: .*$5\" \"$3.err\" && ! grep -q Traceback \"$3.err\""
      "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/Documentation/python/panorama.py"
      "${URBANLENS_DATA_DIR}/${_file}" "${CMAKE_BINARY_DIR}/Testing/Temporary/python-example-${_name}"
      "${_building}" "${_expected}")
  set_tests_properties(Python.DocumentationExample${_name} PROPERTIES
    ENVIRONMENT "${_python_env}" TIMEOUT 300)
  list(APPEND _python_example_tests Python.DocumentationExample${_name})
endforeach ()
urbanlens_test_labels(Python.Pipeline Python.DocumentationExample Python.DocumentationExampleByGmlId
  ${_python_example_tests} RENDERING)
