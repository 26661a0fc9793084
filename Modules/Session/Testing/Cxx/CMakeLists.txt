# SPDX-License-Identifier: BSD-3-Clause
# Files only: no display.
urbanlens_add_test(TestCitySession LIBRARIES UrbanLens::Session UrbanLens::Facades UrbanLens::IO)
