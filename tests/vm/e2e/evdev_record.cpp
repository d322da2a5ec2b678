// The host side of the HID gadget as a game sees it: the kernel's HID parser (hid-generic)
// turned the gamepad descriptor into an evdev device. Checks its capabilities, then logs the
// device's state after every report (SYN_REPORT) until it disappears (chromocapd exits and
// removes the gadget). Line format: X Y Z RX RY RZ HAT0X HAT0Y buttons(bit n = BTN_GAMEPAD+n).
#include "e2e_vm_tool.h"

#include <fcntl.h>
#include <linux/input.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

namespace chromocap::e2e {

namespace {

constexpr std::array<int, 8> kAxes = {ABS_X, ABS_Y, ABS_Z, ABS_RX, ABS_RY, ABS_RZ, ABS_HAT0X, ABS_HAT0Y};

std::string firstLine(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string s;
  std::getline(in, s);
  return s;
}

bool testBit(const unsigned char* bits, int n) { return (bits[n / 8] >> (n % 8)) & 1; }

// The event node of the input device named like `name` that reports absolute axes; waits
// (bounded) for the host side to enumerate the gadget.
std::string findGamepad(const std::string& name) {
  for (int tries = 0; tries < 600; ++tries) {
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator("/sys/class/input", ec)) {
      const std::string n = e.path().filename();
      if (n.rfind("event", 0) != 0 || firstLine(e.path() / "device/name").find(name) == std::string::npos)
        continue;
      const int fd = ::open(("/dev/input/" + n).c_str(), O_RDONLY);
      if (fd < 0) continue;
      unsigned long types = 0;
      ::ioctl(fd, EVIOCGBIT(0, sizeof types), &types);
      ::close(fd);
      if (types & (1ul << EV_ABS)) return "/dev/input/" + n;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  fail("no evdev gamepad named '" + name + "' appeared (the HID parser rejected the descriptor?)");
}

void checkCapabilities(int fd, const std::string& node) {
  unsigned char abs[ABS_CNT / 8 + 1] = {}, keys[KEY_CNT / 8 + 1] = {};
  ::ioctl(fd, EVIOCGBIT(EV_ABS, sizeof abs), abs);
  ::ioctl(fd, EVIOCGBIT(EV_KEY, sizeof keys), keys);
  for (int a : kAxes)
    if (!testBit(abs, a)) fail(node + ": the gamepad lacks axis " + std::to_string(a));
  for (int b = 0; b < 16; ++b)
    if (!testBit(keys, BTN_GAMEPAD + b)) fail(node + ": the gamepad lacks button " + std::to_string(b));
  input_absinfo x{};
  ::ioctl(fd, EVIOCGABS(ABS_X), &x);
  check(x.minimum == -32767 && x.maximum == 32767,
        node + ": a gamepad with ABS_X Y Z RX RY RZ, HAT0X/Y and 16 buttons, axes -32767..32767");
}

}  // namespace

int recordGamepad(const std::string& name, const std::string& outPath) {
  const std::string node = findGamepad(name);
  const int fd = ::open(node.c_str(), O_RDONLY);
  if (fd < 0) fail("open " + node);
  checkCapabilities(fd, node);
  std::array<int, kAxes.size()> state{};
  for (std::size_t i = 0; i < kAxes.size(); ++i) {
    input_absinfo info{};
    ::ioctl(fd, EVIOCGABS(kAxes[i]), &info);
    state[i] = info.value;
  }
  unsigned char keys[KEY_CNT / 8 + 1] = {};
  ::ioctl(fd, EVIOCGKEY(sizeof keys), keys);
  unsigned buttons = 0;
  for (int b = 0; b < 16; ++b) buttons |= testBit(keys, BTN_GAMEPAD + b) ? 1u << b : 0u;
  std::FILE* out = std::fopen(outPath.c_str(), "w");
  if (!out) fail("cannot write " + outPath);
  int reports = 0;
  input_event ev[64];
  for (;;) {
    const ssize_t got = ::read(fd, ev, sizeof ev);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) break;  // ENODEV: the gadget was removed
    for (ssize_t k = 0; k < got / static_cast<ssize_t>(sizeof(input_event)); ++k) {
      const input_event& e = ev[k];
      if (e.type == EV_ABS) {
        for (std::size_t i = 0; i < kAxes.size(); ++i)
          if (e.code == kAxes[i]) state[i] = e.value;
      } else if (e.type == EV_KEY && e.code >= BTN_GAMEPAD && e.code < BTN_GAMEPAD + 16) {
        const unsigned bit = 1u << (e.code - BTN_GAMEPAD);
        buttons = e.value ? (buttons | bit) : (buttons & ~bit);
      } else if (e.type == EV_SYN && e.code == SYN_REPORT) {
        for (int v : state) std::fprintf(out, "%d ", v);
        std::fprintf(out, "%u\n", buttons);
        std::fflush(out);
        ++reports;
      }
    }
  }
  std::fclose(out);
  ::close(fd);
  std::printf("e2e_vm_tool: %s gone after %d gamepad reports\n", node.c_str(), reports);
  return 0;
}

}  // namespace chromocap::e2e
