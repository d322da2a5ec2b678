#include "chromocap/platform/output/pose_json.h"

#include "json_append.h"

#include <cmath>

namespace chromocap::platform {

using json::appendArray;
using json::appendFloat;
using json::appendUint;

void appendPoseJson(const TrackedPose& p, std::string& out) {
  out += "{\"frame\":";
  appendUint(out, p.frame);
  out += ",\"timestampNs\":";
  appendUint(out, p.timestampNs);
  // "hand" (issue 11): 0 the left glove (every single-hand set-up), 1 the right glove. New
  // readers default a missing field to 0, so lines from before it mean the same.
  out += ",\"hand\":";
  appendUint(out, static_cast<std::uint64_t>(p.hand));
  out += p.found ? ",\"found\":true" : ",\"found\":false";
  out += ",\"confidence\":";
  appendFloat(out, p.confidence);
  out += ",\"dofs\":";
  appendArray(out, p.pose, kDofCount);
  out += ",\"joints3\":[";
  for (int j = 0; j < kJointCount; ++j) {
    if (j) out += ',';
    appendArray(out, p.joints3[static_cast<std::size_t>(j)], 3);
  }
  out += "],\"joints2\":[";
  for (int j = 0; j < kJointCount; ++j) {
    if (j) out += ',';
    appendArray(out, p.joints2[static_cast<std::size_t>(j)], 2);
  }
  out += "],\"box\":";
  const float box[4] = {p.box.x, p.box.y, p.box.width, p.box.height};
  appendArray(out, box, 4);
  out += '}';
}

std::string formatPoseJson(const TrackedPose& pose) {
  std::string out;
  out.reserve(2048);
  appendPoseJson(pose, out);
  return out;
}

}  // namespace chromocap::platform
