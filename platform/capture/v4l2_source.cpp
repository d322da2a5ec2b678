#include "chromocap/platform/capture/v4l2_source.h"

#include "chromocap/platform/capture/mjpeg_decoder.h"
#include "v4l2_buffers.h"
#include "v4l2_util.h"

#include <fcntl.h>
#include <poll.h>

#include <cerrno>
#include <chrono>
#include <sstream>

namespace chromocap::platform {

using v4l2::errnoText;
using v4l2::xioctl;

struct V4l2Source::Buffer : v4l2::MappedBuffer {};

namespace {

// The order in which an unspecified format is chosen: cheapest to convert first.
constexpr PixelFormat kPreference[] = {PixelFormat::Yuyv, PixelFormat::Mjpeg, PixelFormat::Nv12,
                                       PixelFormat::Rgb24, PixelFormat::Bgr24, PixelFormat::Grey};

bool offers(int fd, PixelFormat format) {
  for (std::uint32_t i = 0;; ++i) {
    v4l2_fmtdesc desc{};
    desc.index = i;
    desc.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    if (xioctl(fd, VIDIOC_ENUM_FMT, &desc) != 0) return false;
    if (v4l2::fromFourcc(desc.pixelformat) == format) return true;
  }
}

std::uint64_t timestampNs(const v4l2_buffer& buf) {
  return static_cast<std::uint64_t>(buf.timestamp.tv_sec) * 1'000'000'000ull +
         static_cast<std::uint64_t>(buf.timestamp.tv_usec) * 1000ull;
}

std::uint64_t monotonicNs() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::steady_clock::now().time_since_epoch()).count());
}

}  // namespace

Result<std::unique_ptr<V4l2Source>> V4l2Source::open(const std::string& device,
                                                     const CaptureSettings& settings) {
  std::unique_ptr<V4l2Source> source(new V4l2Source());
  source->path_ = device;
  source->fd_ = ::open(device.c_str(), O_RDWR | O_NONBLOCK | O_CLOEXEC);
  if (source->fd_ < 0)
    return Status::error(device + ": cannot open: " + errnoText(-errno));
  Status configured = source->configure(settings);
  if (!configured) return configured;
  Status started = source->startStreaming(settings.buffers);
  if (!started) return started;
  return source;
}

Status V4l2Source::configure(const CaptureSettings& settings) {
  if (Status s = v4l2::checkStreamingDevice(fd_, path_, V4L2_CAP_VIDEO_CAPTURE, "video capture"); !s)
    return s;

  std::optional<PixelFormat> format = settings.format;
  if (format && !offers(fd_, *format))
    return Status::error(path_ + ": does not offer format " + std::string(pixelFormatName(*format)));
  for (PixelFormat f : kPreference)
    if (!format && offers(fd_, f)) format = f;
  if (!format) return Status::error(path_ + ": offers none of yuyv, mjpeg, nv12, rgb24, bgr24, grey");
  if (*format == PixelFormat::Mjpeg && !MjpegDecoder::available())
    return Status::error(path_ + ": MJPEG needs libjpeg-turbo, which this build lacks");

  v4l2_format fmt{};
  if (Status s = v4l2::setFormat(fd_, path_, V4L2_BUF_TYPE_VIDEO_CAPTURE, settings.width,
                                 settings.height, *format, fmt);
      !s)
    return s;
  if (v4l2::fromFourcc(fmt.fmt.pix.pixelformat) != format)
    return Status::error(path_ + ": driver replaced format " + std::string(pixelFormatName(*format)));
  const int width = static_cast<int>(fmt.fmt.pix.width);
  const int height = static_cast<int>(fmt.fmt.pix.height);
  if (width <= 0 || height <= 0 || width % 2 || height % 2)
    return Status::error(path_ + ": driver chose an unusable size");
  stride_ = static_cast<int>(fmt.fmt.pix.bytesperline);
  applied_.width = width;
  applied_.height = height;
  applied_.format = *format;

  v4l2_streamparm parm{};
  parm.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  if (xioctl(fd_, VIDIOC_G_PARM, &parm) == 0 &&
      (parm.parm.capture.capability & V4L2_CAP_TIMEPERFRAME) && settings.fps > 0) {
    parm.parm.capture.timeperframe.numerator = 1;
    parm.parm.capture.timeperframe.denominator = static_cast<std::uint32_t>(settings.fps);
    if (xioctl(fd_, VIDIOC_S_PARM, &parm) != 0)
      applied_.failed.push_back("fps=" + std::to_string(settings.fps));
  }
  if (xioctl(fd_, VIDIOC_G_PARM, &parm) == 0 && parm.parm.capture.timeperframe.numerator)
    applied_.fps = double(parm.parm.capture.timeperframe.denominator) /
                   parm.parm.capture.timeperframe.numerator;

  v4l2::applyControls(fd_, settings, applied_);
  rgb_ = RgbImage(width, height);
  if (*format == PixelFormat::Mjpeg) jpeg_ = std::make_unique<MjpegDecoder>();
  return Status::ok();
}

Status V4l2Source::startStreaming(int count) {
  // Each buffer goes to the driver as soon as it is mapped, so capture can start at once.
  const auto queue = [this](v4l2_buffer& buf) {
    if (int r = xioctl(fd_, VIDIOC_QBUF, &buf); r != 0)
      return Status::error(path_ + ": VIDIOC_QBUF: " + errnoText(r));
    return Status::ok();
  };
  if (Status s = v4l2::mapBuffers(fd_, path_, V4L2_BUF_TYPE_VIDEO_CAPTURE, count, 0, buffers_, queue); !s)
    return s;
  int type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  if (int r = xioctl(fd_, VIDIOC_STREAMON, &type); r != 0)
    return Status::error(path_ + ": VIDIOC_STREAMON: " + errnoText(r));
  streaming_ = true;
  return Status::ok();
}

V4l2Source::~V4l2Source() {
  v4l2::releaseStreaming(fd_, V4L2_BUF_TYPE_VIDEO_CAPTURE, streaming_, buffers_);
}

int V4l2Source::convert(const Buffer& buffer, std::size_t bytesUsed) {
  const auto* src = static_cast<const std::uint8_t*>(buffer.data);
  const std::size_t bytes = bytesUsed <= buffer.length ? bytesUsed : buffer.length;
  const RgbOut out{rgb_.data(), rgb_.width(), rgb_.height(), 3 * rgb_.width()};
  bool ok = false;
  switch (applied_.format) {
    case PixelFormat::Yuyv: ok = yuyvToRgb(src, bytes, stride_, out); break;
    case PixelFormat::Nv12: ok = nv12ToRgb(src, bytes, stride_, out); break;
    case PixelFormat::Grey: ok = greyToRgb(src, bytes, stride_, out); break;
    case PixelFormat::Rgb24: ok = rgb24ToRgb(src, bytes, stride_, out); break;
    case PixelFormat::Bgr24: ok = bgr24ToRgb(src, bytes, stride_, out); break;
    case PixelFormat::Mjpeg:
      if (jpeg_->decode(src, bytes, out) == 0) return 0;
      error_ = path_ + ": dropped a corrupt frame: " + jpeg_->lastError();
      return kErrInvalid;
  }
  if (ok) return 0;
  error_ = path_ + ": dropped a short frame (" + std::to_string(bytes) + " bytes)";
  return kErrInvalid;
}

int V4l2Source::next(Frame& out, int timeoutMs) {
  if (fd_ < 0) return kErrNoDevice;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeoutMs);
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now()).count();
    pollfd p{fd_, POLLIN, 0};
    const int n = ::poll(&p, 1, left > 0 ? static_cast<int>(left) : 0);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      error_ = path_ + ": poll: " + errnoText(-errno);
      return kErrInvalid;
    }
    if (n == 0) {
      error_ = path_ + ": no frame within " + std::to_string(timeoutMs) + " ms";
      return kErrAgain;
    }
    v4l2_buffer buf{};
    buf.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    buf.memory = V4L2_MEMORY_MMAP;
    const int r = xioctl(fd_, VIDIOC_DQBUF, &buf);
    if (r == -EAGAIN) continue;
    // Unplug: the node is gone (ENODEV), or poll reports an error with nothing to dequeue.
    if (r == -ENODEV || r == -EIO || (r != 0 && (p.revents & (POLLERR | POLLHUP)))) {
      error_ = path_ + ": device disconnected (" + errnoText(r) + ")";
      return kErrNoDevice;
    }
    if (r != 0) {
      error_ = path_ + ": VIDIOC_DQBUF: " + errnoText(r);
      return kErrInvalid;
    }
    if (haveSequence_ && buf.sequence > lastSequence_ + 1) stats_.dropped += buf.sequence - lastSequence_ - 1;
    haveSequence_ = true;
    lastSequence_ = buf.sequence;
    int converted = kErrInvalid;
    if (buf.flags & V4L2_BUF_FLAG_ERROR) {
      ++stats_.driverErrors;
      error_ = path_ + ": driver flagged a buffer as corrupt";
    } else if (buf.index < buffers_.size()) {
      converted = convert(buffers_[buf.index], buf.bytesused);
      if (converted != 0) ++stats_.corrupt;
    }
    // QBUF rewrites the struct, so keep what the frame needs first.
    const std::uint32_t sequence = buf.sequence;
    const bool monotonic = (buf.flags & V4L2_BUF_FLAG_TIMESTAMP_MASK) == V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC;
    const std::uint64_t stamp = monotonic ? timestampNs(buf) : monotonicNs();
    // The pixels are copied out; hand the buffer straight back to the driver.
    if (int q = xioctl(fd_, VIDIOC_QBUF, &buf); q != 0) {
      error_ = path_ + ": VIDIOC_QBUF: " + errnoText(q);
      return q == -ENODEV ? kErrNoDevice : kErrInvalid;
    }
    if (converted != 0) continue;
    out.image = rgb_.view();
    out.sequence = sequence;
    out.timestampNs = stamp;
    ++stats_.delivered;
    return 0;
  }
}

}  // namespace chromocap::platform
