#include "chromocap/platform/capture/v4l2_source.h"

#include "v4l2_util.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <system_error>

namespace chromocap::platform {

namespace {

std::string text(const __u8* bytes, std::size_t n) {
  const auto* c = reinterpret_cast<const char*>(bytes);
  return std::string(c, strnlen(c, n));
}

// /dev/videoN sorted by N, not as strings (video10 after video9).
int nodeNumber(const std::string& path) {
  const auto pos = path.find_last_not_of("0123456789");
  return pos + 1 < path.size() ? std::stoi(path.substr(pos + 1)) : -1;
}

}  // namespace

std::vector<V4l2DeviceInfo> enumerateV4l2Devices() {
  namespace fs = std::filesystem;
  std::vector<std::string> nodes;
  std::error_code ec;
  // increment(ec), not range-for: a directory that changes under us must not throw.
  for (fs::directory_iterator it("/dev", ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind("video", 0) == 0 && name.size() > 5) nodes.push_back(it->path().string());
  }
  std::sort(nodes.begin(), nodes.end(),
            [](const std::string& a, const std::string& b) { return nodeNumber(a) < nodeNumber(b); });

  std::vector<V4l2DeviceInfo> devices;
  for (const std::string& node : nodes) {
    const int fd = ::open(node.c_str(), O_RDWR | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) continue;
    v4l2_capability cap{};
    const bool ok = v4l2::xioctl(fd, VIDIOC_QUERYCAP, &cap) == 0;
    const std::uint32_t caps = (cap.capabilities & V4L2_CAP_DEVICE_CAPS) ? cap.device_caps : cap.capabilities;
    if (ok && (caps & V4L2_CAP_VIDEO_CAPTURE)) {
      V4l2DeviceInfo info;
      info.path = node;
      info.driver = text(cap.driver, sizeof cap.driver);
      info.card = text(cap.card, sizeof cap.card);
      info.busInfo = text(cap.bus_info, sizeof cap.bus_info);
      for (std::uint32_t i = 0;; ++i) {
        v4l2_fmtdesc desc{};
        desc.index = i;
        desc.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
        if (v4l2::xioctl(fd, VIDIOC_ENUM_FMT, &desc) != 0) break;
        if (auto f = v4l2::fromFourcc(desc.pixelformat);
            f && std::find(info.formats.begin(), info.formats.end(), *f) == info.formats.end())
          info.formats.push_back(*f);
      }
      devices.push_back(std::move(info));
    }
    ::close(fd);
  }
  // Stable names (udev's /dev/v4l/by-id links) for the same nodes.
  ec.clear();
  for (fs::directory_iterator it("/dev/v4l/by-id", ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code linkError;
    const fs::path target = fs::canonical(it->path(), linkError);
    if (linkError) continue;
    for (V4l2DeviceInfo& d : devices)
      if (target == fs::path(d.path)) d.byId.push_back(it->path().string());
  }
  return devices;
}

}  // namespace chromocap::platform
