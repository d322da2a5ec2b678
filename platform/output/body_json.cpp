#include "chromocap/platform/output/body_json.h"

#include "json_append.h"

#include <cmath>

namespace chromocap::platform {

using json::appendArray;
using json::appendFloat;
using json::appendUint;

void appendBodyJson(const TrackedBody& b, std::string& out) {
  const bool zero = !b.found;  // neutral, never stale
  out += "{\"frame\":";
  appendUint(out, b.frame);
  out += ",\"timestampNs\":";
  appendUint(out, b.timestampNs);
  out += b.found ? ",\"found\":true,\"joints\":{" : ",\"found\":false,\"joints\":{";
  for (int j = 0; j < kBodyJointCount; ++j) {
    if (j) out += ',';
    out += '"';
    out += kBodyJointNames[static_cast<std::size_t>(j)];
    out += "\":";
    appendArray(out, b.joints3[static_cast<std::size_t>(j)], 3, zero);
  }
  out += "},\"views\":[";
  for (int v = 0; v < kBodyOutputViews; ++v) {
    if (v) out += ',';
    out += '[';
    for (int j = 0; j < kBodyJointCount; ++j) {
      if (j) out += ',';
      appendArray(out, b.joints2[static_cast<std::size_t>(v)][static_cast<std::size_t>(j)], 2, zero);
    }
    out += ']';
  }
  out += "],\"dofs\":";
  appendArray(out, b.pose, body_dof::kUsed, zero);
  out += '}';
}

std::string formatBodyJson(const TrackedBody& body) {
  std::string out;
  appendBodyJson(body, out);
  return out;
}

}  // namespace chromocap::platform
