// Between chromocap's camera and pose types and OpenCV's matrices.
#pragma once

#include "chromocap/camera.h"
#include "chromocap/types.h"

#include <opencv2/core.hpp>

namespace chromocap::calib {

cv::Matx33d cameraMatrix(const CameraIntrinsics& c);
cv::Mat distortionVector(const CameraIntrinsics& c);  // 1x5: k1 k2 p1 p2 k3
// From cv::calibrateCamera's outputs (a 1xN or Nx1 distortion with N >= 5; more terms are refused
// by the callers, which calibrate with the five-coefficient model).
CameraIntrinsics intrinsicsFromCv(const cv::Mat& k, const cv::Mat& d, cv::Size size);
Mat3d rotationFromRodrigues(const cv::Mat& rvec);
cv::Vec3d rodriguesFromRotation(const Mat3d& r);

}  // namespace chromocap::calib
