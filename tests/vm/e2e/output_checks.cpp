// The end-to-end comparisons: the tracker's own output (chromocapd's json: sink) is the
// reference; what the USB host read back and what evdev showed must be derived from it, and
// the reference itself must be a real tracking result of the simulated frames.
#include "e2e_vm_tool.h"

#include "chromocap/platform/output/input_mapping.h"
#include "chromocap/platform/output/pose_json.h"
#include "chromocap/platform/output/pose_report_codec.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>

namespace chromocap::e2e {

namespace {

// chromocap-host's closing line: "chromocap-host: N reports, M missed (sequence gaps), ...".
bool readClientSummary(const std::string& path, long& reports, long& missed) {
  for (const std::string& line : readLines(path))
    if (std::sscanf(line.c_str(), "chromocap-host: %ld reports, %ld missed", &reports, &missed) == 2) return true;
  return false;
}

}  // namespace

// Every vendor report the libusb host client read must be, byte for byte in its JSON form,
// the tracker's pose of the same frame after the report's fixed-point quantisation; frames
// arrive in order, and `expectedReads` of them arrive. The gadget numbers its reports by
// publish (one per tracked frame), so the sequence gaps the client counted must be exactly
// the tracker's frames it did not read between its first and last report.
int checkHostReads(const std::string& trackerPath, const std::string& hostPath, const std::string& clientLog,
                   int expectedReads) {
  std::map<std::uint64_t, std::size_t> indexOf;
  const std::vector<TrackedPose> poses = readPoseLines(trackerPath);
  for (std::size_t i = 0; i < poses.size(); ++i) indexOf[poses[i].frame] = i;
  if (indexOf.size() != poses.size()) fail("the tracker output a frame number twice");
  std::size_t first = 0, last = 0;
  int n = 0, found = 0;
  for (const std::string& line : readLines(hostPath)) {
    const std::uint64_t frame = nlohmann::json::parse(line).at("frame").get<std::uint64_t>();
    const auto it = indexOf.find(frame);
    if (it == indexOf.end()) fail("host read frame " + std::to_string(frame) + ", which the tracker never output");
    if (n > 0 && it->second <= last) fail("host read frame " + std::to_string(frame) + " out of order");
    const TrackedPose& pose = poses[it->second];
    const std::string want = platform::formatPoseJson(platform::hid::quantisePose(pose));
    if (line != want) fail("frame " + std::to_string(frame) + " differs:\n  tracker " + want + "\n  host    " + line);
    if (n == 0) first = it->second;
    last = it->second;
    found += pose.found;
    ++n;
  }
  check(n == expectedReads, std::to_string(n) + " vendor reports read by chromocap-host equal the tracker's poses (" +
                                std::to_string(found) + " with the glove found)");
  long reports = -1, missed = -1;
  if (!readClientSummary(clientLog, reports, missed)) fail("no summary line from chromocap-host in " + clientLog);
  const long unread = static_cast<long>(last - first + 1) - n;
  check(reports == n && missed == unread, "report sequence numbers: the client counted " + std::to_string(missed) +
                                              " gaps, the tracker published " + std::to_string(unread) +
                                              " poses between them that the client did not read");
  return 0;
}

namespace {

struct EvdevState {
  std::array<int, 6> axes{};
  int hatX = 0, hatY = 0;
  unsigned buttons = 0;
};

// hid-input's hat mapping (0 = N, clockwise; outside 0..7 = centred) onto ABS_HAT0X/Y.
void hatToAxes(std::uint8_t hat, int& x, int& y) {
  static constexpr int kX[8] = {0, 1, 1, 1, 0, -1, -1, -1};
  static constexpr int kY[8] = {-1, -1, 0, 1, 1, 1, 0, -1};
  x = hat < 8 ? kX[hat] : 0;
  y = hat < 8 ? kY[hat] : 0;
}

// hid-input gives gamepad axes a fuzz of (max - min) >> 8 = 255 and the input core smooths
// changes smaller than twice the fuzz toward the previous value, so an axis may lag the
// report by less than 255 counts (0.8 % of full scale). Buttons and the hat are exact.
constexpr int kAxisFuzz = 255;

bool matches(const EvdevState& e, const platform::GamepadState& g) {
  int hx = 0, hy = 0;
  hatToAxes(g.hat, hx, hy);
  if (e.buttons != g.buttons || e.hatX != hx || e.hatY != hy) return false;
  for (std::size_t i = 0; i < 6; ++i)
    if (std::abs(e.axes[i] - g.axes[i]) > kAxisFuzz) return false;
  return true;
}

}  // namespace

// Every evdev report must be the gamepad mapping (input_mapping.h) of a tracked pose, in the
// tracker's order (reports the host did not poll in time are dropped by the gadget, never
// reordered), and the glove must show as tracked (button 16) in at least `minTracked`.
int checkEvdev(const std::string& trackerPath, const std::string& evdevPath, int minTracked) {
  std::vector<platform::GamepadState> mapped;
  for (const TrackedPose& p : readPoseLines(trackerPath)) mapped.push_back(platform::mapGamepad(p, {}));
  std::vector<EvdevState> seen;
  for (const std::string& line : readLines(evdevPath)) {
    EvdevState e;
    std::istringstream in(line);
    for (int& a : e.axes) in >> a;
    in >> e.hatX >> e.hatY >> e.buttons;
    if (!in) fail("malformed evdev log line: " + line);
    seen.push_back(e);
  }
  // When the gadget goes away the input core releases every pressed button (one last report
  // with the axes unchanged); that one is the disconnect, not a pose.
  if (seen.size() >= 2 && seen.back().buttons == 0 && seen.back().axes == seen[seen.size() - 2].axes)
    seen.pop_back();
  std::size_t next = 0;
  int states = 0, tracked = 0;
  for (const EvdevState& e : seen) {
    std::string line;
    for (int a : e.axes) line += std::to_string(a) + " ";
    line += std::to_string(e.hatX) + " " + std::to_string(e.hatY) + " " + std::to_string(e.buttons);
    std::size_t k = next;
    while (k < mapped.size() && !matches(e, mapped[k])) ++k;
    if (k == mapped.size()) fail("evdev state " + std::to_string(states) + " (" + line + ") is no later tracked pose's mapping");
    next = k + 1;
    tracked += (e.buttons >> platform::button::kTracked) & 1;
    ++states;
  }
  check(tracked >= minTracked, std::to_string(states) + " evdev gamepad reports are the mapping of tracked poses, in order; " +
                                   std::to_string(tracked) + " show the glove tracked");
  return 0;
}

// The tracker must have found the glove in most frames, and each found wrist must lie, in
// the image, near the true wrist of one of the simulated frames (the captured frame is one of
// them, but which one depends on timing, so the nearest is taken; the 2-D wrist is what v0
// gets right to a few pixels, its depth is off by centimetres). vivid's own test pattern or
// noise, or a tracker answering a fixed pose, fails this.
int checkTracking(const std::string& trackerPath, const std::string& truthPath, double minFoundFraction,
                  double maxWristErrorPx) {
  std::vector<Vec2f> truth;
  for (const std::string& line : readLines(truthPath)) {
    const auto w = nlohmann::json::parse(line).at("joints2").at(0);
    truth.emplace_back(w[0].get<float>(), w[1].get<float>());
  }
  const std::vector<TrackedPose> poses = readPoseLines(trackerPath);
  if (poses.empty() || truth.empty()) fail("no tracked poses or no truth");
  int found = 0, near = 0;
  std::vector<double> errors;
  std::set<std::vector<float>> distinct;
  for (const TrackedPose& p : poses) {
    if (!p.found) continue;
    ++found;
    double best = 1e9;
    for (const Vec2f& t : truth) best = std::min(best, static_cast<double>((p.joints2[0] - t).norm()));
    errors.push_back(best);
    near += best <= maxWristErrorPx;
    distinct.insert(std::vector<float>(p.pose.data(), p.pose.data() + kDofCount));
  }
  std::sort(errors.begin(), errors.end());
  const double median = errors.empty() ? 0 : errors[errors.size() / 2];
  std::printf("e2e_vm_tool: %d of %zu frames found, 2-D wrist error to the nearest true wrist: median %.1f px, max %.1f px\n",
              found, poses.size(), median, errors.empty() ? 0 : errors.back());
  check(found >= minFoundFraction * static_cast<double>(poses.size()),
        "glove found in " + std::to_string(found) + " of " + std::to_string(poses.size()) + " frames");
  check(near >= 0.9 * found, std::to_string(near) + " of " + std::to_string(found) + " found wrists within " +
                                 std::to_string(static_cast<int>(maxWristErrorPx)) + " px of a true wrist");
  check(distinct.size() >= 3, std::to_string(distinct.size()) + " distinct tracked poses (the picture moves)");
  return 0;
}

}  // namespace chromocap::e2e

namespace chromocap::e2e {

// The gamepad's raw reports as a host program reads them from its hidraw node (report ID
// first, GamepadReport's packed layout): each must be toReport(mapGamepad()) of a tracked
// pose, in tracker order (the host may miss reports, never reorder or invent them); the file
// holds whole reports only, at least `minReports` of them. Report ID, buttons and hat must be
// equal; each axis within one count, because the reference poses come back from JSON text
// (pose_json.h's printed precision), which can move a value across a rounding boundary.
int checkHidrawGamepad(const std::string& trackerPath, const std::string& rawPath, int minReports) {
  std::vector<platform::hid::GamepadReport> mapped;
  for (const TrackedPose& p : readPoseLines(trackerPath)) mapped.push_back(platform::toReport(platform::mapGamepad(p, {})));
  std::ifstream in(rawPath, std::ios::binary);
  if (!in) fail("cannot read " + rawPath);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  constexpr std::size_t kSize = sizeof(platform::hid::GamepadReport);
  if (bytes.size() % kSize != 0) fail(rawPath + ": " + std::to_string(bytes.size()) + " bytes is no whole number of reports");
  const auto near = [](const platform::hid::GamepadReport& a, const platform::hid::GamepadReport& b) {
    for (int i = 0; i < 6; ++i)
      if (std::abs(a.axes[i] - b.axes[i]) > 1) return false;
    return a.reportId == b.reportId && a.buttons == b.buttons && a.hat == b.hat;
  };
  std::size_t next = 0;
  int reports = 0, tracked = 0;
  for (std::size_t off = 0; off < bytes.size(); off += kSize, ++reports) {
    platform::hid::GamepadReport seen;
    std::memcpy(&seen, bytes.data() + off, kSize);
    std::size_t k = next;
    while (k < mapped.size() && !near(seen, mapped[k])) ++k;
    if (k == mapped.size()) fail("hidraw gamepad report " + std::to_string(reports) + " is no later tracked pose's report");
    next = k + 1;
    tracked += (mapped[k].buttons >> platform::button::kTracked) & 1;
  }
  check(reports >= minReports, std::to_string(reports) + " raw hidraw gamepad reports are the reports of tracked poses, in order; " +
                                   std::to_string(tracked) + " show the glove tracked");
  return 0;
}

}  // namespace chromocap::e2e
