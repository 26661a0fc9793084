# Tests of the command-line program as a user runs it.
add_subdirectory(Cxx)
