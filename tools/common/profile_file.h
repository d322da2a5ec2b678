// The calibration profile on disk (format: core/include/chromocap/profile.h): read and parsed
// with errors naming the file, written atomically, and its colour model resolved.
#pragma once

#include "chromocap/colour_model.h"
#include "chromocap/profile.h"
#include "chromocap/status.h"

#include <optional>
#include <string>

namespace chromocap::eval {

Result<CalibrationProfile> loadProfile(const std::string& path);
// Appears complete or not at all (platform/atomic_file.h).
Status saveProfile(const std::string& path, const CalibrationProfile& profile);
// The profile's colour model: inline, or its colour-model file (relative paths are taken from
// the profile's folder); nullopt when it has neither.
Result<std::optional<ColourModel>> profileColours(const CalibrationProfile& profile, const std::string& profilePath);

}  // namespace chromocap::eval

namespace chromocap::eval {

// What a tracking session takes from a profile (session.h): the camera, the colour model when
// the profile has one, and the first frame's white balance.
struct SessionProfile {
  CameraIntrinsics camera;
  std::optional<ColourModel> colours;
  std::optional<Mat3f> whiteBalance;
  std::optional<float> handLengthMm;
};
// An empty path is no profile (nullopt). openSession refuses a profile whose hand length differs
// from the database's by more than kHandLengthToleranceMm: the database is rendered for one size.
inline constexpr float kHandLengthToleranceMm = 2.0f;
Result<std::optional<SessionProfile>> loadSessionProfile(const std::string& path);

}  // namespace chromocap::eval
