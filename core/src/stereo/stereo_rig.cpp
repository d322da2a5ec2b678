// §8.2.1 the stereo rig: pose transforms between the two camera frames (stereo_rig.h).
#include "chromocap/stereo_rig.h"

#include "chromocap/pose_math.h"

#include <Eigen/Geometry>

#include <cmath>
#include <string>

namespace chromocap {

HandPose poseInSecondCamera(const StereoCamera& rig, const HandPose& q) {
  HandPose out = q;
  const Vec3d wrist(q[dof::kTx], q[dof::kTy], q[dof::kTz]);
  out.segment<3>(dof::kTx) = (rig.rotation * wrist + rig.translation).cast<float>();
  const Eigen::Quaterniond r = Eigen::Quaterniond(rig.rotation) * poseRotation(q).cast<double>();
  setPoseRotation(out, r.cast<float>());
  return out;
}

HandPose poseInFirstCamera(const StereoCamera& rig, const HandPose& q) {
  HandPose out = q;
  const Vec3d wrist(q[dof::kTx], q[dof::kTy], q[dof::kTz]);
  out.segment<3>(dof::kTx) = pointInFirstCamera(rig, wrist).cast<float>();
  const Eigen::Quaterniond r =
      Eigen::Quaterniond(rig.rotation).conjugate() * poseRotation(q).cast<double>();
  setPoseRotation(out, r.cast<float>());
  return out;
}

Vec3d pointInSecondCamera(const StereoCamera& rig, const Vec3d& p) {
  return rig.rotation * p + rig.translation;
}

Vec3d pointInFirstCamera(const StereoCamera& rig, const Vec3d& p) {
  return rig.rotation.transpose() * (p - rig.translation);
}

Vec3d secondCameraCentre(const StereoCamera& rig) { return -(rig.rotation.transpose() * rig.translation); }

Result<StereoCamera> stereoRigFromProfile(const CalibrationProfile& profile, std::string_view source) {
  const std::string where(source);
  if (!profile.stereo)
    return Status::error(where +
                         ": field 'stereo': missing: the profile has no second camera (camera2, "
                         "distortion2 and stereo; `chromocap calibrate stereo` writes them)");
  const double baseline = profile.stereo->translation.norm();
  if (!(baseline >= kMinStereoBaselineMm))
    return Status::error(where + ": field 'stereo': translation is " + std::to_string(baseline) +
                         " mm long; two views need a baseline of at least " +
                         std::to_string(kMinStereoBaselineMm) + " mm to fix depth");
  return *profile.stereo;
}

StereoCamera convergentStereoRig(const CameraIntrinsics& camera, double baselineMm, double convergenceMm) {
  StereoCamera rig;
  rig.camera = camera;
  // Camera 2 sits at C = (b, 0, 0) in camera 1's frame and looks at (0, 0, d): turned about y
  // by atan(b / d) (R^T's third column, camera 2's axis in camera 1, is then (-b, 0, d) / |.|).
  // X_2 = R (X_1 - C), so t = -R C.
  const double angle = std::atan2(baselineMm, convergenceMm);
  rig.rotation = Eigen::AngleAxisd(angle, Vec3d::UnitY()).toRotationMatrix();
  rig.translation = -(rig.rotation * Vec3d(baselineMm, 0.0, 0.0));
  return rig;
}

}  // namespace chromocap
