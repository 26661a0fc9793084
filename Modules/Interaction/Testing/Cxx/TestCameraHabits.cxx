// SPDX-License-Identifier: BSD-3-Clause
// vtkCameraHabits::ZoomTowards: the point under the cursor keeps its place
// on the screen (its normalized device coordinates by the camera's own
// projection matrix) and comes nearer by the factor.
#include "vtkCameraHabits.h"

#include "vtkCamera.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"

#include <gtest/gtest.h>

namespace
{
void Ndc(vtkCamera* camera, const double p[3], double ndc[2])
{
  vtkMatrix4x4* m = camera->GetCompositeProjectionTransformMatrix(4.0 / 3.0, -1, 1);
  const double in[4] = { p[0], p[1], p[2], 1.0 };
  double out[4];
  m->MultiplyPoint(in, out);
  ndc[0] = out[0] / out[3];
  ndc[1] = out[1] / out[3];
}
}

TEST(CameraHabits, ZoomTowardsKeepsTheTargetOnScreenAndComesNearer)
{
  for (bool parallel : { false, true })
  {
    vtkNew<vtkCamera> camera;
    camera->SetPosition(-120, -300, 180);
    camera->SetFocalPoint(10, 20, 5);
    camera->SetViewUp(0, 0, 1);
    camera->SetParallelProjection(parallel);
    camera->SetParallelScale(80);
    // Off the view's centre, as under a cursor near the corner.
    const double target[3] = { 60, -15, 22 };
    double before[2], after[2];
    Ndc(camera, target, before);
    ASSERT_GT(std::abs(before[0]) + std::abs(before[1]), 0.2) << "the target is at the centre";
    double eye[3];
    camera->GetPosition(eye);
    const double distance = std::sqrt(vtkMath::Distance2BetweenPoints(eye, target));
    const double scale = camera->GetParallelScale();
    vtkCameraHabits::ZoomTowards(camera, target, 1.25);
    Ndc(camera, target, after);
    EXPECT_NEAR(after[0], before[0], 1e-9) << (parallel ? "parallel" : "perspective");
    EXPECT_NEAR(after[1], before[1], 1e-9) << (parallel ? "parallel" : "perspective");
    if (parallel)
      EXPECT_NEAR(camera->GetParallelScale(), scale / 1.25, 1e-9);
    else
    {
      camera->GetPosition(eye);
      EXPECT_NEAR(std::sqrt(vtkMath::Distance2BetweenPoints(eye, target)), distance / 1.25, 1e-9);
    }
    // Out again: back where it was.
    vtkCameraHabits::ZoomTowards(camera, target, 1.0 / 1.25);
    Ndc(camera, target, after);
    EXPECT_NEAR(after[0], before[0], 1e-9);
    // Nonsense factors do nothing.
    camera->GetPosition(eye);
    vtkCameraHabits::ZoomTowards(camera, target, 0.0);
    vtkCameraHabits::ZoomTowards(camera, target, -2.0);
    double again[3];
    camera->GetPosition(again);
    EXPECT_EQ(again[0], eye[0]);
  }
}
