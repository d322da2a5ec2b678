#include "calib_test_util.h"
#include "stereo_calibration.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

namespace chromocap::calib {
namespace {

// Two webcams 150 mm apart, the second turned 12 degrees toward the first's axis, both seeing
// the same board poses: stereoCalibrate must recover the relative pose.
TEST(StereoCalibration, RecoversTheSecondCamerasPoseFromTwoRenderedViews) {
  const CameraIntrinsics c1 = testing::webcam();
  CameraIntrinsics c2 = testing::webcam();
  c2.fx = 640.0;
  c2.fy = 636.0;
  c2.distortion = {-0.1, 0.03, 0.0, 0.0, 0.0};
  const Mat3d r = Eigen::AngleAxisd(-0.21, Vec3d::UnitY()).toRotationMatrix();
  const Vec3d t(-150.0, 4.0, 12.0);
  BoardSpec board;
  board.squaresX = 10;
  board.squaresY = 7;
  board.squareMm = 28.0;
  std::vector<DeskPlane> poses1 = testing::boardPoses(board, 8, 600.0);
  std::vector<DeskPlane> poses2;
  for (DeskPlane p : poses1) {
    p.translation += Vec3d(70.0, 0.0, 0.0);  // keep the board between the cameras
    poses2.push_back({r * p.rotation, r * p.translation + t});
  }
  for (std::size_t i = 0; i < poses1.size(); ++i) poses1[i].translation += Vec3d(70.0, 0.0, 0.0);
  const std::vector<NamedImage> first = testing::renderViews(c1, board, poses1);
  const std::vector<NamedImage> second = testing::renderViews(c2, board, poses2);
  Result<StereoCamera> stereo = calibrateStereo(first, second, board, c1, c2);
  ASSERT_TRUE(stereo) << stereo.message();
  EXPECT_LT((stereo->translation - t).norm(), 0.01 * t.norm()) << stereo->translation.transpose();
  const double angle = Eigen::AngleAxisd(stereo->rotation * r.transpose()).angle();
  EXPECT_LT(angle, 0.2 * M_PI / 180);
  EXPECT_LT(stereo->rmsError, 0.5);
  std::printf("stereo: t (%.2f %.2f %.2f) truth (%.1f %.1f %.1f), rotation error %.4f deg, rms %.3f px\n",
              stereo->translation.x(), stereo->translation.y(), stereo->translation.z(), t.x(), t.y(), t.z(),
              angle * 180 / M_PI, stereo->rmsError);
}

TEST(StereoCalibration, RefusesUnpairedImages) {
  const CameraIntrinsics c = testing::webcam();
  BoardSpec board;
  std::vector<NamedImage> one = testing::renderViews(c, board, testing::boardPoses(board, 3));
  std::vector<NamedImage> two(one.begin(), one.begin() + 2);
  Result<StereoCamera> s = calibrateStereo(one, two, board, c, c);
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("3 images from camera 1 but 2 from camera 2"), std::string::npos);
}

}  // namespace
}  // namespace chromocap::calib
