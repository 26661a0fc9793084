# SPDX-License-Identifier: BSD-3-Clause
# The G-buffer writer (IO) is a real source of the messages collected.
urbanlens_add_test(TestUrbanLensMessages LIBRARIES UrbanLens::Core UrbanLens::IO)
urbanlens_add_test(TestUrbanLensHugePages LIBRARIES UrbanLens::Core)
urbanlens_add_test(TestUrbanLensFileSet LIBRARIES UrbanLens::Core)
urbanlens_add_test(TestUrbanLensOutputWindow LIBRARIES UrbanLens::Core)
