// The contract between the portable core and the outside world. platform/ implements these
// for V4L2, libcamera, files and recordings (frames in) and for USB HID, CAN, uinput and JSON
// (poses out); the appliance in firmware/ wires one source to one or more sinks.
//
// Error convention (as libcamera and the kernel): 0 on success, a negative errno-style code on
// failure, with the reason available from lastError(). Nothing here throws.
#pragma once

#include "chromocap/image.h"
#include "chromocap/tracked_pose.h"

#include <cstdint>
#include <string>

namespace chromocap {

struct Frame {
  RgbImageView image;            // valid until the next call to FrameSource::next()
  std::uint64_t sequence = 0;    // driver sequence number; gaps are dropped frames
  std::uint64_t timestampNs = 0; // capture time, CLOCK_MONOTONIC where the source has one
};

// Error codes shared by sources and sinks (values follow errno so platform code can pass
// kernel errors straight through).
inline constexpr int kErrAgain = -11;      // EAGAIN: nothing ready (timeout, would block)
inline constexpr int kErrNoDevice = -19;   // ENODEV: the device vanished
inline constexpr int kErrEndOfStream = -61;// ENODATA: a file or recording has no more frames
inline constexpr int kErrInvalid = -22;    // EINVAL: corrupt data, bad configuration

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // Waits up to timeoutMs for the next frame. Returns 0 and fills `out`, or a negative code.
  virtual int next(Frame& out, int timeoutMs) = 0;
  // Human-readable name of the device or file, for messages.
  virtual std::string name() const = 0;
  virtual std::string lastError() const = 0;
};

class PoseSink {
 public:
  virtual ~PoseSink() = default;
  // Must not block the tracker: a sink that cannot send now drops (and counts) the report.
  virtual int publish(const TrackedPose& pose) = 0;
  virtual std::string name() const = 0;
  virtual std::string lastError() const = 0;
};

class Clock {
 public:
  virtual ~Clock() = default;
  virtual std::uint64_t nowNs() const = 0;
};

}  // namespace chromocap
