# SPDX-License-Identifier: BSD-3-Clause
urbanlens_add_test(TestFacadeExtractor LIBRARIES UrbanLens::Facades UrbanLens::IO)
urbanlens_add_test(TestMCOPCameraTable LIBRARIES UrbanLens::Facades UrbanLens::IO)
urbanlens_add_test(TestMCOPCameraRig LIBRARIES UrbanLens::Facades UrbanLens::IO)
# One wall ring grown to 200 000 points (issue 26).
urbanlens_add_test(TestLargeRings LIBRARIES UrbanLens::Facades UrbanLens::IO)
