# SPDX-License-Identifier: BSD-3-Clause
# Python wrapping of every UrbanLens module: `import urbanlens`.
# The package goes where VTK's own Python package lives (Debian:
# lib/python3/dist-packages, beside vtkmodules), so that an install into the
# same prefix as VTK is importable without PYTHONPATH.
if (DEFINED VTK_PYTHONPATH)
  set(URBANLENS_PYTHON_DESTINATION "${VTK_PYTHONPATH}")
else ()
  vtk_module_python_default_destination(URBANLENS_PYTHON_DESTINATION)
endif ()

vtk_module_wrap_python(
  MODULES             ${_urbanlens_modules}
  WRAPPED_MODULES     _urbanlens_python_modules
  PYTHON_PACKAGE      "urbanlens"
  # The interpreter's tag in the file name (as Debian's vtkmodules have it).
  SOABI               "${Python3_SOABI}"
  MODULE_DESTINATION  "${URBANLENS_PYTHON_DESTINATION}"
  # The extension modules find the UrbanLens libraries relative to
  # themselves ($ORIGIN/../../..): the install tree stays relocatable.
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/UrbanLens"
  INSTALL_HEADERS     ON
  COMPONENT           python)

# __init__.py names each wrapped module once; it is generated from the list
# the wrapping reports so that a module added to Modules/ cannot be forgotten.
set(URBANLENS_PYTHON_IMPORTS "")
foreach (_module IN LISTS _urbanlens_python_modules)
  vtk_module_get_property("${_module}" PROPERTY "INTERFACE_vtk_module_library_name" VARIABLE _library)
  string(REPLACE "UrbanLens::" "" _short "${_module}")
  string(APPEND URBANLENS_PYTHON_IMPORTS "_load(\"${_short}\", \"${_library}\")\n")
endforeach ()
set(_package_dir "${CMAKE_BINARY_DIR}/${URBANLENS_PYTHON_DESTINATION}/urbanlens")
configure_file(urbanlens/__init__.py.in "${_package_dir}/__init__.py" @ONLY)
install(FILES "${_package_dir}/__init__.py"
  DESTINATION "${URBANLENS_PYTHON_DESTINATION}/urbanlens"
  COMPONENT python)

# Where tests find the package, in the build tree and below an install prefix.
set(URBANLENS_PYTHON_BUILD_DIR "${CMAKE_BINARY_DIR}/${URBANLENS_PYTHON_DESTINATION}")
set(URBANLENS_PYTHON_DESTINATION "${URBANLENS_PYTHON_DESTINATION}" PARENT_SCOPE)

if (URBANLENS_BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
