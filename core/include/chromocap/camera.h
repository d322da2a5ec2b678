// Pinhole camera with OpenCV-compatible distortion (k1, k2, p1, p2, k3), 640x480 default.
#pragma once

#include "chromocap/types.h"

#include <array>

namespace chromocap {

struct CameraIntrinsics {
  int width = 640;
  int height = 480;
  double fx = 600.0;
  double fy = 600.0;
  double cx = 319.5;
  double cy = 239.5;
  std::array<double, 5> distortion{};  // k1, k2, p1, p2, k3 (OpenCV order)

  // Camera-frame point (mm, z forward) to pixel, with distortion. z must be > 0.
  Vec2d project(const Vec3d& p) const;
  // Pixel to a unit ray in the camera frame, undoing distortion (iterative, as OpenCV).
  Vec3d unproject(const Vec2d& pixel) const;
  // Intrinsics for the same camera at another resolution (scales f and c).
  CameraIntrinsics scaled(int newWidth, int newHeight) const;
};

}  // namespace chromocap
