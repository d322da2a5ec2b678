// One output of a live session (live_session.h), whatever its mode: a pose sink
// (platform::openPoseSink) that gets every hand's pose of a frame — hand id 0 and 1 each on its
// own (JSON "hand", HID byte 3, CAN base + 0x10) — or, for the body, a body sink
// (platform::openBodySink: JSON lines, CAN). The appliance and `chromocap track` publish
// through this, so both hands and the body reach every sink the same way in both.
#pragma once

#include "live_session.h"

#include "chromocap/io.h"
#include "chromocap/platform/output/body_sink.h"

#include <memory>
#include <string>
#include <string_view>

namespace chromocap::eval {

// The body result as the body sinks take it: not found is neutral (zero) in every field.
platform::TrackedBody trackedBody(const LivePoses& poses);

class LiveSink {
 public:
  // Errors name the URI's scheme and field; a body refuses the HID outputs with the reason.
  static Result<std::unique_ptr<LiveSink>> open(LiveMode mode, std::string_view uri);

  // Every hand's pose, or the body. 0, or the first sink error (kErrAgain: dropped by design,
  // e.g. a USB host not polling); lastError() says why.
  int publish(const LivePoses& poses);
  // 'No glove' / 'no body' for every hand id this mode reports (on the way out, at a reload).
  int publishNeutral();

  bool isBody() const { return body_ != nullptr; }
  // A hand sink kept across a reload into another hand mode (the appliance keeps a sink whose
  // URI stays, e.g. the USB gadget): the hand ids its neutral poses cover.
  void setMode(LiveMode mode) { hands_ = mode == LiveMode::kTwoHands ? 2 : 1; }
  std::string name() const;
  std::string lastError() const;

 private:
  LiveSink() = default;
  std::unique_ptr<PoseSink> pose_;
  std::unique_ptr<platform::BodySink> body_;
  int hands_ = 1;
};

}  // namespace chromocap::eval
