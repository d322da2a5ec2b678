// The JSON-lines pose format: one object per frame, on one line, no trailing newline here.
// Shared by the `json:` sink, `chromocap track` and the host client, so one parser reads all.
//   {"frame":12,"timestampNs":400000000,"found":true,"confidence":0.93,
//    "dofs":[26 numbers: q as types.h, mm and rad],
//    "joints3":[[x,y,z] x 21, mm, camera frame],"joints2":[[u,v] x 21, px]}
// Numbers are the shortest text that reads back as the same float (std::to_chars), never
// locale-dependent; a non-finite value is written as null (JSON has no NaN).
#pragma once

#include "chromocap/tracked_pose.h"

#include <string>

namespace chromocap::platform {

std::string formatPoseJson(const TrackedPose& pose);

// Appends to `out` without allocating once `out` has grown to one line's size: the sinks
// reuse one buffer per frame.
void appendPoseJson(const TrackedPose& pose, std::string& out);

}  // namespace chromocap::platform
