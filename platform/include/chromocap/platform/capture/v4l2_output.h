// A V4L2 video output device through direct ioctls and mmap streaming: the reverse of
// V4l2Source. Writes RGB images to an output node — an HDMI transmitter, v4l2loopback (a
// virtual webcam other programs read), or vivid's output, whose loop-video control hands the
// frames to vivid's capture node (tests/vm/e2e: simulated glove frames through a real driver).
//
// The ring of driver buffers is allocated at open(); write() converts into a free buffer and
// queues it, so nothing is allocated per frame. The driver consumes queued buffers at its own
// frame rate, so write() waits (bounded) for one to come back once all are queued.
#pragma once

#include "chromocap/image.h"
#include "chromocap/platform/capture/pixel_convert.h"
#include "chromocap/status.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace chromocap::platform {

struct V4l2OutputSettings {
  int width = 640;
  int height = 480;
  PixelFormat format = PixelFormat::Rgb24;  // Rgb24 or Bgr24 (written without colour conversion)
  int buffers = 4;                          // driver buffers in the mmap ring (at least 2)
};

struct V4l2OutputStats {
  std::uint64_t written = 0;   // frames queued to the driver
  std::uint64_t returned = 0;  // buffers the driver handed back (frames it has shown)
};

class V4l2Output {
 public:
  // Opens `device`, sets the format (the driver must accept size and format unchanged, or
  // this fails naming what it chose instead) and maps the buffer ring. Streaming starts at
  // the first write().
  static Result<std::unique_ptr<V4l2Output>> open(const std::string& device,
                                                  const V4l2OutputSettings& settings);
  ~V4l2Output();
  V4l2Output(const V4l2Output&) = delete;
  V4l2Output& operator=(const V4l2Output&) = delete;

  // Queues `image` (its size must be the negotiated one). Waits up to timeoutMs for the
  // driver to return a buffer when all are queued. Returns 0, kErrAgain (no buffer came
  // back in time), kErrNoDevice (unplugged) or kErrInvalid (wrong size, driver error; see
  // lastError()).
  int write(const RgbImageView& image, int timeoutMs);

  int width() const { return width_; }
  int height() const { return height_; }
  const std::string& name() const { return path_; }
  const std::string& lastError() const { return error_; }
  const V4l2OutputStats& stats() const { return stats_; }
  int fd() const { return fd_; }

 private:
  struct Buffer;
  V4l2Output() = default;
  Status configure(const V4l2OutputSettings& settings);
  Status mapBuffers(int count);
  int takeBuffer(int timeoutMs, std::uint32_t& index);
  void fill(const RgbImageView& image, Buffer& buffer) const;

  std::string path_;
  int fd_ = -1;
  bool streaming_ = false;
  std::vector<Buffer> buffers_;
  std::uint32_t neverQueued_ = 0;  // buffers [neverQueued_, size) have not been queued yet
  int width_ = 0, height_ = 0, stride_ = 0;
  std::uint32_t sizeImage_ = 0;
  PixelFormat format_ = PixelFormat::Rgb24;
  V4l2OutputStats stats_;
  std::string error_;
};

}  // namespace chromocap::platform
