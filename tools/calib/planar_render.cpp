#include "planar_render.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <random>

namespace chromocap::calib {

PlanarRenderer::PlanarRenderer(const CameraIntrinsics& camera, int supersample)
    : camera_(camera), supersample_(std::max(1, supersample)) {
  const int n = supersample_;
  rays_.reserve(static_cast<std::size_t>(camera.width) * camera.height * n * n);
  for (int y = 0; y < camera.height; ++y) {
    for (int x = 0; x < camera.width; ++x) {
      for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
          // Pixel centres at integers (camera.h): sub-samples spread over [-0.5, 0.5).
          const Vec2d p(x - 0.5 + (i + 0.5) / n, y - 0.5 + (j + 0.5) / n);
          rays_.push_back(camera.unproject(p).cast<float>());
        }
      }
    }
  }
}

cv::Mat PlanarRenderer::render(const DeskPlane& pose, const AlbedoFunction& albedo, const RenderLook& look) const {
  const Mat3d rt = pose.rotation.transpose();
  const Vec3d origin = -(rt * pose.translation);  // camera centre in the target frame
  cv::Mat out(camera_.height, camera_.width, CV_8UC1);
  std::mt19937_64 rng(look.seed);
  std::normal_distribution<float> noise(0.0f, look.noiseSigma);
  const int n2 = supersample_ * supersample_;
  std::size_t r = 0;
  for (int y = 0; y < camera_.height; ++y) {
    for (int x = 0; x < camera_.width; ++x) {
      float sum = 0;
      for (int s = 0; s < n2; ++s, ++r) {
        const Vec3d d = rt * rays_[r].cast<double>();
        float value = look.background;
        if (d.z() * origin.z() < 0) {  // the ray meets the plane in front of the camera
          const double t = -origin.z() / d.z();
          const Vec3d hit = origin + t * d;
          const float a = albedo(hit.x(), hit.y());
          if (a >= 0) value = look.black + a * (look.white - look.black);
        }
        sum += value;
      }
      const float v = sum / static_cast<float>(n2) + (look.noiseSigma > 0 ? noise(rng) : 0.0f);
      out.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
    }
  }
  return out;
}

DeskPlane targetPose(const Vec2d& centre, double distance, double tiltX, double tiltY, double roll) {
  // Camera looks down its +z; the target faces it (target z toward the camera means the target's
  // normal points along -z_cam), then tilts.
  const Mat3d facing = Eigen::AngleAxisd(M_PI, Vec3d::UnitX()).toRotationMatrix();
  const Mat3d tilt = (Eigen::AngleAxisd(roll, Vec3d::UnitZ()) * Eigen::AngleAxisd(tiltY, Vec3d::UnitY()) *
                      Eigen::AngleAxisd(tiltX, Vec3d::UnitX()))
                         .toRotationMatrix();
  DeskPlane pose;
  pose.rotation = tilt * facing;
  pose.translation = Vec3d(0, 0, distance) - pose.rotation * Vec3d(centre.x(), centre.y(), 0.0);
  return pose;
}

}  // namespace chromocap::calib
