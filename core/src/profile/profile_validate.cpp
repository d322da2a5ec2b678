// validateProfile and cameraForSource (profile.h).
#include "chromocap/profile.h"

#include <Eigen/LU>

#include <cmath>
#include <string>

namespace chromocap {
namespace {

Status validateCamera(const CameraIntrinsics& c, const std::string& name) {
  if (c.width < 1 || c.height < 1) return Status::error("field '" + name + "': size must be positive");
  if (!(c.fx > 0) || !(c.fy > 0) || !std::isfinite(c.fx) || !std::isfinite(c.fy)) {
    return Status::error("field '" + name + "': fx and fy must be finite and > 0");
  }
  if (!std::isfinite(c.cx) || !std::isfinite(c.cy)) return Status::error("field '" + name + "': cx, cy must be finite");
  for (double d : c.distortion) {
    if (!std::isfinite(d)) return Status::error("field 'distortion': coefficients must be finite");
  }
  return Status::ok();
}

bool isRotation(const Mat3d& r) {
  return r.allFinite() && (r.transpose() * r - Mat3d::Identity()).norm() < 1e-6 && r.determinant() > 0;
}

}  // namespace

Status validateProfile(const CalibrationProfile& p) {
  if (Status s = validateCamera(p.camera, "camera"); !s) return s;
  if (p.reprojectionRms && !(*p.reprojectionRms >= 0)) return Status::error("field 'reprojection-rms': must be >= 0");
  if (p.desk && (!isRotation(p.desk->rotation) || !p.desk->translation.allFinite())) {
    return Status::error("field 'desk': rotation must be orthonormal with determinant +1, translation finite");
  }
  if (p.handLengthMm && !(*p.handLengthMm >= kMinHandLengthMm && *p.handLengthMm <= kMaxHandLengthMm)) {
    return Status::error("field 'hand': length must be " + std::to_string(kMinHandLengthMm) + ".." +
                         std::to_string(kMaxHandLengthMm) + " mm");
  }
  if (p.whiteBalance && !p.whiteBalance->allFinite()) return Status::error("field 'white-balance': must be finite");
  if (p.colours) {
    if (Status s = validateColourModel(*p.colours); !s) return Status::error("field 'colour': " + s.message());
    if (!p.colourModelPath.empty()) {
      return Status::error("field 'colour-model': an inline colour model and a colour-model file are exclusive");
    }
  }
  if (p.stereo) {
    if (Status s = validateCamera(p.stereo->camera, "camera2"); !s) return s;
    if (!isRotation(p.stereo->rotation) || !p.stereo->translation.allFinite()) {
      return Status::error("field 'stereo': rotation must be orthonormal with determinant +1, translation finite");
    }
  }
  return Status::ok();
}

Result<CameraIntrinsics> cameraForSource(const CameraIntrinsics& calibrated, int width, int height) {
  if (width < 1 || height < 1) return Result<CameraIntrinsics>::error("source size must be positive");
  if (width == calibrated.width && height == calibrated.height) return calibrated;
  const double sx = static_cast<double>(width) / calibrated.width;
  const double sy = static_cast<double>(height) / calibrated.height;
  if (std::abs(sx / sy - 1.0) > kMaxAspectChange) {
    return Result<CameraIntrinsics>::error(
        "the source delivers " + std::to_string(width) + "x" + std::to_string(height) +
        " but the profile's camera was calibrated at " + std::to_string(calibrated.width) + "x" +
        std::to_string(calibrated.height) + ": another aspect ratio is a crop or another sensor mode; "
        "calibrate at this size");
  }
  return calibrated.scaled(width, height);
}

}  // namespace chromocap
