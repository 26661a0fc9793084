# SPDX-License-Identifier: BSD-3-Clause
# Package.ReadmeSnippetExtract: writes README.md's C++ example (its only
# ```cpp block) as OUT/panorama.cxx and the ```cmake block after it as
# OUT/CMakeLists.txt, exactly as the README holds them, so that the
# following tests build what a reader copies and the two cannot drift.
file(READ "${README}" _readme)
foreach (_lang cpp cmake)
  string(FIND "${_readme}" "\n```${_lang}\n" _start)
  if (_start LESS 0)
    message(FATAL_ERROR "${README} has no ```${_lang} block")
  endif ()
  math(EXPR _start "${_start} + 5")
  string(LENGTH "${_lang}" _len)
  math(EXPR _start "${_start} + ${_len}")
  string(SUBSTRING "${_readme}" ${_start} -1 _rest)
  string(FIND "${_rest}" "\n```\n" _end)
  if (_end LESS 0)
    message(FATAL_ERROR "${README}: the ```${_lang} block does not end")
  endif ()
  math(EXPR _end "${_end} + 1")
  string(SUBSTRING "${_rest}" 0 ${_end} _block_${_lang})
  # The cmake block must come after the C++ it builds.
  set(_readme "${_rest}")
endforeach ()
if (NOT _block_cmake MATCHES "(^|\n)find_package\\(UrbanLens [^\n]*\\)")
  message(FATAL_ERROR "${README}: the ```cmake block has no find_package(UrbanLens ...) line")
endif ()
file(REMOVE_RECURSE "${OUT}")
file(WRITE "${OUT}/panorama.cxx" "${_block_cpp}")
file(WRITE "${OUT}/CMakeLists.txt" "${_block_cmake}")
message(STATUS "${CMAKE_MATCH_0}")
