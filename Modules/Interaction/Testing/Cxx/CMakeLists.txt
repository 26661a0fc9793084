# SPDX-License-Identifier: BSD-3-Clause
urbanlens_add_test(TestPanoramaNavigation RENDERING
  LIBRARIES UrbanLens::Interaction UrbanLens::Rendering UrbanLens::Facades UrbanLens::IO VTK::RenderingCore)
# Geometry only: no display.
urbanlens_add_test(TestViewObstruction
  LIBRARIES UrbanLens::Interaction UrbanLens::Facades UrbanLens::IO VTK::RenderingCore)
urbanlens_add_test(TestViewHistory LIBRARIES UrbanLens::Interaction)
# Geometry only: no display.
urbanlens_add_test(TestMeasurementSnap LIBRARIES UrbanLens::Interaction VTK::RenderingCore)
# The camera habits' zoom towards a point: the camera's own projection as the oracle.
urbanlens_add_test(TestCameraHabits LIBRARIES UrbanLens::Interaction VTK::RenderingCore)
