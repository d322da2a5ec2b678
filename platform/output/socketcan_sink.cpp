#include "chromocap/platform/output/socketcan_sink.h"

#include "unique_fd.h"

#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <span>

namespace chromocap::platform {

Result<std::unique_ptr<SocketCanSink>> SocketCanSink::open(const CanSinkOptions& o) {
  if (o.interface.empty() || o.interface.size() >= IFNAMSIZ) {
    return Result<std::unique_ptr<SocketCanSink>>::error("can: interface: '" + o.interface +
                                                         "' is not an interface name");
  }
  if (o.baseId + can::kIdSpan - 1 > can::kMaxStandardId) {
    return Result<std::unique_ptr<SocketCanSink>>::error(
        "can: base: " + std::to_string(o.baseId) + " + " + std::to_string(can::kIdSpan - 1) +
        " (the second hand's last message) exceeds the 11-bit ID range (0x7FF)");
  }
  if (!(o.rateHz >= 0.0)) {
    return Result<std::unique_ptr<SocketCanSink>>::error("can: rate: must be >= 0");
  }
  std::unique_ptr<SocketCanSink> sink(new SocketCanSink(o));
  if (Status s = sink->connect(); !s) return s;
  return sink;
}

SocketCanSink::~SocketCanSink() {
  if (fd_ >= 0) ::close(fd_);
}

Status SocketCanSink::connect() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  UniqueFd s(::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW));
  if (!s.valid()) return Status::error(errnoMessage("can: socket(PF_CAN)", errno));
  ifreq ifr{};
  std::strncpy(ifr.ifr_name, options_.interface.c_str(), IFNAMSIZ - 1);
  if (::ioctl(s.get(), SIOCGIFINDEX, &ifr) < 0) {
    return Status::error(errnoMessage("can: interface: '" + options_.interface + "'", errno));
  }
  const int ifindex = ifr.ifr_ifindex;
  stats_.fdActive = false;
  if (options_.fd && ::ioctl(s.get(), SIOCGIFMTU, &ifr) == 0 && ifr.ifr_mtu == CANFD_MTU) {
    const int on = 1;
    stats_.fdActive =
        ::setsockopt(s.get(), SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &on, sizeof on) == 0;
  }
  // Receive no data frames, only the controller's error frames (bus-off and restarts).
  ::setsockopt(s.get(), SOL_CAN_RAW, CAN_RAW_FILTER, nullptr, 0);
  const can_err_mask_t errMask = CAN_ERR_BUSOFF | CAN_ERR_RESTARTED;
  ::setsockopt(s.get(), SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &errMask, sizeof errMask);
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = ifindex;
  if (::bind(s.get(), reinterpret_cast<sockaddr*>(&addr), sizeof addr) < 0) {
    return Status::error(errnoMessage("can: bind " + options_.interface, errno));
  }
  fd_ = s.release();
  return Status::ok();
}

void SocketCanSink::drainErrorFrames() {
  canfd_frame f{};
  for (int i = 0; i < 64; ++i) {  // bounded: never spin on a flood
    const ssize_t n = ::recv(fd_, &f, sizeof f, MSG_DONTWAIT);
    if (n < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK) return;
      continue;  // a pending socket error (ENETDOWN after link down) is reported once here
    }
    if (!(f.can_id & CAN_ERR_FLAG)) continue;
    if (f.can_id & CAN_ERR_BUSOFF) {
      ++stats_.busOff;
      stats_.inBusOff = true;
      lastError_ = "can " + options_.interface + ": bus-off";
    }
    if (f.can_id & CAN_ERR_RESTARTED) stats_.inBusOff = false;
  }
}

void SocketCanSink::countError(int err) {
  switch (err) {
    case ENOBUFS: ++stats_.noBuffers; break;
    case ENETDOWN: ++stats_.netDown; break;
    case ENXIO:
    case ENODEV: ++stats_.noDevice; break;
    default: ++stats_.otherErrors; break;
  }
  lastError_ = errnoMessage("can " + options_.interface + ": send", err) +
               (stats_.inBusOff ? " (bus-off)" : "");
}

int SocketCanSink::sendFrame(const can::Frame& f) {
  ssize_t n;
  if (f.fd) {
    canfd_frame cf{};
    cf.can_id = f.id;
    cf.len = f.length;
    std::memcpy(cf.data, f.data.data(), f.length);
    n = ::send(fd_, &cf, sizeof cf, MSG_DONTWAIT);
    if (n == static_cast<ssize_t>(sizeof cf)) return 0;
  } else {
    can_frame cf{};
    cf.can_id = f.id;
    cf.len = f.length;
    std::memcpy(cf.data, f.data.data(), f.length);
    n = ::send(fd_, &cf, sizeof cf, MSG_DONTWAIT);
    if (n == static_cast<ssize_t>(sizeof cf)) return 0;
  }
  return n < 0 ? -errno : -EIO;
}

int SocketCanSink::publish(const TrackedPose& pose) {
  // Each hand has its own counters and rate limit (its own message block, can_messages.h).
  const std::size_t h = static_cast<std::size_t>(pose.hand) & 1u;
  can::Counters& counters = counters_[h];
  if (options_.rateHz > 0.0 && haveLast_[h] && pose.timestampNs >= lastSentNs_[h] &&
      static_cast<double>(pose.timestampNs - lastSentNs_[h]) < 1e9 / options_.rateHz) {
    ++stats_.posesSkipped;
    return 0;
  }
  haveLast_[h] = true;
  lastSentNs_[h] = pose.timestampNs;
  if (fd_ < 0) {
    if (Status s = connect(); !s) {
      ++stats_.noDevice;
      ++stats_.posesDropped;
      ++counters.dropped;
      ++counters.alive;
      lastError_ = s.message();
      return kErrNoDevice;
    }
  }
  drainErrorFrames();
  std::span<can::Frame> frames;
  if (stats_.fdActive) {
    can::packFd(pose, counters, options_.baseId,
                std::span<can::Frame, can::kFdFramesPerPose>(frames_.data(), 2));
    frames = std::span<can::Frame>(frames_.data(), can::kFdFramesPerPose);
  } else {
    can::packClassic(pose, counters, options_.baseId, frames_);
    frames = frames_;
  }
  return sendAll(frames, counters);
}

// Sends one pose's frames; the first failure drops the rest of the pose (counted).
int SocketCanSink::sendAll(std::span<const can::Frame> frames, can::Counters& counters) {
  ++counters.alive;
  for (const can::Frame& f : frames) {
    const int rc = sendFrame(f);
    if (rc == 0) {
      ++stats_.framesSent;
      continue;
    }
    countError(-rc);
    ++stats_.posesDropped;
    ++counters.dropped;
    if (rc == -ENXIO || rc == -ENODEV) {  // interface unregistered: look it up again later
      ::close(fd_);
      fd_ = -1;
    }
    return rc;
  }
  ++stats_.posesSent;
  return 0;
}

int SocketCanSink::publishBody(const TrackedBody& body) {
  if (options_.rateHz > 0.0 && haveLastBody_ && body.timestampNs >= lastBodyNs_ &&
      static_cast<double>(body.timestampNs - lastBodyNs_) < 1e9 / options_.rateHz) {
    ++stats_.posesSkipped;
    return 0;
  }
  haveLastBody_ = true;
  lastBodyNs_ = body.timestampNs;
  if (fd_ < 0) {
    if (Status s = connect(); !s) {
      ++stats_.noDevice;
      ++stats_.posesDropped;
      ++bodyCounters_.dropped;
      ++bodyCounters_.alive;
      lastError_ = s.message();
      return kErrNoDevice;
    }
  }
  drainErrorFrames();
  can::packBody(body, bodyCounters_, options_.baseId, bodyFrames_);
  return sendAll(bodyFrames_, bodyCounters_);
}

}  // namespace chromocap::platform
