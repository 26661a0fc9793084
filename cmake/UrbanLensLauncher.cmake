# SPDX-License-Identifier: BSD-3-Clause
# urbanlens_add_launcher(<name> <program target>)
#
# On Linux the program target is built and installed as
# libexec/urbanlens/<name> and <name> in bin is the launcher of
# Apps/Launcher/Launcher.cxx, which starts it with glibc advising huge pages
# for big malloc blocks (why: see that file). Elsewhere the program itself
# is <name> in bin. Both trees (build and install) have the same layout, so
# the launcher finds the program by one relative path.
function(urbanlens_add_launcher name program)
  set_target_properties(${program} PROPERTIES OUTPUT_NAME ${name})
  if (NOT CMAKE_SYSTEM_NAME STREQUAL "Linux")
    install(TARGETS ${program} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
    add_executable(${name} ALIAS ${program})
    return()
  endif ()
  if (IS_ABSOLUTE "${CMAKE_INSTALL_BINDIR}" OR IS_ABSOLUTE "${CMAKE_INSTALL_LIBEXECDIR}")
    message(FATAL_ERROR "urbanlens_add_launcher: CMAKE_INSTALL_BINDIR and CMAKE_INSTALL_LIBEXECDIR must be relative")
  endif ()
  set(_dir "${CMAKE_INSTALL_LIBEXECDIR}/urbanlens")
  file(RELATIVE_PATH _relative "/${CMAKE_INSTALL_BINDIR}" "/${_dir}/${name}")
  file(RELATIVE_PATH _libraries "/${_dir}" "/${CMAKE_INSTALL_LIBDIR}")
  set_target_properties(${program} PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${_dir}"
    INSTALL_RPATH "$ORIGIN/${_libraries}")
  add_executable(${name} "${CMAKE_SOURCE_DIR}/Apps/Launcher/Launcher.cxx")
  target_compile_definitions(${name} PRIVATE
    URBANLENS_PROGRAM="${_relative}" URBANLENS_LAUNCHER_NAME="${name}")
  add_dependencies(${name} ${program})
  install(TARGETS ${program} RUNTIME DESTINATION "${_dir}")
  install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()
