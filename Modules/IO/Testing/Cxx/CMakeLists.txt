# SPDX-License-Identifier: BSD-3-Clause
# PROJ itself is the oracle for the reader's latitude/longitude.
find_package(PROJ CONFIG REQUIRED)
find_package(GeographicLib QUIET)
urbanlens_add_test(TestCityGMLBuildingReader
  LIBRARIES UrbanLens::IO VTK::IOCityGML VTK::FiltersCore citygml::citygml PROJ::proj ${GeographicLib_LIBRARIES})
urbanlens_add_test(TestCityJSONBuildingReader LIBRARIES UrbanLens::IO PROJ::proj)
urbanlens_add_test(TestCityObjectTree LIBRARIES UrbanLens::IO)
urbanlens_add_test(TestUrbanLensPNGWriter LIBRARIES UrbanLens::IO VTK::IOImage)
# GeoJSON of the measurements, parsed back by jsoncpp.
urbanlens_add_test(TestMeasurementWriter LIBRARIES UrbanLens::IO UrbanLens::Core VTK::jsoncpp)
