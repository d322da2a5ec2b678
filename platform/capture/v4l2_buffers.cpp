#include "v4l2_buffers.h"

#include "v4l2_util.h"

#include <unistd.h>

#include <cerrno>

namespace chromocap::platform::v4l2 {

Status checkStreamingDevice(int fd, const std::string& path, std::uint32_t capability,
                            const char* kind) {
  v4l2_capability cap{};
  if (int r = xioctl(fd, VIDIOC_QUERYCAP, &cap); r != 0)
    return Status::error(path + ": not a V4L2 device (VIDIOC_QUERYCAP: " + errnoText(r) + ")");
  const std::uint32_t caps = (cap.capabilities & V4L2_CAP_DEVICE_CAPS) ? cap.device_caps : cap.capabilities;
  if (!(caps & capability))
    return Status::error(path + ": not a single-planar " + kind + " device");
  if (!(caps & V4L2_CAP_STREAMING)) return Status::error(path + ": does not support streaming I/O");
  return Status::ok();
}

Status setFormat(int fd, const std::string& path, std::uint32_t type, int width, int height,
                 PixelFormat format, v4l2_format& fmt) {
  fmt = v4l2_format{};
  fmt.type = type;
  fmt.fmt.pix.width = static_cast<std::uint32_t>(width);
  fmt.fmt.pix.height = static_cast<std::uint32_t>(height);
  fmt.fmt.pix.pixelformat = toFourcc(format);
  fmt.fmt.pix.field = V4L2_FIELD_NONE;
  if (int r = xioctl(fd, VIDIOC_S_FMT, &fmt); r != 0)
    return Status::error(path + ": VIDIOC_S_FMT: " + errnoText(r));
  return Status::ok();
}

Result<std::uint32_t> requestBuffers(int fd, const std::string& path, std::uint32_t type, int count) {
  v4l2_requestbuffers req{};
  req.count = static_cast<std::uint32_t>(count < 2 ? 2 : count);
  req.type = type;
  req.memory = V4L2_MEMORY_MMAP;
  if (int r = xioctl(fd, VIDIOC_REQBUFS, &req); r != 0)
    return Status::error(path + ": VIDIOC_REQBUFS: " + errnoText(r));
  if (req.count < 2) return Status::error(path + ": driver granted fewer than 2 buffers");
  return req.count;
}

Status mapBuffer(int fd, const std::string& path, std::uint32_t type, std::uint32_t index,
                 std::uint32_t minLength, v4l2_buffer& buf, MappedBuffer& mapped) {
  buf = v4l2_buffer{};
  buf.type = type;
  buf.memory = V4L2_MEMORY_MMAP;
  buf.index = index;
  if (int r = xioctl(fd, VIDIOC_QUERYBUF, &buf); r != 0)
    return Status::error(path + ": VIDIOC_QUERYBUF: " + errnoText(r));
  if (buf.length < minLength) return Status::error(path + ": driver buffer smaller than a frame");
  mapped.length = buf.length;
  mapped.data = ::mmap(nullptr, buf.length, PROT_READ | PROT_WRITE, MAP_SHARED, fd, buf.m.offset);
  if (mapped.data == MAP_FAILED) return Status::error(path + ": mmap: " + errnoText(-errno));
  return Status::ok();
}

void streamOff(int fd, std::uint32_t type) {
  int t = static_cast<int>(type);
  xioctl(fd, VIDIOC_STREAMOFF, &t);
}

void unmap(MappedBuffer& buffer) {
  if (buffer.data != MAP_FAILED) ::munmap(buffer.data, buffer.length);
  buffer.data = MAP_FAILED;
}

void closeDevice(int fd) {
  if (fd >= 0) ::close(fd);
}

}  // namespace chromocap::platform::v4l2
