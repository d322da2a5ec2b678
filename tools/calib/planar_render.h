// Renders a flat printed target (a calibration board, desk markers) seen by a camera with known
// intrinsics, distortion included: each pixel's sub-samples are unprojected through the camera
// model, intersected with the target plane and shaded by the target's albedo. Test data and
// documentation pictures for the calibration tools: the truth is known exactly.
#pragma once

#include "chromocap/camera.h"
#include "chromocap/profile.h"

#include <opencv2/core.hpp>

#include <cstdint>
#include <functional>
#include <vector>

namespace chromocap::calib {

// albedo(x, y) in the target frame (mm): 0..1, or < 0 where the target has nothing (background).
using AlbedoFunction = std::function<float(double x, double y)>;

struct RenderLook {
  float black = 30.0f;       // 8-bit value of albedo 0
  float white = 220.0f;      // ... and of albedo 1
  float background = 90.0f;  // where no target is hit
  float noiseSigma = 1.0f;   // Gaussian, 8-bit units
  std::uint64_t seed = 1;
};

class PlanarRenderer {
 public:
  // `supersample` x `supersample` rays a pixel (precomputed once for the camera).
  explicit PlanarRenderer(const CameraIntrinsics& camera, int supersample = 3);

  // The target's frame in the camera frame (X_cam = R X_target + t), as a DeskPlane. 8-bit grey.
  cv::Mat render(const DeskPlane& pose, const AlbedoFunction& albedo, const RenderLook& look = {}) const;

 private:
  CameraIntrinsics camera_;
  int supersample_;
  std::vector<Vec3f> rays_;  // unit rays, camera frame, supersample^2 per pixel, row-major
};

// A pose looking at the target's point `centre` (mm, in its plane) from `distance` mm, the
// target tilted by `tiltX`, `tiltY` (radians) about its x and y axes and turned by `roll` about
// the viewing axis. For generating calibration views.
DeskPlane targetPose(const Vec2d& centre, double distance, double tiltX, double tiltY, double roll);

}  // namespace chromocap::calib
