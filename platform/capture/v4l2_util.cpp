#include "v4l2_util.h"

#include <sys/ioctl.h>

#include <cerrno>
#include <cstring>
#include <sstream>

namespace chromocap::platform::v4l2 {

int xioctl(int fd, unsigned long request, void* arg) {
  int r;
  do {
    r = ::ioctl(fd, request, arg);
  } while (r < 0 && errno == EINTR);
  return r < 0 ? -errno : 0;
}

std::string errnoText(int negErrno) { return std::strerror(-negErrno); }

std::optional<PixelFormat> fromFourcc(std::uint32_t fourcc) {
  switch (fourcc) {
    case V4L2_PIX_FMT_YUYV: return PixelFormat::Yuyv;
    case V4L2_PIX_FMT_MJPEG:
    case V4L2_PIX_FMT_JPEG: return PixelFormat::Mjpeg;
    case V4L2_PIX_FMT_NV12: return PixelFormat::Nv12;
    case V4L2_PIX_FMT_GREY: return PixelFormat::Grey;
    case V4L2_PIX_FMT_RGB24: return PixelFormat::Rgb24;
    case V4L2_PIX_FMT_BGR24: return PixelFormat::Bgr24;
    default: return std::nullopt;
  }
}

std::uint32_t toFourcc(PixelFormat format) {
  switch (format) {
    case PixelFormat::Yuyv: return V4L2_PIX_FMT_YUYV;
    case PixelFormat::Mjpeg: return V4L2_PIX_FMT_MJPEG;
    case PixelFormat::Nv12: return V4L2_PIX_FMT_NV12;
    case PixelFormat::Grey: return V4L2_PIX_FMT_GREY;
    case PixelFormat::Rgb24: return V4L2_PIX_FMT_RGB24;
    case PixelFormat::Bgr24: return V4L2_PIX_FMT_BGR24;
  }
  return 0;
}

namespace {

// Sets one control if the device has it; out-of-range values are clamped to the control's
// range (and the clamping is reported) rather than refused.
void setControl(int fd, std::uint32_t id, const char* label, std::int64_t value,
                AppliedSettings& applied) {
  v4l2_queryctrl query{};
  query.id = id;
  if (xioctl(fd, VIDIOC_QUERYCTRL, &query) != 0 || (query.flags & V4L2_CTRL_FLAG_DISABLED)) {
    applied.missing.push_back(label);
    return;
  }
  std::int64_t v = value;
  if (query.type == V4L2_CTRL_TYPE_INTEGER) {
    if (v < query.minimum) v = query.minimum;
    if (v > query.maximum) v = query.maximum;
  }
  v4l2_control control{};
  control.id = id;
  control.value = static_cast<std::int32_t>(v);
  const int r = xioctl(fd, VIDIOC_S_CTRL, &control);
  std::ostringstream text;
  text << label << "=" << v;
  if (v != value) text << " (clamped from " << value << ")";
  if (r != 0) {
    applied.failed.push_back(text.str() + ": " + errnoText(r));
    return;
  }
  applied.applied.push_back(text.str());
}

}  // namespace

void applyControls(int fd, const CaptureSettings& s, AppliedSettings& applied) {
  if (s.lockAuto) {
    setControl(fd, V4L2_CID_AUTO_WHITE_BALANCE, "white_balance_auto", 0, applied);
    setControl(fd, V4L2_CID_EXPOSURE_AUTO, "exposure_auto", V4L2_EXPOSURE_MANUAL, applied);
    setControl(fd, V4L2_CID_AUTOGAIN, "gain_auto", 0, applied);
  }
  if (s.exposure) setControl(fd, V4L2_CID_EXPOSURE_ABSOLUTE, "exposure", *s.exposure, applied);
  if (s.gain) setControl(fd, V4L2_CID_GAIN, "gain", static_cast<std::int64_t>(*s.gain), applied);
  if (s.whiteBalanceKelvin)
    setControl(fd, V4L2_CID_WHITE_BALANCE_TEMPERATURE, "wb", *s.whiteBalanceKelvin, applied);
  if (s.redGain)
    setControl(fd, V4L2_CID_RED_BALANCE, "red_gain", static_cast<std::int64_t>(*s.redGain), applied);
  if (s.blueGain)
    setControl(fd, V4L2_CID_BLUE_BALANCE, "blue_gain", static_cast<std::int64_t>(*s.blueGain), applied);
}

}  // namespace chromocap::platform::v4l2
