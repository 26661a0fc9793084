# SPDX-License-Identifier: BSD-3-Clause
# Binary packages of an install: `cpack -G TGZ` or `cpack -G DEB` in the
# build tree (both configured; `cpack` alone makes both).
install(FILES LICENSE CHANGELOG.md README.md DESTINATION "${CMAKE_INSTALL_DOCDIR}")

set(CPACK_PACKAGE_NAME "urbanlens")
set(CPACK_PACKAGE_VENDOR "the UrbanLens developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "CityGML building models in VTK: multi-perspective façade panoramas, thematic data, a city view")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_RESOURCE_FILE_LICENSE "${CMAKE_CURRENT_SOURCE_DIR}/LICENSE")
set(CPACK_RESOURCE_FILE_README "${CMAKE_CURRENT_SOURCE_DIR}/README.md")
set(CPACK_GENERATOR "TGZ;DEB")
# Debian: installed under /usr, so that the Python package lands beside
# VTK's (lib/python3/dist-packages); dependencies from the binaries.
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "the UrbanLens developers")
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
if (_urbanlens_wrap_python)
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3-vtk9")
endif ()
set(CPACK_SOURCE_IGNORE_FILES "/build[^/]*/" "/\\\\.git/")
include(CPack)
