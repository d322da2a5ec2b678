// Setting up and tearing down memory-mapped streaming I/O (V4L2_MEMORY_MMAP): the steps the
// capture source and the output share, with the same messages for both. Private to
// platform/capture.
#pragma once

#include "chromocap/platform/capture/pixel_convert.h"
#include "chromocap/status.h"

#include <linux/videodev2.h>
#include <sys/mman.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

namespace chromocap::platform::v4l2 {

// VIDIOC_QUERYCAP: refuses a node that is not a V4L2 device, lacks `capability`
// (V4L2_CAP_VIDEO_CAPTURE or V4L2_CAP_VIDEO_OUTPUT, called `kind` in the message: "video
// capture", "video output") or lacks streaming I/O.
Status checkStreamingDevice(int fd, const std::string& path, std::uint32_t capability,
                            const char* kind);

// VIDIOC_S_FMT for a progressive single-planar `type` of width x height in `format`; `fmt` then
// holds what the driver chose, which the caller checks against what it needs.
Status setFormat(int fd, const std::string& path, std::uint32_t type, int width, int height,
                 PixelFormat format, v4l2_format& fmt);

// One driver buffer mapped into this process; `data` is MAP_FAILED until it is mapped.
struct MappedBuffer {
  void* data = MAP_FAILED;
  std::size_t length = 0;
};

// VIDIOC_REQBUFS for `count` memory-mapped buffers of `type` (at least 2 are asked for); returns
// how many the driver granted, and refuses fewer than 2. Messages begin with `path`.
Result<std::uint32_t> requestBuffers(int fd, const std::string& path, std::uint32_t type, int count);

// VIDIOC_QUERYBUF for buffer `index` of `type`, then its mmap into `mapped`. A buffer shorter than
// `minLength` bytes is refused before it is mapped. On success `buf` describes the buffer, ready
// for VIDIOC_QBUF.
Status mapBuffer(int fd, const std::string& path, std::uint32_t type, std::uint32_t index,
                 std::uint32_t minLength, v4l2_buffer& buf, MappedBuffer& mapped);

// Requests and maps every buffer: `buffers` is resized to the granted count and `onMapped(buf)`
// runs after each mapping (the capture source queues the buffer there). Stops at the first error;
// whatever was mapped stays in `buffers` for releaseStreaming().
template <class Buffer, class OnMapped>
Status mapBuffers(int fd, const std::string& path, std::uint32_t type, int count,
                  std::uint32_t minLength, std::vector<Buffer>& buffers, OnMapped&& onMapped) {
  static_assert(std::is_base_of_v<MappedBuffer, Buffer>);
  Result<std::uint32_t> granted = requestBuffers(fd, path, type, count);
  if (!granted) return granted.status();
  buffers.resize(*granted);
  for (std::uint32_t i = 0; i < *granted; ++i) {
    v4l2_buffer buf{};
    if (Status s = mapBuffer(fd, path, type, i, minLength, buf, buffers[i]); !s) return s;
    if (Status s = onMapped(buf); !s) return s;
  }
  return Status::ok();
}

// VIDIOC_STREAMOFF; the result is ignored (this runs on the way out).
void streamOff(int fd, std::uint32_t type);
// munmap when mapped.
void unmap(MappedBuffer& buffer);
// ::close when fd >= 0.
void closeDevice(int fd);

// The end of a streaming device's life, in this order: VIDIOC_STREAMOFF when `streaming`, every
// mapped buffer unmapped, the node closed when open.
template <class Buffer>
void releaseStreaming(int fd, std::uint32_t type, bool streaming, std::vector<Buffer>& buffers) {
  static_assert(std::is_base_of_v<MappedBuffer, Buffer>);
  if (streaming) streamOff(fd, type);
  for (MappedBuffer& b : buffers) unmap(b);
  closeDevice(fd);
}

}  // namespace chromocap::platform::v4l2
