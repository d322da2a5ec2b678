// A user's own hand motion as text, for `chromocap simulate --poses` and `evaluate --poses`:
// motion recorded with another device (a data glove, a mocap system) rendered through the
// simulator and tracked against its own ground truth.
//
// Format (UTF-8 text; '#' starts a comment; blank lines are ignored):
//   chromocap-poses 1                      first line: magic and version
//   fps 30                                 optional, before the columns line (default 30)
//   columns <20 or 26 names>               the 20 finger names of fingerDofNames() in that
//                                          order, optionally followed by tx ty tz rx ry rz
//   <one pose per line: that many numbers>
// Finger angles are degrees in the types.h order and sign (flexion positive toward the palm).
// tx ty tz: wrist position in the camera frame, mm (x right, y down, z forward); rx ry rz: the
// rotation vector (axis times angle) in degrees taking hand-frame vectors to the camera frame.
// Without the global columns the hand follows a smooth generated global motion in front of
// the camera (the "medley" style, by seed). Angles outside the model's joint limits are
// clamped, and the count is reported. Errors read "<source>:<line>: <what>".
#pragma once

#include "chromocap/status.h"
#include "chromocap/types.h"

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace chromocap::poses {

// thumb_cmc_flex thumb_cmc_abd thumb_mcp_flex thumb_ip_flex index_mcp_flex index_mcp_abd
// index_pip_flex index_dip_flex ... little_dip_flex (types.h order).
const std::array<std::string, 20>& fingerDofNames();
inline constexpr std::array<const char*, 6> kGlobalDofNames = {"tx", "ty", "tz", "rx", "ry", "rz"};

struct PoseFile {
  float fps = 30.0f;
  bool hasGlobal = false;          // the 6 global columns were given
  std::vector<HandPose> poses;     // radians and mm; global DOFs zero when !hasGlobal
  int clampedValues = 0;           // finger angles moved onto the joint limits
};

Result<PoseFile> parsePoseFile(std::string_view text, std::string_view sourceName);
// Writes the format above (degrees, with the global columns) so parsePoseFile reads the same
// poses back to float precision.
std::string formatPoseFile(const PoseFile& file);

}  // namespace chromocap::poses
