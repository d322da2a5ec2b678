// The stereo rig's pose transforms and its checks on a calibration profile (stereo_rig.h).
#include "chromocap/stereo_rig.h"

#include "chromocap/hand_model.h"
#include "chromocap/ik_kinematics.h"
#include "chromocap/pose_math.h"
#include "chromocap/stereo_tracker.h"

#include <gtest/gtest.h>

#include <string>

namespace chromocap {
namespace {

TEST(StereoRig, PosesAndPointsRoundTripBetweenTheCameras) {
  const StereoCamera rig = convergentStereoRig(CameraIntrinsics{}, 300.0, 700.0);
  const HandModel m = HandModel::create();
  HandPose q = HandModel::neutralPose();
  q[dof::kTx] = 40.0f;
  q[dof::kTy] = -25.0f;
  q[dof::kTz] = 650.0f;
  q[dof::finger(1, 0)] = 0.4f;
  const HandPose q2 = poseInSecondCamera(rig, q);
  const HandPose back = poseInFirstCamera(rig, q2);
  // The neutral rotation is pi about z, where rotation vectors wrap: compare in the tangent.
  EXPECT_LT(poseDifference(back, q).norm(), 1e-4);
  // Every joint of the pose seen from camera 2 is the camera-1 joint moved by X_2 = R X_1 + t.
  Joints3 j1, j2;
  m.forwardKinematics(q, j1);
  m.forwardKinematics(q2, j2);
  for (int j = 0; j < kJointCount; ++j) {
    const auto k = static_cast<std::size_t>(j);
    EXPECT_LT((pointInSecondCamera(rig, j1[k].cast<double>()) - j2[k].cast<double>()).norm(), 1e-3) << j;
  }
  EXPECT_FLOAT_EQ(q2[dof::finger(1, 0)], 0.4f);
}

TEST(StereoRig, TheConvergentRigLooksAtTheWorkspaceCentre) {
  const StereoCamera rig = convergentStereoRig(CameraIntrinsics{}, 300.0, 700.0);
  EXPECT_NEAR(secondCameraCentre(rig).x(), 300.0, 1e-9);
  EXPECT_NEAR(secondCameraCentre(rig).z(), 0.0, 1e-9);
  const Vec3d centre = pointInSecondCamera(rig, Vec3d(0, 0, 700));
  EXPECT_NEAR(centre.x(), 0.0, 1e-9);
  EXPECT_NEAR(centre.z(), std::hypot(300.0, 700.0), 1e-9);
  EXPECT_NEAR(rig.translation.norm(), 300.0, 1e-9);
}

TEST(StereoRig, AProfileWithoutSecondCameraNamesTheField) {
  CalibrationProfile p;
  const Result<StereoCamera> r = stereoRigFromProfile(p, "my.profile");
  ASSERT_FALSE(r.isOk());
  EXPECT_NE(r.message().find("my.profile: field 'stereo': missing"), std::string::npos) << r.message();
  EXPECT_NE(r.message().find("chromocap calibrate stereo"), std::string::npos) << r.message();
}

TEST(StereoRig, AZeroBaselineIsRefusedNamingTheField) {
  CalibrationProfile p;
  p.stereo = StereoCamera{};  // identity rotation, zero translation: the same camera twice
  const Result<StereoCamera> r = stereoRigFromProfile(p, "my.profile");
  ASSERT_FALSE(r.isOk());
  EXPECT_NE(r.message().find("field 'stereo': translation is 0"), std::string::npos) << r.message();
}

TEST(StereoRig, PartialStereoStatementsAreAParseErrorNamingTheField) {
  const std::string text =
      "chromocap-profile 1\n"
      "camera width 640 height 480 fx 600 fy 600 cx 319.5 cy 239.5\n"
      "distortion k1 0 k2 0 p1 0 p2 0 k3 0\n"
      "camera2 width 640 height 480 fx 600 fy 600 cx 319.5 cy 239.5\n"
      "distortion2 k1 0 k2 0 p1 0 p2 0 k3 0\n"
      "end\n";
  const Result<CalibrationProfile> r = parseProfile(text, "two.profile");
  ASSERT_FALSE(r.isOk());
  EXPECT_NE(r.message().find("field 'stereo'"), std::string::npos) << r.message();
  // With the extrinsics it parses, and the rig is the profile's.
  const Result<CalibrationProfile> full = parseProfile(
      text.substr(0, text.size() - 4) +
          "stereo rotation 1 0 0 0 1 0 0 0 1 translation -250 0 0 rms 0.3\nend\n",
      "two.profile");
  ASSERT_TRUE(full.isOk()) << full.message();
  const Result<StereoCamera> rig = stereoRigFromProfile(*full, "two.profile");
  ASSERT_TRUE(rig.isOk()) << rig.message();
  EXPECT_NEAR(rig->translation.x(), -250.0, 1e-12);
}

// The stereo tracker's wrist triangulation: the midpoint of the two rays' closest approach.
TEST(StereoRig, TheTwoWristRaysMeetAtTheWrist) {
  const StereoCamera rig = convergentStereoRig(CameraIntrinsics{}, 300.0, 700.0);
  const Vec3d wrist(35.0, -20.0, 640.0), c2 = secondCameraCentre(rig);
  // Each camera's wrist estimate: on its own ray, at the wrong depth.
  const Vec3d seen1 = wrist * 1.08, seen2 = c2 + (wrist - c2) * 0.93;
  const RayClosestPoint r = closestPointOfRays(Vec3d::Zero(), seen1, c2, seen2 - c2);
  ASSERT_TRUE(r.valid);
  EXPECT_LT((r.midpoint - wrist).norm(), 1e-9);
  EXPECT_LT(r.gapMm, 1e-9);
  // Skew rays: the midpoint of the shortest segment between them, and its length.
  const RayClosestPoint skew = closestPointOfRays(Vec3d(0, 0, 0), Vec3d(0, 0, 1), Vec3d(100, 5, 0), Vec3d(-1, 0, 1));
  ASSERT_TRUE(skew.valid);
  EXPECT_NEAR(skew.gapMm, 5.0, 1e-9);
  EXPECT_LT((skew.midpoint - Vec3d(0, 2.5, 100)).norm(), 1e-9);
  // Parallel rays and a meeting point behind a camera give no answer.
  EXPECT_FALSE(closestPointOfRays(Vec3d::Zero(), Vec3d(0, 0, 1), Vec3d(10, 0, 0), Vec3d(0, 0, 2)).valid);
  EXPECT_FALSE(closestPointOfRays(Vec3d::Zero(), Vec3d(0, 0, 1), Vec3d(100, 0, 0), Vec3d(1, 0, 1)).valid);
}

}  // namespace
}  // namespace chromocap
