// output_vm_probe: drives the real sinks against real kernel drivers inside the test VM
// (tests/vm/output/*.sh run it; it is not a unit test). Each subcommand checks what it can
// in-process and exits non-zero with a message on the first failure:
//   can-send <if> <count> <fd> <expected.jsonl>  send poses; write what a decoder must see
//   can-down <if>          link down -> drops counted and publish() returns; up -> resumes
//   can-busoff <if>        a controller's bus-off error frame is counted and reported, a
//                          restart frame clears it, and sending goes on throughout
//   hid <dir>              gadget on dummy_udc: evdev gamepad axes/buttons, mouse, then serve
//                          poses until <dir>/host_done exists; then a host that does not
//                          read must not block us
//   hid-check <host.jsonl> <expected.jsonl> <min>   host client lines == what was sent
//   uinput                 virtual gamepad + mouse on evdev with the right axes and values
#include "chromocap/platform/output/hid_gadget.h"
#include "chromocap/platform/output/hid_report_sink.h"
#include "chromocap/platform/output/input_mapping.h"
#include "chromocap/platform/output/pose_json.h"
#include "chromocap/platform/output/pose_report_codec.h"
#include "chromocap/platform/output/pose_sink_factory.h"
#include "chromocap/platform/output/socketcan_sink.h"
#include "chromocap/platform/output/uinput_sink.h"
#include "test_poses.h"

#include <dirent.h>
#include <fcntl.h>
#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/input.h>
#include <net/if.h>
#include <sys/socket.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

namespace {

using namespace chromocap;
using namespace chromocap::platform;

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "output_vm_probe: FAIL: %s\n", what.c_str());
  std::exit(1);
}
void check(bool ok, const std::string& what) {
  if (!ok) fail(what);
  std::printf("output_vm_probe: ok: %s\n", what.c_str());
}

TrackedPose poseFor(std::uint64_t i) {
  TrackedPose p = test::samplePose(i);
  p.timestampNs = 1'000'000'000ull + i * 20'000'000ull;  // 50 Hz
  p.pose[0] = -100.0f + static_cast<float>(i % 200);
  p.pose[6] = 0.01f * static_cast<float>(i % 100);
  p.found = i % 10 != 9;  // every tenth pose: glove lost
  return p;
}

std::unique_ptr<PoseSink> openOrFail(const std::string& uri) {
  auto s = openPoseSink(uri);
  if (!s) fail(uri + ": " + s.message());
  return std::move(*s);
}

int canSend(const std::string& iface, int count, bool fd, const std::string& expectedPath) {
  auto sink = openOrFail("can:" + iface + "?fd=" + (fd ? "1" : "0"));
  auto* can = dynamic_cast<SocketCanSink*>(sink.get());
  check(can->stats().fdActive == fd, std::string("CAN FD active = ") + (fd ? "1" : "0"));
  std::ofstream out(expectedPath);
  for (int i = 0; i < count; ++i) {
    const TrackedPose p = poseFor(static_cast<std::uint64_t>(i));
    if (sink->publish(p) != 0) fail("publish: " + sink->lastError());
    out << formatPoseJson(p) << '\n';  // the decoder compares within the DBC's steps
    ::usleep(10000);  // a tracker's pace; unpaced, candump's socket buffer overflows under TCG
  }
  check(can->stats().posesSent == static_cast<std::uint64_t>(count), "all poses sent");
  return 0;
}

int canDown(const std::string& iface) {
  auto sink = openOrFail("can:" + iface);
  auto* can = dynamic_cast<SocketCanSink*>(sink.get());
  for (int i = 0; i < 5; ++i) sink->publish(poseFor(static_cast<std::uint64_t>(i)));
  check(can->stats().posesSent == 5, "5 poses sent with the link up");
  if (std::system(("ip link set " + iface + " down").c_str()) != 0) fail("ip link set down");
  for (int i = 5; i < 15; ++i) sink->publish(poseFor(static_cast<std::uint64_t>(i)));
  const CanSinkStats down = can->stats();
  check(down.posesDropped == 10 && down.netDown == 10, "10 poses dropped, ENETDOWN counted");
  check(sink->lastError().find("down") != std::string::npos, "reported: " + sink->lastError());
  if (std::system(("ip link set " + iface + " up").c_str()) != 0) fail("ip link set up");
  for (int i = 15; i < 20; ++i) sink->publish(poseFor(static_cast<std::uint64_t>(i)));
  check(can->stats().posesSent == 10, "sending resumed after the link came back");
  return 0;
}

// vcan has no controller, so nothing raises bus-off on it; a raw socket can still put the
// error frame a controller driver would emit (can_id CAN_ERR_FLAG | class) on the interface,
// and the kernel delivers it to every socket whose error filter asks for that class.
void sendErrorFrame(const std::string& iface, canid_t errorClass) {
  const int s = ::socket(PF_CAN, SOCK_RAW, CAN_RAW);
  if (s < 0) fail("socket(PF_CAN)");
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = static_cast<int>(::if_nametoindex(iface.c_str()));
  if (addr.can_ifindex == 0 || ::bind(s, reinterpret_cast<sockaddr*>(&addr), sizeof addr) < 0) fail("bind " + iface);
  can_frame f{};
  f.can_id = CAN_ERR_FLAG | errorClass;
  f.len = CAN_ERR_DLC;
  if (::write(s, &f, sizeof f) != static_cast<ssize_t>(sizeof f)) fail("write error frame");
  ::close(s);
}

int canBusOff(const std::string& iface) {
  auto sink = openOrFail("can:" + iface);
  auto* can = dynamic_cast<SocketCanSink*>(sink.get());
  for (int i = 0; i < 3; ++i) sink->publish(poseFor(static_cast<std::uint64_t>(i)));
  check(can->stats().posesSent == 3 && can->stats().busOff == 0 && !can->stats().inBusOff, "3 poses, no bus-off");
  sendErrorFrame(iface, CAN_ERR_BUSOFF);
  sink->publish(poseFor(3));  // the sink reads pending error frames before it sends
  check(can->stats().busOff == 1 && can->stats().inBusOff, "bus-off error frame counted");
  check(sink->lastError().find("bus-off") != std::string::npos, "reported: " + sink->lastError());
  check(can->stats().posesSent == 4, "tracking was not blocked: the pose was still offered to the bus");
  sendErrorFrame(iface, CAN_ERR_RESTARTED);
  for (int i = 4; i < 8; ++i) sink->publish(poseFor(static_cast<std::uint64_t>(i)));
  check(!can->stats().inBusOff && can->stats().busOff == 1, "controller restart clears the bus-off state");
  check(can->stats().posesSent == 8, "sending goes on after the restart");
  return 0;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::string s;
  std::getline(in, s);
  return s;
}

// The /dev/input/eventN of the input device whose name contains `name` and which has `evType`.
std::string findEventNode(const std::string& name, int evType) {
  for (int tries = 0; tries < 100; ++tries) {
    for (const auto& e : std::filesystem::directory_iterator("/sys/class/input")) {
      const std::string n = e.path().filename();
      if (n.rfind("event", 0) != 0) continue;
      if (readFile(e.path() / "device/name").find(name) == std::string::npos) continue;
      const int fd = ::open(("/dev/input/" + n).c_str(), O_RDONLY | O_NONBLOCK);
      if (fd < 0) continue;
      unsigned long bits = 0;
      ::ioctl(fd, EVIOCGBIT(0, sizeof bits), &bits);
      ::close(fd);
      if (bits & (1ul << evType)) return "/dev/input/" + n;
    }
    ::usleep(100000);
  }
  fail("no input device '" + name + "' with event type " + std::to_string(evType));
}

bool testBit(const std::vector<unsigned char>& bits, int n) {
  return (bits[static_cast<std::size_t>(n / 8)] >> (n % 8)) & 1;
}

void checkGamepadCaps(int fd) {
  std::vector<unsigned char> abs(ABS_CNT / 8 + 1), keys(KEY_CNT / 8 + 1);
  ::ioctl(fd, EVIOCGBIT(EV_ABS, abs.size()), abs.data());
  ::ioctl(fd, EVIOCGBIT(EV_KEY, keys.size()), keys.data());
  for (int a : {ABS_X, ABS_Y, ABS_Z, ABS_RX, ABS_RY, ABS_RZ, ABS_HAT0X, ABS_HAT0Y}) {
    if (!testBit(abs, a)) fail("gamepad lacks axis " + std::to_string(a));
  }
  for (int b = 0; b < 16; ++b) {
    if (!testBit(keys, BTN_GAMEPAD + b)) fail("gamepad lacks button " + std::to_string(b));
  }
  input_absinfo info{};
  ::ioctl(fd, EVIOCGABS(ABS_X), &info);
  check(info.minimum == -32767 && info.maximum == 32767,
        "gamepad: ABS_X..RZ, hat, 16 buttons; X range -32767..32767");
}

// Publishes `pose` until evdev shows its mapped axes (the host polls at its own pace).
// Every published pose is also logged to `sent` (when given) with a fresh frame number.
void expectAxes(PoseSink& sink, int evfd, TrackedPose pose, const char* what,
                std::ofstream* sent = nullptr) {
  static std::uint64_t frame = 1;
  const GamepadState want = mapGamepad(pose, MappingConfig{});
  for (int i = 0; i < 200; ++i) {
    pose.frame = frame++;
    sink.publish(pose);
    if (sent) *sent << formatPoseJson(hid::quantisePose(pose)) << '\n';
    pollfd p{evfd, POLLIN, 0};
    ::poll(&p, 1, 20);
    input_event ev[64];
    while (::read(evfd, ev, sizeof ev) > 0) {
    }
    input_absinfo x{}, y{}, ry{};
    ::ioctl(evfd, EVIOCGABS(ABS_X), &x);
    ::ioctl(evfd, EVIOCGABS(ABS_Y), &y);
    ::ioctl(evfd, EVIOCGABS(ABS_RY), &ry);
    if (x.value == want.axes[0] && y.value == want.axes[1] && ry.value == want.axes[4]) {
      check(true, std::string(what) + ": evdev ABS_X/Y/RY = " + std::to_string(x.value) + "/" +
                      std::to_string(y.value) + "/" + std::to_string(ry.value));
      return;
    }
  }
  fail(std::string(what) + ": evdev never showed the mapped axes");
}

TrackedPose stickPose(float dx, float dy) {
  TrackedPose p = test::openHand(MappingConfig{}.centreMm + Vec3f(dx, dy, 0));
  return p;
}

int hidServe(const std::string& dir) {
  auto sink = openOrFail("hid:");
  auto* hs = dynamic_cast<HidReportSink*>(sink.get());
  check(true, "gadget created: " + sink->name());
  const std::string gamepad = findEventNode("chromocap", EV_ABS);
  const int evfd = ::open(gamepad.c_str(), O_RDONLY | O_NONBLOCK);
  if (evfd < 0) fail("open " + gamepad);
  checkGamepadCaps(evfd);
  findEventNode("chromocap", EV_REL);
  check(true, "the mouse interface is a relative pointer on evdev");
  std::ofstream expected(dir + "/expected.jsonl");
  expectAxes(*sink, evfd, stickPose(75, -150), "stick half right, full up", &expected);
  TrackedPose lost = stickPose(75, -150);
  lost.found = false;
  expectAxes(*sink, evfd, lost, "glove lost: centred", &expected);
  ::close(evfd);
  std::ofstream(dir + "/gadget_ready").put('1');
  std::uint64_t i = 0;
  for (; i < 20000 && !std::filesystem::exists(dir + "/host_done"); ++i) {
    const TrackedPose p = poseFor(1000 + i);
    sink->publish(p);
    expected << formatPoseJson(hid::quantisePose(p)) << '\n';
    ::usleep(2000);
  }
  expected.flush();
  check(std::filesystem::exists(dir + "/host_done"), "host client finished");
  const auto before = hs->stats().pose;
  for (int k = 0; k < 200; ++k) sink->publish(poseFor(50000 + static_cast<std::uint64_t>(k)));
  const auto after = hs->stats().pose;
  check(after.dropped > before.dropped && after.sent + after.dropped + after.errors ==
                                              before.sent + before.dropped + before.errors + 200,
        "host not reading: 200 publishes returned, " +
            std::to_string(after.dropped - before.dropped) + " dropped and counted");
  std::ofstream(dir + "/gadget_serving").put('1');
  // Serve until the host script removes the gadget-keep file (disappearing-device test).
  for (int k = 0; k < 5000 && std::filesystem::exists(dir + "/keep_gadget"); ++k) {
    sink->publish(poseFor(60000 + static_cast<std::uint64_t>(k)));
    ::usleep(2000);
  }
  sink.reset();
  check(!std::filesystem::exists("/sys/kernel/config/usb_gadget/chromocap"),
        "gadget removed from configfs on teardown");
  return 0;
}

int hidCheck(const std::string& hostPath, const std::string& expectedPath, int minLines) {
  std::map<std::uint64_t, std::string> sent;
  std::ifstream ex(expectedPath);
  for (std::string line; std::getline(ex, line);) {
    const auto pos = line.find(',');
    sent[std::stoull(line.substr(9, pos - 9))] = line;  // {"frame":N,
  }
  std::ifstream host(hostPath);
  int n = 0;
  for (std::string line; std::getline(host, line); ++n) {
    const auto frame = std::stoull(line.substr(9, line.find(',') - 9));
    if (!sent.count(frame)) fail("host read frame " + std::to_string(frame) + " never sent");
    if (sent[frame] != line) fail("frame " + std::to_string(frame) + " differs:\n  sent " +
                                  sent[frame] + "\n  read " + line);
    // f_hid holds one report in flight: the first read may be the one queued before the
    // host started reading. Any later one must be from the serving phase (no backlog).
    if (n > 0 && frame < 1000) fail("stale report (frame " + std::to_string(frame) + ") read");
  }
  check(n >= minLines, std::to_string(n) + " host-read poses equal to the sent ones");
  return 0;
}

int uinput() {
  auto sink = openOrFail("uinput:gamepad,mouse");
  const std::string gamepad = findEventNode("chromocap gamepad", EV_ABS);
  const int evfd = ::open(gamepad.c_str(), O_RDONLY | O_NONBLOCK);
  if (evfd < 0) fail("open " + gamepad);
  checkGamepadCaps(evfd);
  expectAxes(*sink, evfd, stickPose(-150, 75), "uinput stick full left, half down");
  ::close(evfd);
  const std::string mouse = findEventNode("chromocap mouse", EV_REL);
  const int mfd = ::open(mouse.c_str(), O_RDONLY | O_NONBLOCK);
  sink->publish(stickPose(0, 0));
  input_event ev[16];
  while (::read(mfd, ev, sizeof ev) > 0) {
  }
  sink->publish(stickPose(10, 0));  // +10 mm -> +20 counts
  int relX = 0;
  const ssize_t got = ::read(mfd, ev, sizeof ev);
  for (ssize_t k = 0; k < got / static_cast<ssize_t>(sizeof(input_event)); ++k) {
    if (ev[k].type == EV_REL && ev[k].code == REL_X) relX += ev[k].value;
  }
  check(relX == 20, "uinput mouse moved REL_X " + std::to_string(relX));
  ::close(mfd);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  const std::string cmd = argc > 1 ? argv[1] : "";
  if (cmd == "can-send" && argc == 6) {
    return canSend(argv[2], std::atoi(argv[3]), std::string(argv[4]) == "1", argv[5]);
  }
  if (cmd == "can-down" && argc == 3) return canDown(argv[2]);
  if (cmd == "can-busoff" && argc == 3) return canBusOff(argv[2]);
  if (cmd == "hid" && argc == 3) return hidServe(argv[2]);
  if (cmd == "hid-check" && argc == 5) return hidCheck(argv[2], argv[3], std::atoi(argv[4]));
  if (cmd == "uinput" && argc == 2) return uinput();
  std::fprintf(stderr, "usage: output_vm_probe can-send|can-down|can-busoff|hid|hid-check|uinput ...\n");
  return 2;
}
