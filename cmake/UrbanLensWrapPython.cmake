# SPDX-License-Identifier: BSD-3-Clause
# Decides whether the Python wrapping is built (_urbanlens_wrap_python).
# AUTO: when the VTK found was built with Python wrapping (Debian's
# libvtk9-dev with python3-vtk9) and its Python development files are
# present; ON: the same, but missing pieces are an error.
set(_urbanlens_wrap_python OFF)
if (URBANLENS_WRAP_PYTHON)
  set(_urbanlens_python_reason "")
  if (NOT VTK_WRAP_PYTHON OR NOT TARGET VTK::WrapPython)
    set(_urbanlens_python_reason "this VTK has no Python wrapping")
  else ()
    # The interpreter VTK was built against lives in VTK's prefix; without the
    # hint an interpreter earlier on PATH (pyenv, a venv) of the same version
    # could be taken, and its headers and site-packages are not VTK's.
    if (NOT DEFINED Python3_ROOT_DIR AND DEFINED VTK_PREFIX_PATH)
      set(Python3_ROOT_DIR "${VTK_PREFIX_PATH}")
    endif ()
    find_package(VTK QUIET COMPONENTS Python WrappingPythonCore)
    if (NOT VTK_Python_FOUND OR NOT VTK_WrappingPythonCore_FOUND)
      set(_urbanlens_python_reason "VTK's Python component was not found (python3-dev?)")
    endif ()
  endif ()
  if (_urbanlens_python_reason STREQUAL "")
    set(_urbanlens_wrap_python ON)
    message(STATUS "UrbanLens: Python wrapping on (${Python3_EXECUTABLE})")
  elseif (URBANLENS_WRAP_PYTHON STREQUAL "AUTO")
    message(STATUS "UrbanLens: no Python wrapping: ${_urbanlens_python_reason}")
  else ()
    message(FATAL_ERROR "URBANLENS_WRAP_PYTHON=${URBANLENS_WRAP_PYTHON}: ${_urbanlens_python_reason}")
  endif ()
endif ()
