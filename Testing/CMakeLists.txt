# Tests of the command-line program as a user runs it.
add_subdirectory(Cxx)


# The installed package as another project sees it (Package.*).
add_subdirectory(Package)
