// MjpegDecoder::decode on arbitrary bytes (platform/capture/mjpeg_decoder.cpp): a webcam's
// MJPEG frame is outside data. The output is sized from the JPEG header as the V4L2 source
// sizes it from the negotiated format; pictures over 1024x1024 are skipped (memory, not logic).
#include "chromocap/platform/capture/mjpeg_decoder.h"
#include "fuzz_check.h"

#include <turbojpeg.h>

#include <cstdint>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static chromocap::platform::MjpegDecoder decoder;
  static tjhandle header = tjInitDecompress();
  int w = 64, h = 48, subsampling = 0, colourspace = 0;
  if (size > 0 && tjDecompressHeader3(header, const_cast<unsigned char*>(data), static_cast<unsigned long>(size), &w,
                                      &h, &subsampling, &colourspace) != 0) {
    w = 64;  // not even a header: still hand it to the decoder, which must refuse it
    h = 48;
  }
  if (w <= 0 || h <= 0 || w > 1024 || h > 1024) return 0;
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(w) * h * 3);
  const chromocap::platform::RgbOut out{pixels.data(), w, h, w * 3};
  const int rc = decoder.decode(data, size, out);
  if (rc != 0) FUZZ_CHECK(!decoder.lastError().empty());
  return 0;
}
