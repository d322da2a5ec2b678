// Sends each pose as the CAN message set of can_messages.h on a SocketCAN raw socket.
//
// Never blocks tracking: the socket is non-blocking and a pose whose frames cannot all be
// queued is dropped and counted by cause — ENOBUFS (the device queue is full), ENETDOWN (the
// interface is down), bus-off (the controller reported it in an error frame) — with the
// reason in lastError(). Sending resumes by itself when the bus returns: the socket stays
// bound across ip link down/up, and if the interface disappears (ENXIO/ENODEV) it is looked
// up again on later publish() calls. CAN FD is used when asked for and the interface's MTU
// allows it (CANFD_MTU); otherwise classic frames (stats().fdActive says which).
// `rateHz` > 0 limits poses sent per second, by the poses' own timestamps (so replayed
// recordings behave the same); skipped poses are not drops.
#pragma once

#include "chromocap/io.h"
#include "chromocap/platform/output/body_can.h"
#include "chromocap/platform/output/body_sink.h"
#include "chromocap/platform/output/can_messages.h"
#include "chromocap/status.h"

#include <array>
#include <cstdint>
#include <memory>
#include <string>

namespace chromocap::platform {

struct CanSinkOptions {
  std::string interface;
  bool fd = false;
  std::uint32_t baseId = can::kDefaultBaseId;  // + 9 must stay <= 0x7FF
  double rateHz = 0.0;                         // 0: every pose
};

struct CanSinkStats {
  std::uint64_t posesSent = 0;
  std::uint64_t posesSkipped = 0;  // by the rate limit
  std::uint64_t posesDropped = 0;  // a frame of the pose could not be sent
  std::uint64_t framesSent = 0;
  std::uint64_t noBuffers = 0;     // ENOBUFS
  std::uint64_t netDown = 0;       // ENETDOWN
  std::uint64_t busOff = 0;        // bus-off error frames seen
  std::uint64_t noDevice = 0;      // interface gone (ENXIO/ENODEV) or not found on reopen
  std::uint64_t otherErrors = 0;
  bool fdActive = false;
  bool inBusOff = false;           // set by a bus-off error frame, cleared by a restart
};

// A body (body_sink.h) goes out as the body message set (body_can.h) in classic frames (also
// on an FD link), with its own counters and rate limit.
class SocketCanSink : public PoseSink, public BodySink {
 public:
  static Result<std::unique_ptr<SocketCanSink>> open(const CanSinkOptions& options);
  ~SocketCanSink() override;

  // 0 when sent or skipped by the rate limit, else the negative errno of the first frame
  // that failed (the pose is then dropped and counted).
  int publish(const TrackedPose& pose) override;
  int publishBody(const TrackedBody& body) override;
  std::string name() const override { return "can " + options_.interface; }
  std::string lastError() const override { return lastError_; }
  const CanSinkStats& stats() const { return stats_; }

 private:
  explicit SocketCanSink(CanSinkOptions options) : options_(std::move(options)) {}
  Status connect();
  void drainErrorFrames();
  int sendFrame(const can::Frame& f);
  int sendAll(std::span<const can::Frame> frames, can::Counters& counters);
  void countError(int err);

  CanSinkOptions options_;
  int fd_ = -1;
  CanSinkStats stats_;
  std::string lastError_;
  std::array<can::Counters, 2> counters_{};  // per hand id
  std::array<bool, 2> haveLast_{};
  std::array<std::uint64_t, 2> lastSentNs_{};
  std::array<can::Frame, can::kClassicFramesPerPose> frames_{};
  can::Counters bodyCounters_{};
  bool haveLastBody_ = false;
  std::uint64_t lastBodyNs_ = 0;
  std::array<can::Frame, can::kBodyFrameCount> bodyFrames_{};
};

}  // namespace chromocap::platform
