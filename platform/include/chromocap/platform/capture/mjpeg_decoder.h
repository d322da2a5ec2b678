// MJPEG frames to RGB888 with libjpeg-turbo. A webcam's MJPEG stream routinely carries a
// truncated or corrupt frame (USB bandwidth, a hot-plug); the contract is that such a frame
// is refused with a message, never decoded into garbage and never a crash. Warnings from
// libjpeg (e.g. "premature end of data", which it would otherwise paper over with grey)
// count as errors.
#pragma once

#include "chromocap/platform/capture/pixel_convert.h"

#include <cstddef>
#include <cstdint>
#include <string>

namespace chromocap::platform {

class MjpegDecoder {
 public:
  MjpegDecoder();
  ~MjpegDecoder();
  MjpegDecoder(const MjpegDecoder&) = delete;
  MjpegDecoder& operator=(const MjpegDecoder&) = delete;

  // True when the build has libjpeg-turbo (CHROMOCAP_HAVE_LIBJPEG).
  static bool available();

  // Decodes one JPEG into `out`, whose size must match the picture's exactly (a camera that
  // changes size mid-stream is a fault). Returns 0, or kErrInvalid with lastError() set.
  int decode(const std::uint8_t* jpeg, std::size_t bytes, const RgbOut& out);
  const std::string& lastError() const { return error_; }

 private:
  void* handle_ = nullptr;  // tjhandle
  std::string error_;
};

}  // namespace chromocap::platform
