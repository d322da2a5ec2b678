// The calibration profile: everything a user's set-up adds to the tracker — the camera's
// intrinsics and distortion (§6.1.1), the desk plane (Figure 6-1), the hand length (§6.1.1), the
// colour model and the initial white balance (§5.2), and a second camera's extrinsics. Written
// by `chromocap calibrate` and `chromocap colours fit`; read by `track`, `evaluate` and
// chromocapd. The parser is in the core (no OS calls, no OpenCV) because the device reads it:
// the caller reads the file and passes its text.
//
// Text format, version 1 (UTF-8; one statement per line; '#' starts a comment; blank lines are
// ignored; every statement at most once unless said otherwise; numbers are decimal):
//   chromocap-profile 1                                    first line: magic and version
//   camera width <px> height <px> fx <f> fy <f> cx <c> cy <c>             required
//   distortion k1 <k1> k2 <k2> p1 <p1> p2 <p2> k3 <k3>     required (OpenCV order; zeros: none)
//   reprojection-rms <px>                                  optional: the calibration's RMS error
//   desk rotation <9 numbers, row-major> translation <x> <y> <z>        optional
//        the desk frame in the camera frame (mm): X_cam = R X_desk + t; the desk is z = 0
//   hand length <mm>                                       optional, 100..400
//   white-balance <9 numbers, row-major>                   optional: W of §5.2 (camera RGB ->
//                                                          model RGB), the tracker's first W
//   colour <id 1..10> mean <r> <g> <b> covariance <rr> <rg> <rb> <gg> <gb> <bb>
//                                                          inline colour model: all ten ids,
//                                                          as in the colour-model format
//   colour-model <path>                                    or a colour-model file (relative
//                                                          to the profile's folder); not both
//   camera2 width ... cy <c>                               optional second camera, with
//   distortion2 k1 ... k3 <k3>                             its distortion and
//   stereo rotation <9 numbers> translation <x> <y> <z> rms <px>
//        camera 2 from camera 1: X_2 = R X_1 + t (mm), as cv::stereoCalibrate; all three
//        second-camera statements together or none
//   end                                                    required last statement: a file
//                                                          cut short is refused
// Errors read "<source>:<line>: field '<name>': <what>" or "<source>: <what>" for the file as a
// whole (a missing statement, no 'end').
#pragma once

#include "chromocap/camera.h"
#include "chromocap/colour_model.h"
#include "chromocap/status.h"
#include "chromocap/types.h"

#include <optional>
#include <string>
#include <string_view>

namespace chromocap {

inline constexpr std::string_view kProfileMagic = "chromocap-profile";
inline constexpr int kProfileVersion = 1;

// The desk frame in the camera frame: X_cam = rotation * X_desk + translation (mm). The desk
// surface is the desk frame's z = 0 plane.
struct DeskPlane {
  Mat3d rotation = Mat3d::Identity();
  Vec3d translation = Vec3d(0, 0, 500);

  // The plane in the camera frame as n . X = d with |n| = 1 (n is the desk's z axis).
  Vec3d normal() const { return rotation.col(2); }
  double offset() const { return normal().dot(translation); }
  // Signed height (mm) of a camera-frame point above the desk, along the normal.
  double height(const Vec3d& p) const { return normal().dot(p) - offset(); }
};

// A second camera: its intrinsics and its pose relative to the first (X_2 = R X_1 + t, mm).
struct StereoCamera {
  CameraIntrinsics camera;
  Mat3d rotation = Mat3d::Identity();
  Vec3d translation = Vec3d::Zero();
  double rmsError = 0.0;  // cv::stereoCalibrate's RMS reprojection error, px
};

struct CalibrationProfile {
  CameraIntrinsics camera;
  std::optional<double> reprojectionRms;
  std::optional<DeskPlane> desk;
  std::optional<float> handLengthMm;
  std::optional<Mat3f> whiteBalance;
  std::optional<ColourModel> colours;  // inline model ...
  std::string colourModelPath;         // ... or a file (as written: the caller resolves it)
  std::optional<StereoCamera> stereo;
};

inline constexpr float kMinHandLengthMm = 100.0f;
inline constexpr float kMaxHandLengthMm = 400.0f;

// Checks ranges: a positive size, positive finite focal lengths, finite distortion, a desk
// rotation that is orthonormal with det +1, the hand length in range, a finite W, a valid
// colour model, not both inline colours and a colour-model path. Names the field.
Status validateProfile(const CalibrationProfile& profile);

Result<CalibrationProfile> parseProfile(std::string_view text, std::string_view sourceName);
// The format above, with enough digits that parseProfile returns the same numbers.
std::string formatProfile(const CalibrationProfile& profile);

// The tracker's camera for a source that negotiated `width` x `height`: the profile's camera
// scaled (CameraIntrinsics::scaled, x and y each by its own factor). Aspect ratios that differ by
// more than kMaxAspectChange are refused with a message: that is a crop or another sensor mode,
// which a scale cannot describe (636x480 from 640x480 is 0.6%: scaled).
inline constexpr double kMaxAspectChange = 0.02;
Result<CameraIntrinsics> cameraForSource(const CameraIntrinsics& calibrated, int width, int height);

}  // namespace chromocap
