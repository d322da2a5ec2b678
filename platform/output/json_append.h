// Number and array writers shared by the JSON-lines encoders (pose_json.cpp, body_json.cpp):
// std::to_chars gives the shortest text that reads back to the same float, with no locale, and
// a non-finite value becomes JSON's null.
#pragma once

#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>

namespace chromocap::platform::json {

inline void appendFloat(std::string& out, float v) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

inline void appendUint(std::string& out, std::uint64_t v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

// The first n elements of v as a JSON array; all zeros when `zero` (a not-found frame).
template <typename Vec>
void appendArray(std::string& out, const Vec& v, int n, bool zero = false) {
  out += '[';
  for (int i = 0; i < n; ++i) {
    if (i) out += ',';
    appendFloat(out, zero ? 0.0f : v[i]);
  }
  out += ']';
}

}  // namespace chromocap::platform::json
