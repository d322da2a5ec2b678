#include "chromocap/camera.h"

#include <gtest/gtest.h>

namespace chromocap {
namespace {

TEST(CameraIntrinsics, ProjectsTheOpticalAxisToThePrincipalPoint) {
  CameraIntrinsics c;
  const Vec2d p = c.project(Vec3d(0, 0, 500));
  EXPECT_DOUBLE_EQ(p.x(), c.cx);
  EXPECT_DOUBLE_EQ(p.y(), c.cy);
}

TEST(CameraIntrinsics, UnprojectInvertsProjectWithDistortion) {
  CameraIntrinsics c;
  c.distortion = {-0.21, 0.09, 0.001, -0.0015, -0.01};
  for (double x : {-150.0, -20.0, 0.0, 90.0, 160.0}) {
    for (double y : {-110.0, 0.0, 70.0, 120.0}) {
      const Vec3d point(x, y, 400.0);
      const Vec3d ray = c.unproject(c.project(point));
      EXPECT_NEAR((ray - point.normalized()).norm(), 0.0, 1e-7) << x << "," << y;
    }
  }
}

TEST(CameraIntrinsics, ScaledIntrinsicsProjectToScaledPixels) {
  CameraIntrinsics c;
  const CameraIntrinsics half = c.scaled(320, 240);
  const Vec3d point(37.0, -12.0, 350.0);
  const Vec2d full = c.project(point), small = half.project(point);
  EXPECT_NEAR((full.x() + 0.5) / 2.0 - 0.5, small.x(), 1e-9);
  EXPECT_NEAR((full.y() + 0.5) / 2.0 - 0.5, small.y(), 1e-9);
}

}  // namespace
}  // namespace chromocap
