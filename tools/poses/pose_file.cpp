#include "pose_file.h"

#include "chromocap/hand_model.h"

#include <charconv>
#include <cmath>
#include <numbers>
#include <sstream>

namespace chromocap::poses {
namespace {

constexpr float kDeg = std::numbers::pi_v<float> / 180.0f;

std::string at(std::string_view source, int line, const std::string& what) {
  return std::string(source) + ":" + std::to_string(line) + ": " + what;
}

std::vector<std::string_view> tokens(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

bool toFloat(std::string_view s, float& v) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(v);
}

}  // namespace

const std::array<std::string, 20>& fingerDofNames() {
  static const std::array<std::string, 20> names = [] {
    const char* fingers[] = {"thumb", "index", "middle", "ring", "little"};
    const char* thumbJoints[] = {"cmc_flex", "cmc_abd", "mcp_flex", "ip_flex"};
    const char* joints[] = {"mcp_flex", "mcp_abd", "pip_flex", "dip_flex"};
    std::array<std::string, 20> n;
    for (int f = 0; f < kFingerCount; ++f)
      for (int j = 0; j < 4; ++j)
        n[static_cast<std::size_t>(4 * f + j)] =
            std::string(fingers[f]) + "_" + (f == 0 ? thumbJoints[j] : joints[j]);
    return n;
  }();
  return names;
}

Result<PoseFile> parsePoseFile(std::string_view text, std::string_view source) {
  static const HandModel limits = HandModel::create();
  PoseFile file;
  int lineNo = 0, columns = 0;
  bool magic = false;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++lineNo;
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    const std::vector<std::string_view> t = tokens(line);
    if (t.empty()) {
      if (end == text.size()) break;
      continue;
    }
    if (!magic) {
      if (t.size() != 2 || t[0] != "chromocap-poses")
        return Result<PoseFile>::error(at(source, lineNo, "expected 'chromocap-poses 1' first"));
      if (t[1] != "1")
        return Result<PoseFile>::error(at(source, lineNo, "unsupported version " + std::string(t[1]) + " (this build reads 1)"));
      magic = true;
    } else if (columns == 0 && t[0] == "fps") {
      if (t.size() != 2 || !toFloat(t[1], file.fps) || !(file.fps > 0.0f && file.fps <= 1000.0f))
        return Result<PoseFile>::error(at(source, lineNo, "fps: expected one number in (0, 1000]"));
    } else if (columns == 0) {
      if (t[0] != "columns")
        return Result<PoseFile>::error(at(source, lineNo, "expected the 'columns' line before any pose"));
      columns = static_cast<int>(t.size()) - 1;
      if (columns != 20 && columns != 26)
        return Result<PoseFile>::error(at(source, lineNo, "columns: expected 20 finger names, optionally followed by tx ty tz rx ry rz; got " + std::to_string(columns) + " names"));
      for (int c = 0; c < columns; ++c) {
        const std::string want = c < 20 ? fingerDofNames()[static_cast<std::size_t>(c)]
                                        : kGlobalDofNames[static_cast<std::size_t>(c - 20)];
        if (t[static_cast<std::size_t>(c + 1)] != want)
          return Result<PoseFile>::error(at(source, lineNo, "column " + std::to_string(c + 1) + " is '" +
                                             std::string(t[static_cast<std::size_t>(c + 1)]) + "', expected '" + want + "'"));
      }
      file.hasGlobal = columns == 26;
    } else {
      if (static_cast<int>(t.size()) != columns)
        return Result<PoseFile>::error(at(source, lineNo, "expected " + std::to_string(columns) + " numbers, got " + std::to_string(t.size())));
      HandPose q = HandPose::Zero();
      for (int c = 0; c < columns; ++c) {
        float v = 0.0f;
        const std::string name = c < 20 ? fingerDofNames()[static_cast<std::size_t>(c)]
                                        : kGlobalDofNames[static_cast<std::size_t>(c - 20)];
        if (!toFloat(t[static_cast<std::size_t>(c)], v))
          return Result<PoseFile>::error(at(source, lineNo, name + ": '" + std::string(t[static_cast<std::size_t>(c)]) + "' is not a finite number"));
        if (c < 20) {
          const int d = dof::kFirstFinger + c;
          const float lo = limits.lowerLimits()[static_cast<std::size_t>(d)];
          const float hi = limits.upperLimits()[static_cast<std::size_t>(d)];
          const float r = v * kDeg;
          q[d] = std::clamp(r, lo, hi);
          file.clampedValues += q[d] != r;
        } else if (c < 23) {
          q[c - 20] = v;
        } else {
          q[c - 20] = v * kDeg;
        }
      }
      if (file.hasGlobal && !(q[dof::kTz] > 0.0f))
        return Result<PoseFile>::error(at(source, lineNo, "tz: the wrist must be in front of the camera (tz > 0 mm)"));
      file.poses.push_back(q);
    }
    if (end == text.size()) break;
  }
  if (!magic) return Result<PoseFile>::error(std::string(source) + ": empty file (expected 'chromocap-poses 1')");
  if (columns == 0) return Result<PoseFile>::error(std::string(source) + ": no 'columns' line");
  if (file.poses.empty()) return Result<PoseFile>::error(std::string(source) + ": no poses");
  return file;
}

std::string formatPoseFile(const PoseFile& file) {
  std::ostringstream out;
  out.precision(9);
  out << "chromocap-poses 1\nfps " << file.fps << "\ncolumns";
  for (const std::string& n : fingerDofNames()) out << ' ' << n;
  if (file.hasGlobal)
    for (const char* n : kGlobalDofNames) out << ' ' << n;
  out << '\n';
  for (const HandPose& q : file.poses) {
    for (int c = 0; c < 20; ++c) out << (c ? " " : "") << q[dof::kFirstFinger + c] / kDeg;
    if (file.hasGlobal) {
      for (int c = 0; c < 3; ++c) out << ' ' << q[c];
      for (int c = 3; c < 6; ++c) out << ' ' << q[c] / kDeg;
    }
    out << '\n';
  }
  return out.str();
}

}  // namespace chromocap::poses
