#include "chromocap/platform/output/uinput_sink.h"

#include "chromocap/platform/output/usb_ids.h"
#include "unique_fd.h"

#include <fcntl.h>
#include <linux/input.h>
#include <linux/uinput.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>

namespace chromocap::platform {
namespace {

constexpr std::array<int, 6> kAxes{ABS_X, ABS_Y, ABS_Z, ABS_RX, ABS_RY, ABS_RZ};
constexpr int kButtons = 16;
// HID hat value 0..7 (N, NE, .. NW) to HAT0X/HAT0Y, as hid-input's hat table.
constexpr int kHatX[8] = {0, 1, 1, 1, 0, -1, -1, -1};
constexpr int kHatY[8] = {-1, -1, 0, 1, 1, 1, 0, -1};

Status check(int rc, const char* what) {
  return rc < 0 ? Status::error(errnoMessage(std::string("uinput: ") + what, errno))
                : Status::ok();
}

Status setupGamepad(int fd) {
  Status s = check(::ioctl(fd, UI_SET_EVBIT, EV_KEY), "UI_SET_EVBIT EV_KEY");
  if (s) s = check(::ioctl(fd, UI_SET_EVBIT, EV_ABS), "UI_SET_EVBIT EV_ABS");
  for (int b = 0; s && b < kButtons; ++b) {
    s = check(::ioctl(fd, UI_SET_KEYBIT, BTN_GAMEPAD + b), "UI_SET_KEYBIT");
  }
  auto abs = [&](int code, int lo, int hi) {
    if (!s) return;
    s = check(::ioctl(fd, UI_SET_ABSBIT, code), "UI_SET_ABSBIT");
    uinput_abs_setup a{};
    a.code = static_cast<__u16>(code);
    a.absinfo.minimum = lo;
    a.absinfo.maximum = hi;
    if (s) s = check(::ioctl(fd, UI_ABS_SETUP, &a), "UI_ABS_SETUP");
  };
  for (int code : kAxes) abs(code, -32767, 32767);
  abs(ABS_HAT0X, -1, 1);
  abs(ABS_HAT0Y, -1, 1);
  return s;
}

Status setupMouse(int fd) {
  Status s = check(::ioctl(fd, UI_SET_EVBIT, EV_KEY), "UI_SET_EVBIT EV_KEY");
  if (s) s = check(::ioctl(fd, UI_SET_EVBIT, EV_REL), "UI_SET_EVBIT EV_REL");
  for (int code : {BTN_LEFT, BTN_RIGHT, BTN_MIDDLE}) {
    if (s) s = check(::ioctl(fd, UI_SET_KEYBIT, code), "UI_SET_KEYBIT");
  }
  for (int code : {REL_X, REL_Y, REL_WHEEL}) {
    if (s) s = check(::ioctl(fd, UI_SET_RELBIT, code), "UI_SET_RELBIT");
  }
  if (s) s = check(::ioctl(fd, UI_SET_PROPBIT, INPUT_PROP_POINTER), "UI_SET_PROPBIT");
  return s;
}

Result<std::string> create(int fd, const char* name) {
  uinput_setup u{};
  u.id.bustype = BUS_VIRTUAL;
  u.id.vendor = usb::kVendorId;
  u.id.product = usb::kProductId;
  u.id.version = usb::kDeviceBcd;
  std::strncpy(u.name, name, UINPUT_MAX_NAME_SIZE - 1);
  if (Status s = check(::ioctl(fd, UI_DEV_SETUP, &u), "UI_DEV_SETUP"); !s) return s;
  if (Status s = check(::ioctl(fd, UI_DEV_CREATE), "UI_DEV_CREATE"); !s) return s;
  char sys[64] = {};
  if (::ioctl(fd, UI_GET_SYSNAME(sizeof sys), sys) < 0) return std::string();
  return "/sys/class/input/" + std::string(sys);
}

Result<int> openDevice(const UinputOptions& o, Status (*setup)(int), const char* name,
                       std::string& sysfs) {
  UniqueFd fd(::open(o.uinputPath.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC));
  if (!fd.valid()) {
    return Result<int>::error(errnoMessage("uinput: open " + o.uinputPath +
                                               " (uinput module loaded? permission?)",
                                           errno));
  }
  if (Status s = setup(fd.get()); !s) return s;
  auto sys = create(fd.get(), name);
  if (!sys) return sys.status();
  sysfs = *sys;
  return fd.release();
}

}  // namespace

Result<std::unique_ptr<UinputSink>> UinputSink::open(const UinputOptions& o) {
  if (!o.gamepad && !o.mouse) {
    return Result<std::unique_ptr<UinputSink>>::error("uinput: devices: none (gamepad, mouse)");
  }
  std::unique_ptr<UinputSink> sink(new UinputSink(o));
  if (o.gamepad) {
    auto fd = openDevice(o, setupGamepad, "chromocap gamepad", sink->gamepadSys_);
    if (!fd) return fd.status();
    sink->gamepadFd_ = *fd;
  }
  if (o.mouse) {
    auto fd = openDevice(o, setupMouse, "chromocap mouse", sink->mouseSys_);
    if (!fd) return fd.status();
    sink->mouseFd_ = *fd;
  }
  return sink;
}

UinputSink::~UinputSink() {
  for (int fd : {gamepadFd_, mouseFd_}) {
    if (fd < 0) continue;
    ::ioctl(fd, UI_DEV_DESTROY);
    ::close(fd);
  }
}

std::string UinputSink::name() const {
  return std::string("uinput ") + (options_.gamepad ? "gamepad" : "") +
         (options_.gamepad && options_.mouse ? "," : "") + (options_.mouse ? "mouse" : "");
}

namespace {

// Writes a batch of events ending in SYN_REPORT; one write so a device never sees half.
int writeEvents(int fd, const input_event* ev, std::size_t n) {
  const ssize_t bytes = static_cast<ssize_t>(n * sizeof(input_event));
  const ssize_t w = ::write(fd, ev, static_cast<std::size_t>(bytes));
  if (w == bytes) return 0;
  return w < 0 ? -errno : -EIO;
}

input_event event(int type, int code, int value) {
  input_event e{};
  e.type = static_cast<__u16>(type);
  e.code = static_cast<__u16>(code);
  e.value = value;
  return e;
}

}  // namespace

int UinputSink::emitGamepad(const TrackedPose& pose) {
  const GamepadState g = mapGamepad(pose, options_.mapping);
  std::array<input_event, 6 + kButtons + 3> ev;
  std::size_t n = 0;
  for (std::size_t i = 0; i < kAxes.size(); ++i) ev[n++] = event(EV_ABS, kAxes[i], g.axes[i]);
  for (int b = 0; b < kButtons; ++b) {
    ev[n++] = event(EV_KEY, BTN_GAMEPAD + b, (g.buttons >> b) & 1);
  }
  const bool centred = g.hat > 7;
  ev[n++] = event(EV_ABS, ABS_HAT0X, centred ? 0 : kHatX[g.hat]);
  ev[n++] = event(EV_ABS, ABS_HAT0Y, centred ? 0 : kHatY[g.hat]);
  ev[n++] = event(EV_SYN, SYN_REPORT, 0);
  return writeEvents(gamepadFd_, ev.data(), n);
}

int UinputSink::emitMouse(const TrackedPose& pose) {
  const MouseState m = mouseMapper_.map(pose);
  std::array<input_event, 7> ev;
  std::size_t n = 0;
  ev[n++] = event(EV_REL, REL_X, m.dx);
  ev[n++] = event(EV_REL, REL_Y, m.dy);
  ev[n++] = event(EV_REL, REL_WHEEL, m.wheel);
  ev[n++] = event(EV_KEY, BTN_LEFT, m.buttons & 1);
  ev[n++] = event(EV_KEY, BTN_RIGHT, (m.buttons >> 1) & 1);
  ev[n++] = event(EV_KEY, BTN_MIDDLE, (m.buttons >> 2) & 1);
  ev[n++] = event(EV_SYN, SYN_REPORT, 0);
  return writeEvents(mouseFd_, ev.data(), n);
}

int UinputSink::publish(const TrackedPose& pose) {
  int first = 0;
  for (auto [fd, emit] : {std::pair{gamepadFd_, &UinputSink::emitGamepad},
                          std::pair{mouseFd_, &UinputSink::emitMouse}}) {
    if (fd < 0) continue;
    const int rc = (this->*emit)(pose);
    if (rc < 0) {
      ++writeErrors_;
      lastError_ = errnoMessage("uinput: write", -rc);
      if (first == 0) first = rc;
    }
  }
  return first;
}

}  // namespace chromocap::platform
