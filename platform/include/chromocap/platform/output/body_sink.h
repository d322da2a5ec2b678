// The upper body on the outputs (issue 11 point 4, thesis ch. 6): what a body sink receives,
// the sinks that make sense for a body, and the factory that opens them by URI.
//
// A body sink gets one TrackedBody per frame pair. Two outputs carry it (docs/BODY.md):
//   json:- | json:<file>   one formatBodyJson() line per frame (body_json.h)
//   can:<if>?base=0x300&rate=<Hz>&fd=0|1
//                          the body message set at base + 0x20 (body_can.h), classic frames
// The HID outputs (hid:, hidraw:, uinput:) are refused with the reason: the vendor pose report
// and the gamepad / mouse / keyboard mappings are laid out for a hand's 26 DOFs and fingers.
#pragma once

#include "chromocap/body_model.h"
#include "chromocap/status.h"

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

namespace chromocap::platform {

inline constexpr int kBodyOutputViews = 2;

struct TrackedBody {
  std::uint64_t frame = 0;        // camera 1's frame sequence number
  std::uint64_t timestampNs = 0;  // camera 1's capture time
  bool found = false;             // false: every field below is neutral (zero), never stale
  BodyPose pose = BodyPose::Zero();                 // stage frame (camera 1's with a profile), mm and rad
  BodyJoints3 joints3 = zeroJoints<BodyJoints3>();  // stage frame, mm
  std::array<BodyJoints2, kBodyOutputViews> joints2{zeroJoints<BodyJoints2>(), zeroJoints<BodyJoints2>()};  // px
};

class BodySink {
 public:
  virtual ~BodySink() = default;
  // 0 when sent; a negative errno otherwise (lastError() says why).
  virtual int publishBody(const TrackedBody& body) = 0;
  virtual std::string name() const = 0;
  virtual std::string lastError() const = 0;
};

// Errors name the scheme and field, as openPoseSink's do.
Result<std::unique_ptr<BodySink>> openBodySink(std::string_view uri);

}  // namespace chromocap::platform
