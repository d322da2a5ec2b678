#include "chromocap/platform/capture/mjpeg_decoder.h"

#include "chromocap/config.h"
#include "chromocap/io.h"

#if CHROMOCAP_HAVE_LIBJPEG
#include <turbojpeg.h>
#endif

namespace chromocap::platform {

#if CHROMOCAP_HAVE_LIBJPEG

MjpegDecoder::MjpegDecoder() : handle_(tjInitDecompress()) {}
MjpegDecoder::~MjpegDecoder() {
  if (handle_) tjDestroy(static_cast<tjhandle>(handle_));
}
bool MjpegDecoder::available() { return true; }

namespace {

// libjpeg-turbo 2.1 can leave a handle in a broken state after an error (a later good frame
// then fails with "Unsupported marker"), so a failed decode gets a fresh handle. Errors are
// rare; the good path allocates nothing.
int fail(void*& handle, std::string& error, std::string message) {
  error = std::move(message);
  if (handle) tjDestroy(static_cast<tjhandle>(handle));
  handle = tjInitDecompress();
  return kErrInvalid;
}

}  // namespace

int MjpegDecoder::decode(const std::uint8_t* jpeg, std::size_t bytes, const RgbOut& out) {
  auto* tj = static_cast<tjhandle>(handle_);
  if (!tj) {
    error_ = "libjpeg-turbo could not start";
    return kErrInvalid;
  }
  // A JPEG starts with SOI (FF D8); anything else is not worth handing to the decoder.
  if (bytes < 4 || jpeg[0] != 0xFF || jpeg[1] != 0xD8) {
    error_ = "MJPEG frame of " + std::to_string(bytes) + " bytes has no JPEG start marker";
    return kErrInvalid;
  }
  int width = 0, height = 0, subsampling = 0, colourspace = 0;
  if (tjDecompressHeader3(tj, jpeg, static_cast<unsigned long>(bytes), &width, &height,
                          &subsampling, &colourspace) != 0)
    return fail(handle_, error_, std::string("MJPEG header: ") + tjGetErrorStr2(tj));
  if (width != out.width || height != out.height) {
    error_ = "MJPEG frame is " + std::to_string(width) + "x" + std::to_string(height) +
             ", expected " + std::to_string(out.width) + "x" + std::to_string(out.height);
    return kErrInvalid;
  }
  // TJFLAG_STOPONWARNING: a truncated frame is an error, not a picture padded with grey.
  if (tjDecompress2(tj, jpeg, static_cast<unsigned long>(bytes), out.data, out.width, out.stride,
                    out.height, TJPF_RGB, TJFLAG_STOPONWARNING | TJFLAG_FASTDCT) != 0)
    return fail(handle_, error_, std::string("MJPEG decode: ") + tjGetErrorStr2(tj));
  return 0;
}

#else

MjpegDecoder::MjpegDecoder() = default;
MjpegDecoder::~MjpegDecoder() = default;
bool MjpegDecoder::available() { return false; }
int MjpegDecoder::decode(const std::uint8_t*, std::size_t, const RgbOut&) {
  error_ = "MJPEG needs libjpeg-turbo, which this build lacks (apt-get install libturbojpeg0-dev)";
  return kErrInvalid;
}

#endif

}  // namespace chromocap::platform
