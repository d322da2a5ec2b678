#include "calib_test_util.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <cmath>

namespace chromocap::calib {
namespace {

using testing::boardPoses;
using testing::renderViews;
using testing::webcam;

void expectIntrinsicsClose(const CameraIntrinsics& truth, const CameraCalibration& cal, double seenRadius) {
  const CameraIntrinsics& c = cal.camera;
  EXPECT_EQ(c.width, truth.width);
  EXPECT_EQ(c.height, truth.height);
  // The brief's bar: focal length within 0.5 %.
  EXPECT_LT(std::abs(c.fx / truth.fx - 1.0), 0.005) << "fx " << c.fx;
  EXPECT_LT(std::abs(c.fy / truth.fy - 1.0), 0.005) << "fy " << c.fy;
  EXPECT_LT(std::abs(c.cx - truth.cx), 3.0) << "cx " << c.cx;
  EXPECT_LT(std::abs(c.cy - truth.cy), 3.0) << "cy " << c.cy;
  EXPECT_LT(cal.rmsError, 0.5);
  // The distortion as a whole, where the views saw the board (out to `seenRadius` of the focal
  // length; beyond, k1..k3 extrapolate): points land where the truth puts them, measured from
  // where each camera puts the optical axis (the principal point is checked above, to 3 px).
  for (double a = 0; a < 2 * M_PI; a += M_PI / 8) {
    const Vec3d ray(seenRadius * std::cos(a), seenRadius * std::sin(a), 1.0);
    const Vec3d axis(0, 0, 1);
    EXPECT_LT(((c.project(ray) - c.project(axis)) - (truth.project(ray) - truth.project(axis))).norm(), 0.5)
        << "at angle " << a;
  }
}

TEST(CameraCalibration, ChessboardRecoversKnownIntrinsicsAndDistortion) {
  const CameraIntrinsics truth = webcam();
  BoardSpec board;
  board.squaresX = 10;
  board.squaresY = 7;
  board.squareMm = 28.0;
  std::vector<NamedImage> images = renderViews(truth, board, boardPoses(board, 12));
  images.push_back({"blank.png", cv::Mat(truth.height, truth.width, CV_8UC1, cv::Scalar(90))});
  Result<CameraCalibration> cal = calibrateCamera(images, board);
  ASSERT_TRUE(cal) << cal.message();
  EXPECT_EQ(cal->used.size(), 12u);
  ASSERT_EQ(cal->rejected.size(), 1u);
  EXPECT_EQ(cal->rejected[0], "blank.png");
  expectIntrinsicsClose(truth, *cal, 0.35);  // 220 px from the centre
  RecordProperty("fx_error_percent", std::to_string(100 * (cal->camera.fx / truth.fx - 1)));
  std::printf("chessboard: fx %.3f (truth %.3f), fy %.3f (%.3f), cx %.2f, cy %.2f, rms %.3f px\n", cal->camera.fx,
              truth.fx, cal->camera.fy, truth.fy, cal->camera.cx, cal->camera.cy, cal->rmsError);
}

TEST(CameraCalibration, CharucoRecoversKnownIntrinsics) {
  const CameraIntrinsics truth = webcam();
  BoardSpec board;
  board.kind = BoardKind::Charuco;
  board.squaresX = 7;
  board.squaresY = 5;
  board.squareMm = 40.0;
  board.markerMm = 30.0;
  Result<CameraCalibration> cal = calibrateCamera(renderViews(truth, board, boardPoses(board, 12, 400.0)), board);
  ASSERT_TRUE(cal) << cal.message();
  EXPECT_GE(cal->used.size(), 9u);
  expectIntrinsicsClose(truth, *cal, 0.35);
  std::printf("charuco: fx %.3f (truth %.3f), fy %.3f (%.3f), rms %.3f px\n", cal->camera.fx, truth.fx,
              cal->camera.fy, truth.fy, cal->rmsError);
}

TEST(CameraCalibration, RefusesTooFewViewsAndMixedSizesNamingTheFiles) {
  const CameraIntrinsics truth = webcam();
  BoardSpec board;
  std::vector<NamedImage> images = renderViews(truth, board, boardPoses(board, 2));
  Result<CameraCalibration> few = calibrateCamera(images, board);
  ASSERT_FALSE(few);
  EXPECT_NE(few.message().find("found in 2 of 2 images (at least 3 needed)"), std::string::npos) << few.message();
  images.push_back({"small.png", cv::Mat(240, 320, CV_8UC1, cv::Scalar(0))});
  Result<CameraCalibration> mixed = calibrateCamera(images, board);
  ASSERT_FALSE(mixed);
  EXPECT_NE(mixed.message().find("small.png: 320x240, but view0.png is 640x480"), std::string::npos) << mixed.message();
}

TEST(BoardSpec, ParsesAndNamesWhatIsWrong) {
  Result<BoardSpec> a = parseBoardSpec("charuco:7x5:40:30");
  ASSERT_TRUE(a) << a.message();
  EXPECT_EQ(a->kind, BoardKind::Charuco);
  EXPECT_EQ(a->squaresX, 7);
  EXPECT_EQ(a->markerMm, 30.0);
  EXPECT_TRUE(parseBoardSpec("chessboard:9x6:25"));
  EXPECT_NE(parseBoardSpec("chessboard:9x6").message().find("expected 3"), std::string::npos);
  EXPECT_NE(parseBoardSpec("chessboard:9by6:25").message().find("<X>x<Y>"), std::string::npos);
  EXPECT_NE(parseBoardSpec("charuco:7x6:40:30").message().find("odd number of rows"), std::string::npos);
  EXPECT_NE(parseBoardSpec("charuco:7x5:40:45").message().find("marker size"), std::string::npos);
  EXPECT_NE(parseBoardSpec("circles:7x5:40").message().find("expected chessboard"), std::string::npos);
}

}  // namespace
}  // namespace chromocap::calib
