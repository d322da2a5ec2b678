// A V4L2 capture device through direct ioctls and mmap streaming (no libv4l). Negotiates
// size, pixel format and frame rate, locks the automatic controls (§6.1.2), converts each
// frame into one RGB buffer it owns, and uses the driver's sequence numbers to count dropped
// frames. An unplugged device makes next() return kErrNoDevice; wrap the source in a
// ReconnectingSource to reopen it when it returns.
#pragma once

#include "chromocap/io.h"
#include "chromocap/platform/capture/capture_settings.h"
#include "chromocap/status.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace chromocap::platform {

class MjpegDecoder;

struct V4l2DeviceInfo {
  std::string path;                  // /dev/videoN
  std::vector<std::string> byId;     // /dev/v4l/by-id/... links that resolve to it
  std::string driver, card, busInfo;
  std::vector<PixelFormat> formats;  // the capture formats chromocap can convert
};

// Every video-capture node, in /dev/videoN order. Nodes that cannot be opened are skipped.
std::vector<V4l2DeviceInfo> enumerateV4l2Devices();

struct CaptureStats {
  std::uint64_t delivered = 0;      // frames returned by next()
  std::uint64_t dropped = 0;        // gaps in the driver's sequence numbers
  std::uint64_t corrupt = 0;        // MJPEG frames that did not decode, short buffers
  std::uint64_t driverErrors = 0;   // buffers the driver flagged V4L2_BUF_FLAG_ERROR
};

class V4l2Source final : public FrameSource, public CaptureInfo {
 public:
  // Opens `device` (a /dev/videoN or /dev/v4l/by-id path), configures it and starts streaming.
  static Result<std::unique_ptr<V4l2Source>> open(const std::string& device,
                                                  const CaptureSettings& settings);
  ~V4l2Source() override;

  // Waits up to timeoutMs. Corrupt frames are dropped and counted, and the wait goes on for
  // the rest of the timeout. Returns 0, kErrAgain (timeout), kErrNoDevice (unplugged) or
  // kErrInvalid (an unexpected driver error).
  int next(Frame& out, int timeoutMs) override;
  std::string name() const override { return path_; }
  std::string lastError() const override { return error_; }

  const AppliedSettings& applied() const override { return applied_; }
  const CaptureStats& stats() const { return stats_; }
  int fd() const { return fd_; }

 private:
  struct Buffer;
  V4l2Source() = default;
  Status configure(const CaptureSettings& settings);
  Status startStreaming(int count);
  int convert(const Buffer& buffer, std::size_t bytesUsed);

  std::string path_;
  int fd_ = -1;
  bool streaming_ = false;
  std::vector<Buffer> buffers_;
  int stride_ = 0;  // the driver's bytesperline
  RgbImage rgb_;
  std::unique_ptr<MjpegDecoder> jpeg_;
  AppliedSettings applied_;
  CaptureStats stats_;
  std::string error_;
  bool haveSequence_ = false;
  std::uint32_t lastSequence_ = 0;
};

}  // namespace chromocap::platform
