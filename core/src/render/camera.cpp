#include "chromocap/camera.h"

namespace chromocap {

namespace {

// OpenCV's distortion model (cv::projectPoints): radial k1, k2, k3 and tangential p1, p2.
Vec2d distort(const CameraIntrinsics& c, const Vec2d& n) {
  const auto& d = c.distortion;
  const double x = n.x(), y = n.y();
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (d[0] + r2 * (d[1] + r2 * d[4]));
  const double xd = x * radial + 2.0 * d[2] * x * y + d[3] * (r2 + 2.0 * x * x);
  const double yd = y * radial + d[2] * (r2 + 2.0 * y * y) + 2.0 * d[3] * x * y;
  return {xd, yd};
}

}  // namespace

Vec2d CameraIntrinsics::project(const Vec3d& p) const {
  const Vec2d n = distort(*this, Vec2d(p.x() / p.z(), p.y() / p.z()));
  return {fx * n.x() + cx, fy * n.y() + cy};
}

Vec3d CameraIntrinsics::unproject(const Vec2d& pixel) const {
  const Vec2d target((pixel.x() - cx) / fx, (pixel.y() - cy) / fy);
  // Fixed-point iteration as cv::undistortPoints: converges in a few steps for webcam lenses.
  Vec2d n = target;
  for (int i = 0; i < 20; ++i) {
    const Vec2d error = distort(*this, n) - target;
    n -= error;
    if (error.squaredNorm() < 1e-24) break;
  }
  return Vec3d(n.x(), n.y(), 1.0).normalized();
}

CameraIntrinsics CameraIntrinsics::scaled(int newWidth, int newHeight) const {
  CameraIntrinsics c = *this;
  const double sx = static_cast<double>(newWidth) / width;
  const double sy = static_cast<double>(newHeight) / height;
  c.width = newWidth;
  c.height = newHeight;
  c.fx = fx * sx;
  c.fy = fy * sy;
  // Pixel centres: the centre of pixel 0 sits at 0, so scale about -0.5.
  c.cx = (cx + 0.5) * sx - 0.5;
  c.cy = (cy + 0.5) * sy - 0.5;
  return c;
}

}  // namespace chromocap
