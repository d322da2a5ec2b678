#include "cv_convert.h"

#include <opencv2/calib3d.hpp>

namespace chromocap::calib {

cv::Matx33d cameraMatrix(const CameraIntrinsics& c) { return {c.fx, 0, c.cx, 0, c.fy, c.cy, 0, 0, 1}; }

cv::Mat distortionVector(const CameraIntrinsics& c) {
  cv::Mat d(1, 5, CV_64F);
  for (int i = 0; i < 5; ++i) d.at<double>(i) = c.distortion[static_cast<std::size_t>(i)];
  return d;
}

CameraIntrinsics intrinsicsFromCv(const cv::Mat& k, const cv::Mat& d, cv::Size size) {
  CameraIntrinsics c;
  c.width = size.width;
  c.height = size.height;
  cv::Mat k64, d64;
  k.convertTo(k64, CV_64F);
  d.convertTo(d64, CV_64F);
  c.fx = k64.at<double>(0, 0);
  c.fy = k64.at<double>(1, 1);
  c.cx = k64.at<double>(0, 2);
  c.cy = k64.at<double>(1, 2);
  const cv::Mat flat = d64.reshape(1, 1);
  for (int i = 0; i < 5 && i < flat.cols; ++i) c.distortion[static_cast<std::size_t>(i)] = flat.at<double>(i);
  return c;
}

Mat3d rotationFromRodrigues(const cv::Mat& rvec) {
  cv::Mat r;
  cv::Rodrigues(rvec, r);
  Mat3d out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out(i, j) = r.at<double>(i, j);
  return out;
}

cv::Vec3d rodriguesFromRotation(const Mat3d& r) {
  cv::Matx33d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = r(i, j);
  cv::Vec3d v;
  cv::Rodrigues(m, v);
  return v;
}

}  // namespace chromocap::calib
