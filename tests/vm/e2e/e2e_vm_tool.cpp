// e2e_vm_tool: see e2e_vm_tool.h. Usage:
//   loop <capture-node> <0|1>
//        select vivid's HDMI input, turn the OSD text off and the Loop Video control off/on
//   play <output-node> <frames-dir> <hold-ms> <ready-file>
//        write the PNG frames to vivid's HDMI output, each held hold-ms, cycling, until killed
//   grab <capture-node> <frames-dir> <count> <looped|unlooped>
//        capture <count> frames; looped: each must equal one of the written frames pixel for
//        pixel; unlooped: none may (the comparison can fail)
//   record-gamepad <device-name> <out-file>
//        check the evdev gamepad's axes and buttons, then log its state after every report
//        until the device disappears
//   check-host <tracker.jsonl> <host.jsonl> <client-stderr> <n>
//        the n host-read vendor reports == tracker; the client's sequence-gap count agrees
//   check-evdev <tracker.jsonl> <evdev.log> <min>     evdev states == the tracker's mapping
//   check-track <tracker.jsonl> <truth.jsonl> <min-found-fraction> <max-wrist-error-px>
#include "e2e_vm_tool.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>

namespace chromocap::e2e {

void fail(const std::string& what) {
  std::fprintf(stderr, "e2e_vm_tool: FAIL: %s\n", what.c_str());
  std::exit(1);
}

void check(bool ok, const std::string& what) {
  if (!ok) fail(what);
  std::printf("e2e_vm_tool: ok: %s\n", what.c_str());
}

namespace {

float number(const nlohmann::json& v) {
  return v.is_null() ? std::numeric_limits<float>::quiet_NaN() : v.get<float>();
}

TrackedPose poseFromJson(const nlohmann::json& j) {
  TrackedPose p;
  p.frame = j.at("frame").get<std::uint64_t>();
  p.timestampNs = j.at("timestampNs").get<std::uint64_t>();
  p.found = j.at("found").get<bool>();
  p.confidence = number(j.at("confidence"));
  const auto& dofs = j.at("dofs");
  if (dofs.size() != kDofCount) fail("a pose line has " + std::to_string(dofs.size()) + " dofs");
  for (int i = 0; i < kDofCount; ++i) p.pose[i] = number(dofs[static_cast<std::size_t>(i)]);
  const auto& j3 = j.at("joints3");
  const auto& j2 = j.at("joints2");
  if (j3.size() != kJointCount || j2.size() != kJointCount) fail("a pose line has the wrong joint count");
  for (std::size_t k = 0; k < kJointCount; ++k) {
    p.joints3[k] = Vec3f(number(j3[k][0]), number(j3[k][1]), number(j3[k][2]));
    p.joints2[k] = Vec2f(number(j2[k][0]), number(j2[k][1]));
  }
  return p;
}

}  // namespace

std::vector<std::string> readLines(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail("cannot read " + path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines.push_back(line);
  return lines;
}

std::vector<TrackedPose> readPoseLines(const std::string& path) {
  std::vector<TrackedPose> poses;
  for (const std::string& line : readLines(path)) {
    const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded()) fail(path + ": not JSON: " + line);
    poses.push_back(poseFromJson(j));
  }
  return poses;
}

}  // namespace chromocap::e2e

int main(int argc, char** argv) {
  using namespace chromocap::e2e;
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  const std::string cmd = argc > 1 ? argv[1] : "";
  if (cmd == "loop" && argc == 4) return setLoop(argv[2], std::string(argv[3]) == "1");
  if (cmd == "play" && argc == 6) return play(argv[2], argv[3], std::atoi(argv[4]), argv[5]);
  if (cmd == "grab" && argc == 6) return grab(argv[2], argv[3], std::atoi(argv[4]), std::string(argv[5]) == "looped");
  if (cmd == "record-gamepad" && argc == 4) return recordGamepad(argv[2], argv[3]);
  if (cmd == "check-host" && argc == 6) return checkHostReads(argv[2], argv[3], argv[4], std::atoi(argv[5]));
  if (cmd == "check-evdev" && argc == 5) return checkEvdev(argv[2], argv[3], std::atoi(argv[4]));
  if (cmd == "check-hidraw" && argc == 5) return checkHidrawGamepad(argv[2], argv[3], std::atoi(argv[4]));
  if (cmd == "check-track" && argc == 6)
    return checkTracking(argv[2], argv[3], std::atof(argv[4]), std::atof(argv[5]));
  std::fprintf(stderr, "usage: e2e_vm_tool loop|play|grab|record-gamepad|check-host|check-evdev|check-hidraw|check-track ...\n");
  return 2;
}
