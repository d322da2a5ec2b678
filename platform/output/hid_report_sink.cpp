#include "chromocap/platform/output/hid_report_sink.h"

#include "chromocap/platform/output/hid_gadget.h"
#include "chromocap/platform/output/pose_report_codec.h"
#include "unique_fd.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>

namespace chromocap::platform {

Result<HidReportWriter> HidReportWriter::open(const std::string& path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return Result<HidReportWriter>::error(errnoMessage("hid: open " + path, errno));
  return HidReportWriter(fd, path);
}

HidReportWriter::HidReportWriter(HidReportWriter&& o) noexcept
    : fd_(std::exchange(o.fd_, -1)), path_(std::move(o.path_)), stats_(o.stats_) {}

HidReportWriter& HidReportWriter::operator=(HidReportWriter&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(o.fd_, -1);
    path_ = std::move(o.path_);
    stats_ = o.stats_;
  }
  return *this;
}

HidReportWriter::~HidReportWriter() {
  if (fd_ >= 0) ::close(fd_);
}

int HidReportWriter::write(std::span<const std::uint8_t> report) {
  const ssize_t n = ::write(fd_, report.data(), report.size());
  if (n == static_cast<ssize_t>(report.size())) {
    ++stats_.sent;
    return 0;
  }
  if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
    ++stats_.dropped;
    return kErrAgain;
  }
  ++stats_.errors;
  return n < 0 ? -errno : kErrInvalid;  // a short write: f_hid's report_length is too small
}

HidReportSink::HidReportSink(std::string name, HidChannels channels, MappingConfig mapping,
                             std::unique_ptr<HidGadget> gadget)
    : name_(std::move(name)),
      channels_(std::move(channels)),
      mapping_(mapping),
      mouseMapper_(mapping),
      gadget_(std::move(gadget)) {}

HidReportSink::~HidReportSink() {
  channels_ = HidChannels{};  // close the /dev/hidgN nodes before the gadget is removed
  gadget_.reset();
}

int HidReportSink::send(std::optional<HidReportWriter>& w, std::span<const std::uint8_t> bytes) {
  if (!w) return 0;
  const int rc = w->write(bytes);
  if (rc < 0 && rc != kErrAgain) {
    lastError_ = errnoMessage("hid: write " + w->path(), -rc);
  }
  return rc;
}

int HidReportSink::sendMouse(const TrackedPose& pose) {
  const MouseState m = mouseMapper_.map(pose);
  if (!pose.found) {
    pendingMouse_ = MouseState{};  // neutral: forget motion that was not sent yet
  } else {
    pendingMouse_.dx += m.dx;
    pendingMouse_.dy += m.dy;
    pendingMouse_.wheel += m.wheel;
  }
  pendingMouse_.buttons = m.buttons;
  const hid::MouseReport r = mouseReportFrom(pendingMouse_);
  const int rc = send(channels_.mouse, {reinterpret_cast<const std::uint8_t*>(&r), sizeof r});
  if (rc == 0) consumeMouseReport(pendingMouse_, r);
  return rc;
}

int HidReportSink::publish(const TrackedPose& pose) {
  int first = 0;
  auto note = [&first](int rc) {
    if (rc < 0 && (first == 0 || first == kErrAgain)) first = rc;
  };
  // Two hands (issue 11): every pose goes out as a vendor report with its hand id; the
  // gamepad, mouse and keyboard follow hand 0 (the left glove, a single-hand set-up's only
  // one), so a second hand never fights the first over the pointer.
  const bool inputs = pose.hand == HandSide::kLeft;
  if (inputs) {
    const hid::GamepadReport g = toReport(mapGamepad(pose, mapping_));
    note(send(channels_.gamepad, {reinterpret_cast<const std::uint8_t*>(&g), sizeof g}));
  }

  if (inputs && channels_.mouse) note(sendMouse(pose));

  // The sequence advances on every attempt, so the host sees drops as gaps.
  const hid::VendorPoseReport pr = hid::packPoseReport(pose, sequence_++);
  note(send(channels_.pose, {reinterpret_cast<const std::uint8_t*>(&pr), sizeof pr}));

  if (inputs && channels_.keyboard) {
    const hid::KeyboardReport k = mapKeyboard(pose, mapping_);
    note(send(channels_.keyboard, {reinterpret_cast<const std::uint8_t*>(&k), sizeof k}));
  }
  return first;
}

HidReportSink::Stats HidReportSink::stats() const {
  Stats s;
  if (channels_.gamepad) s.gamepad = channels_.gamepad->stats();
  if (channels_.mouse) s.mouse = channels_.mouse->stats();
  if (channels_.pose) s.pose = channels_.pose->stats();
  if (channels_.keyboard) s.keyboard = channels_.keyboard->stats();
  s.poseSequence = sequence_;
  return s;
}

}  // namespace chromocap::platform
