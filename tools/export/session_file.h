// Reading what `chromocap export` exports: a tracked session (the JSON lines of `chromocap
// track`, platform/output/pose_json.cpp) or a poses file (one pose a line: 26 numbers, the
// HandPose layout of types.h, separated by spaces or commas; '#' starts a comment).
#pragma once

#include "chromocap/status.h"
#include "chromocap/types.h"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace chromocap::exporting {

struct SessionFrame {
  std::uint64_t frame = 0;
  std::uint64_t timestampNs = 0;
  bool found = true;
  HandPose pose = HandPose::Zero();
};

// Every line must be a JSON object with "frame", "timestampNs", "found" and "dofs" (26
// numbers; null only on a frame that was not found). Errors read "<source>:<line>: <what>".
Result<std::vector<SessionFrame>> parseSession(std::string_view text, std::string_view sourceName);
Result<std::vector<HandPose>> parsePoses(std::string_view text, std::string_view sourceName);
// A pose given on the command line: 26 numbers.
Result<HandPose> poseFromNumbers(const std::vector<double>& numbers);

// Frame times in seconds from the first frame: from the timestamps when they increase, else
// frame numbers at `fps`.
std::vector<double> frameTimes(const std::vector<SessionFrame>& frames, double fps);

// The frames to animate: not-found frames take the last found pose (the first found one
// before any), so a motion file has no jumps to the neutral pose. Fails if none was found.
Result<std::vector<HandPose>> heldPoses(const std::vector<SessionFrame>& frames,
                                        std::string_view sourceName);

}  // namespace chromocap::exporting
