#include "calib_test_util.h"
#include "desk_plane.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace chromocap::calib {
namespace {

// The desk seen from a webcam on a small tripod (§6.1.1): 45 degrees down, 550 mm away.
DeskPlane deskTruth() {
  DeskPlane d = targetPose(Vec2d(150, 100), 550.0, -0.8, 0.1, 0.05);
  return d;
}

void expectSameDesk(const DeskPlane& truth, const DeskPlane& got, double mm) {
  EXPECT_LT(std::acos(std::clamp(truth.normal().dot(got.normal()), -1.0, 1.0)), 0.5 * M_PI / 180);
  EXPECT_LT((truth.translation - got.translation).norm(), mm) << got.translation.transpose();
}

TEST(DeskPlane, FromFourPrintedMarkers) {
  const CameraIntrinsics camera = testing::webcam();
  const MarkerLayout layout;
  const MarkerPattern pattern(layout);
  const DeskPlane truth = deskTruth();
  const cv::Mat image = PlanarRenderer(camera, 3).render(truth, [&](double x, double y) {
    const float a = pattern.albedo(x, y);
    return a >= 0 ? a : 0.55f;  // a wooden desk around the markers
  });
  Result<DeskPlane> desk = deskFromMarkers(image, camera, layout);
  ASSERT_TRUE(desk) << desk.message();
  expectSameDesk(truth, *desk, 3.0);
  // A point 10 mm above the true desk is 10 mm above the found one.
  const Vec3d above = truth.rotation * Vec3d(120, 80, 10) + truth.translation;
  EXPECT_NEAR(desk->height(above), 10.0, 1.0);
}

TEST(DeskPlane, NamesTheMarkersItCannotSee) {
  const CameraIntrinsics camera = testing::webcam();
  MarkerLayout layout;
  const MarkerPattern pattern(layout);
  layout.centres[2] = Vec2d(5000, 5000);  // the renderer draws #2 where the camera cannot see it
  const MarkerPattern moved(layout);
  const cv::Mat image = PlanarRenderer(camera, 2).render(deskTruth(), [&](double x, double y) {
    const float a = moved.albedo(x, y);
    return a >= 0 ? a : 0.55f;
  });
  Result<DeskPlane> desk = deskFromMarkers(image, camera, MarkerLayout{});
  ASSERT_FALSE(desk);
  EXPECT_EQ(desk.message(), "desk: ArUco marker(s) 2 (DICT_4X4_50) not found");
}

TEST(DeskPlane, FromFourClickedCornersOfLetterPaper) {
  const CameraIntrinsics camera = testing::webcam();
  const DeskPlane truth = deskTruth();
  std::vector<Vec2d> pixels;
  const std::array<Vec2d, 4> corners = letterPaperCorners();
  const std::array<Vec2d, 4> clickError{Vec2d(0.4, -0.3), Vec2d(-0.5, 0.2), Vec2d(0.3, 0.5), Vec2d(-0.2, -0.4)};
  for (std::size_t i = 0; i < 4; ++i) {
    pixels.push_back(camera.project(truth.rotation * Vec3d(corners[i].x(), corners[i].y(), 0) + truth.translation) +
                     clickError[i]);
  }
  Result<DeskPlane> desk = deskFromPoints(camera, pixels, corners);
  ASSERT_TRUE(desk) << desk.message();
  EXPECT_LT(std::acos(std::clamp(truth.normal().dot(desk->normal()), -1.0, 1.0)), 2.0 * M_PI / 180);
  EXPECT_LT((truth.translation - desk->translation).norm(), 10.0);
  const std::array<Vec2d, 4> line{Vec2d(0, 0), Vec2d(1, 0), Vec2d(2, 0), Vec2d(3, 0)};
  Result<DeskPlane> collinear = deskFromPoints(camera, pixels, line);
  ASSERT_FALSE(collinear);
  EXPECT_EQ(collinear.message(), "desk: the desk points are collinear");
  Result<DeskPlane> three = deskFromPoints(camera, std::span(pixels).first(3), std::span(corners).first(3));
  EXPECT_FALSE(three);
}

}  // namespace
}  // namespace chromocap::calib
