#include "chromocap/platform/capture/v4l2_output.h"

#include "chromocap/io.h"
#include "v4l2_buffers.h"
#include "v4l2_util.h"

#include <fcntl.h>
#include <poll.h>

#include <cerrno>
#include <cstring>

namespace chromocap::platform {

using v4l2::errnoText;
using v4l2::xioctl;

struct V4l2Output::Buffer : v4l2::MappedBuffer {};

Result<std::unique_ptr<V4l2Output>> V4l2Output::open(const std::string& device,
                                                     const V4l2OutputSettings& settings) {
  if (settings.format != PixelFormat::Rgb24 && settings.format != PixelFormat::Bgr24)
    return Status::error(device + ": output format must be rgb24 or bgr24, not " +
                         std::string(pixelFormatName(settings.format)));
  if (settings.width <= 0 || settings.height <= 0)
    return Status::error(device + ": output size must be positive");
  std::unique_ptr<V4l2Output> out(new V4l2Output());
  out->path_ = device;
  out->fd_ = ::open(device.c_str(), O_RDWR | O_NONBLOCK | O_CLOEXEC);
  if (out->fd_ < 0) return Status::error(device + ": cannot open: " + errnoText(-errno));
  if (Status s = out->configure(settings); !s) return s;
  if (Status s = out->mapBuffers(settings.buffers); !s) return s;
  return out;
}

Status V4l2Output::configure(const V4l2OutputSettings& settings) {
  if (Status s = v4l2::checkStreamingDevice(fd_, path_, V4L2_CAP_VIDEO_OUTPUT, "video output"); !s)
    return s;

  v4l2_format fmt{};
  if (Status s = v4l2::setFormat(fd_, path_, V4L2_BUF_TYPE_VIDEO_OUTPUT, settings.width,
                                 settings.height, settings.format, fmt);
      !s)
    return s;
  // A silently different size or format would show a wrong picture, so refuse it.
  if (v4l2::fromFourcc(fmt.fmt.pix.pixelformat) != settings.format)
    return Status::error(path_ + ": driver replaced output format " +
                         std::string(pixelFormatName(settings.format)));
  if (static_cast<int>(fmt.fmt.pix.width) != settings.width ||
      static_cast<int>(fmt.fmt.pix.height) != settings.height)
    return Status::error(path_ + ": driver chose " + std::to_string(fmt.fmt.pix.width) + "x" +
                         std::to_string(fmt.fmt.pix.height) + " instead of " +
                         std::to_string(settings.width) + "x" + std::to_string(settings.height));
  if (fmt.fmt.pix.field != V4L2_FIELD_NONE) return Status::error(path_ + ": output is not progressive");
  width_ = settings.width;
  height_ = settings.height;
  stride_ = static_cast<int>(fmt.fmt.pix.bytesperline);
  sizeImage_ = fmt.fmt.pix.sizeimage;
  format_ = settings.format;
  if (stride_ < 3 * width_ || sizeImage_ < static_cast<std::uint32_t>(stride_) * static_cast<std::uint32_t>(height_))
    return Status::error(path_ + ": driver reported an inconsistent line or image size");
  return Status::ok();
}

// Buffers are only mapped here; write() queues each one the first time it is filled.
Status V4l2Output::mapBuffers(int count) {
  return v4l2::mapBuffers(fd_, path_, V4L2_BUF_TYPE_VIDEO_OUTPUT, count, sizeImage_, buffers_,
                          [](v4l2_buffer&) { return Status::ok(); });
}

V4l2Output::~V4l2Output() {
  v4l2::releaseStreaming(fd_, V4L2_BUF_TYPE_VIDEO_OUTPUT, streaming_, buffers_);
}

// A buffer never queued yet, else the next one the driver returns (it has been shown).
int V4l2Output::takeBuffer(int timeoutMs, std::uint32_t& index) {
  if (neverQueued_ < buffers_.size()) {
    index = neverQueued_++;
    return 0;
  }
  pollfd p{fd_, POLLOUT, 0};
  int n;
  do {
    n = ::poll(&p, 1, timeoutMs);
  } while (n < 0 && errno == EINTR);
  if (n < 0) {
    error_ = path_ + ": poll: " + errnoText(-errno);
    return kErrInvalid;
  }
  if (n == 0) {
    error_ = path_ + ": the driver returned no buffer within " + std::to_string(timeoutMs) + " ms";
    return kErrAgain;
  }
  v4l2_buffer buf{};
  buf.type = V4L2_BUF_TYPE_VIDEO_OUTPUT;
  buf.memory = V4L2_MEMORY_MMAP;
  const int r = xioctl(fd_, VIDIOC_DQBUF, &buf);
  if (r == -EAGAIN) {
    error_ = path_ + ": poll reported a free buffer but none could be dequeued";
    return kErrAgain;
  }
  if (r == -ENODEV || r == -EIO) {
    error_ = path_ + ": device disconnected (" + errnoText(r) + ")";
    return kErrNoDevice;
  }
  if (r != 0 || buf.index >= buffers_.size()) {
    error_ = path_ + ": VIDIOC_DQBUF: " + errnoText(r != 0 ? r : -EINVAL);
    return kErrInvalid;
  }
  ++stats_.returned;
  index = buf.index;
  return 0;
}

void V4l2Output::fill(const RgbImageView& image, Buffer& buffer) const {
  auto* dst = static_cast<std::uint8_t*>(buffer.data);
  for (int y = 0; y < height_; ++y) {
    const std::uint8_t* src = image.row(y);
    std::uint8_t* line = dst + static_cast<std::ptrdiff_t>(y) * stride_;
    if (format_ == PixelFormat::Rgb24) {
      std::memcpy(line, src, static_cast<std::size_t>(3 * width_));
      continue;
    }
    for (int x = 0; x < width_; ++x) {
      line[3 * x + 0] = src[3 * x + 2];
      line[3 * x + 1] = src[3 * x + 1];
      line[3 * x + 2] = src[3 * x + 0];
    }
  }
}

int V4l2Output::write(const RgbImageView& image, int timeoutMs) {
  if (fd_ < 0) return kErrNoDevice;
  if (image.width != width_ || image.height != height_ || image.data == nullptr) {
    error_ = path_ + ": frame is " + std::to_string(image.width) + "x" + std::to_string(image.height) +
             ", the output was set to " + std::to_string(width_) + "x" + std::to_string(height_);
    return kErrInvalid;
  }
  std::uint32_t index = 0;
  if (int r = takeBuffer(timeoutMs, index); r != 0) return r;
  fill(image, buffers_[index]);
  v4l2_buffer buf{};
  buf.type = V4L2_BUF_TYPE_VIDEO_OUTPUT;
  buf.memory = V4L2_MEMORY_MMAP;
  buf.index = index;
  buf.bytesused = sizeImage_;
  buf.field = V4L2_FIELD_NONE;
  if (int r = xioctl(fd_, VIDIOC_QBUF, &buf); r != 0) {
    error_ = path_ + ": VIDIOC_QBUF: " + errnoText(r);
    return r == -ENODEV ? kErrNoDevice : kErrInvalid;
  }
  ++stats_.written;
  if (!streaming_) {
    int type = V4L2_BUF_TYPE_VIDEO_OUTPUT;
    if (int r = xioctl(fd_, VIDIOC_STREAMON, &type); r != 0) {
      error_ = path_ + ": VIDIOC_STREAMON: " + errnoText(r);
      return kErrInvalid;
    }
    streaming_ = true;
  }
  return 0;
}

}  // namespace chromocap::platform
