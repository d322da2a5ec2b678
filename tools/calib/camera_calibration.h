// Intrinsics and distortion from several views of a board (§6.1.1: the thesis used the Camera
// Calibration Toolbox for Matlab; this is OpenCV's calibrateCamera, the same Zhang method with
// the same five-coefficient distortion model).
#pragma once

#include "board.h"

#include "chromocap/camera.h"
#include "chromocap/status.h"

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace chromocap::calib {

struct NamedImage {
  std::string name;  // the file, for messages
  cv::Mat image;     // 8-bit grey or BGR
};

struct CameraCalibration {
  CameraIntrinsics camera;
  double rmsError = 0.0;                 // RMS reprojection error over all corners, px
  std::vector<std::string> used;         // images whose board was found
  std::vector<std::string> rejected;     // images without a (complete) board
  std::vector<double> viewRms;           // per used image, px
};

inline constexpr int kMinCalibrationViews = 3;

// All images must have one size. Fails (naming the files) with fewer than kMinCalibrationViews
// views of the board, or images of different sizes.
Result<CameraCalibration> calibrateCamera(const std::vector<NamedImage>& images, const BoardSpec& board);

// 8-bit grey of a grey or BGR image.
cv::Mat toGrey(const cv::Mat& image);

}  // namespace chromocap::calib
