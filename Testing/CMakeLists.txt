# SPDX-License-Identifier: BSD-3-Clause
# Tests of the command-line program as a user runs it.
add_subdirectory(Cxx)

# Data generators for measurements (MakeCity).
add_subdirectory(Tools)

# The source tree itself (Style.*).
add_subdirectory(Style)


# The installed package as another project sees it (Package.*).
add_subdirectory(Package)
