// Two cameras on one hand (§8.2.1; §6.1.2's two webcams): the second camera's pose relative to
// the first, and hand poses moved between the two camera frames. Camera 1 is the reference: the
// stereo tracker's pose, joints and depth are in its frame.
//
// The extrinsics are the calibration profile's (profile.h: X_2 = R X_1 + t, mm, as
// cv::stereoCalibrate writes them). A HandPose's root is the wrist (types.h: q[0..2] the wrist
// in the camera frame, q[3..5] the hand frame's rotation), so a rigid change of camera moves the
// wrist and turns the root rotation; the finger angles are unchanged.
#pragma once

#include "chromocap/camera.h"
#include "chromocap/profile.h"
#include "chromocap/status.h"
#include "chromocap/types.h"

#include <string_view>

namespace chromocap {

// q seen from camera 2: wrist R x + t, rotation R R_q.
HandPose poseInSecondCamera(const StereoCamera& rig, const HandPose& qFirst);
// The inverse: wrist R^T (x - t), rotation R^T R_q.
HandPose poseInFirstCamera(const StereoCamera& rig, const HandPose& qSecond);
// A camera-1 point in camera 2's frame and back.
Vec3d pointInSecondCamera(const StereoCamera& rig, const Vec3d& pFirst);
Vec3d pointInFirstCamera(const StereoCamera& rig, const Vec3d& pSecond);
// Camera 2's optical centre in camera 1's frame: -R^T t.
Vec3d secondCameraCentre(const StereoCamera& rig);

// The profile's second camera, or an error naming the field: a profile without one says
// "<source>: field 'stereo': missing ..." (what to run to calibrate it); a rig whose baseline is
// under kMinStereoBaselineMm cannot triangulate and is refused the same way.
inline constexpr double kMinStereoBaselineMm = 10.0;
Result<StereoCamera> stereoRigFromProfile(const CalibrationProfile& profile, std::string_view sourceName);

// The simulator's default rig for a 640x480 camera 1 looking at the workspace centred 700 mm
// ahead (tools/poses' Workspace): camera 2 `baselineMm` to the right (+x), the same
// intrinsics, turned about y toward the point `convergenceMm` ahead of camera 1.
StereoCamera convergentStereoRig(const CameraIntrinsics& camera, double baselineMm = 300.0,
                                 double convergenceMm = 700.0);

}  // namespace chromocap
