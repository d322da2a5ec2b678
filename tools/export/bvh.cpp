#include "bvh.h"

#include "hand_rig.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

namespace chromocap::exporting {
namespace {

constexpr double kDegrees = 180.0 / M_PI;
constexpr const char* kFinger[kFingerCount] = {"Thumb", "Index", "Middle", "Ring", "Little"};
constexpr const char* kJoint[2][3] = {{"CMC", "MCP", "IP"}, {"MCP", "PIP", "DIP"}};

std::string jointName(int bone) {
  if (bone == kPalmBone) return "Wrist";
  const int f = (bone - 1) / 3, s = (bone - 1) % 3;
  return std::string(kFinger[f]) + "_" + kJoint[f == 0 ? 0 : 1][s];
}

// Rest orientation of a bone in the hand frame (the BVH rest axes are the hand frame's).
Mat3f restOrientation(const HandModel& model, int bone) {
  return bone == kPalmBone ? Mat3f::Identity() : model.finger((bone - 1) / 3).restFrame;
}

// Z, X, Y Euler angles (degrees) of R = Rz * Rx * Ry.
Vec3d zxy(const Mat3f& r) {
  const Eigen::Vector3f a = r.eulerAngles(2, 0, 1);
  return a.cast<double>() * kDegrees;
}

void appendVec(std::string& out, const Vec3d& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, " %.6f %.6f %.6f", v.x(), v.y(), v.z());
  out += buf;
}

}  // namespace

std::string formatBvh(const HandModel& model, std::span<const HandPose> poses, double frameTime) {
  std::string out = "HIERARCHY\nROOT Wrist\n{\n  OFFSET 0.000000 0.000000 0.000000\n"
                    "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n";
  for (int f = 0; f < kFingerCount; ++f) {
    const FingerChain& c = model.finger(f);
    std::string indent = "  ";
    for (int s = 0; s < 3; ++s) {
      const Vec3f offset = s == 0 ? c.base : Vec3f(c.restFrame * Vec3f(0, c.length[static_cast<std::size_t>(s - 1)], 0));
      out += indent + "JOINT " + jointName(fingerBone(f, s)) + "\n" + indent + "{\n" + indent + "  OFFSET";
      appendVec(out, offset.cast<double>());
      out += "\n" + indent + "  CHANNELS 3 Zrotation Xrotation Yrotation\n";
      indent += "  ";
    }
    out += indent + "End Site\n" + indent + "{\n" + indent + "  OFFSET";
    appendVec(out, Vec3f(c.restFrame * Vec3f(0, c.length[2], 0)).cast<double>());
    out += "\n" + indent + "}\n";
    for (int s = 2; s >= 0; --s) {
      indent.resize(indent.size() - 2);
      out += indent + "}\n";
    }
  }
  out += "}\nMOTION\nFrames: " + std::to_string(poses.size()) + "\n";
  char buf[64];
  std::snprintf(buf, sizeof buf, "Frame Time: %.6f\n", frameTime);
  out += buf;
  std::array<Eigen::Isometry3f, kBoneCount> world;
  for (const HandPose& q : poses) {
    model.boneTransforms(q, world);
    const Mat3f c = cameraToWorld();
    std::string line;
    appendVec(line, Vec3f(c * world[kPalmBone].translation()).cast<double>());
    appendVec(line, zxy(c * world[kPalmBone].linear()));
    for (int f = 0; f < kFingerCount; ++f)
      for (int s = 0; s < 3; ++s) {
        const int b = fingerBone(f, s), p = parentBone(b);
        // BVH local = Q_p * (W_p^-1 W_b) * Q_b^T with Q the bones' rest orientations.
        const Mat3f rel = world[static_cast<std::size_t>(p)].linear().transpose() * world[static_cast<std::size_t>(b)].linear();
        appendVec(line, zxy(restOrientation(model, p) * rel * restOrientation(model, b).transpose()));
      }
    out += line.substr(1) + "\n";
  }
  return out;
}

Result<BvhFile> parseBvh(std::string_view text, std::string_view sourceName) {
  using R = Result<BvhFile>;
  std::istringstream in{std::string(text)};
  std::string line;
  int number = 0;
  auto fail = [&](const std::string& what) { return R::error(std::string(sourceName) + ":" + std::to_string(number) + ": " + what); };
  BvhFile file;
  std::vector<int> stack;
  int pending = -1;  // joint declared, its '{' not yet seen
  bool header = false, motion = false;
  std::size_t channelCount = 0;
  long frames = -1;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream w(line);
    std::string word;
    if (!(w >> word)) continue;
    if (!header) {
      if (word != "HIERARCHY") return fail("expected HIERARCHY");
      header = true;
      continue;
    }
    if (!motion) {
      if (word == "ROOT" || word == "JOINT" || word == "End") {
        if ((word == "ROOT") != file.joints.empty()) return fail(word == "ROOT" ? "a second ROOT" : "JOINT before ROOT");
        BvhJoint j;
        if (word == "End") {
          j.name = "End Site";
        } else if (!(w >> j.name)) {
          return fail(word + " without a name");
        }
        j.parent = stack.empty() ? -1 : stack.back();
        file.joints.push_back(j);
        pending = static_cast<int>(file.joints.size() - 1);
      } else if (word == "{") {
        if (pending < 0) return fail("'{' without a joint");
        stack.push_back(pending);
        pending = -1;
      } else if (word == "}") {
        if (stack.empty()) return fail("unbalanced '}'");
        stack.pop_back();
      } else if (word == "OFFSET") {
        if (stack.empty()) return fail("OFFSET outside a joint");
        Vec3f o;
        if (!(w >> o.x() >> o.y() >> o.z())) return fail("OFFSET needs three numbers");
        file.joints[static_cast<std::size_t>(stack.back())].offset = o;
      } else if (word == "CHANNELS") {
        if (stack.empty()) return fail("CHANNELS outside a joint");
        int n = 0;
        if (!(w >> n) || n < 0 || n > 6) return fail("CHANNELS needs a count 0..6");
        auto& channels = file.joints[static_cast<std::size_t>(stack.back())].channels;
        for (int i = 0; i < n; ++i) {
          std::string c;
          if (!(w >> c)) return fail("CHANNELS lists fewer than " + std::to_string(n) + " channels");
          static const char* kKnown[] = {"Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"};
          bool known = false;
          for (const char* k : kKnown) known |= c == k;
          if (!known) return fail("unknown channel '" + c + "'");
          channels.push_back(c);
        }
        channelCount += static_cast<std::size_t>(n);
      } else if (word == "MOTION") {
        if (!stack.empty() || file.joints.empty()) return fail("MOTION before the hierarchy is closed");
        motion = true;
      } else {
        return fail("unexpected '" + word + "'");
      }
      continue;
    }
    if (word == "Frames:") {
      if (!(w >> frames) || frames < 0) return fail("Frames: needs a count");
      continue;
    }
    if (word == "Frame") {
      std::string time;
      if (!(w >> time) || time != "Time:" || !(w >> file.frameTime) || !(file.frameTime > 0))
        return fail("expected 'Frame Time: <seconds>'");
      continue;
    }
    std::istringstream values(line);
    std::vector<double> v;
    double x;
    while (values >> x) v.push_back(x);
    if (!values.eof()) return fail("a frame holds something that is not a number");
    if (v.size() != channelCount)
      return fail("a frame of " + std::to_string(v.size()) + " values, the hierarchy has " + std::to_string(channelCount) + " channels");
    file.frames.push_back(std::move(v));
  }
  if (!motion) return R::error(std::string(sourceName) + ": no MOTION section");
  if (frames != static_cast<long>(file.frames.size()))
    return R::error(std::string(sourceName) + ": Frames: says " + std::to_string(frames) + ", the file has " +
                    std::to_string(file.frames.size()));
  return file;
}

std::vector<BvhJointMotion> bvhFrameMotion(const BvhFile& file, std::size_t frame) {
  std::vector<BvhJointMotion> out(file.joints.size());
  std::size_t k = 0;
  const auto& values = file.frames[frame];
  for (std::size_t j = 0; j < file.joints.size(); ++j)
    for (const std::string& c : file.joints[j].channels) {
      const double v = values[k++];
      const int axis = c[0] - 'X';
      if (c.substr(1) == "position") {
        out[j].position[axis] = static_cast<float>(v);
      } else {
        out[j].rotation = out[j].rotation * Eigen::AngleAxisf(static_cast<float>(v / kDegrees), Vec3f::Unit(axis)).toRotationMatrix();
      }
    }
  return out;
}

Result<std::vector<HandPose>> bvhPoses(const HandModel& model, const BvhFile& file, std::string_view sourceName) {
  std::array<int, kBoneCount> joint;
  for (int b = 0; b < kBoneCount; ++b) {
    joint[static_cast<std::size_t>(b)] = -1;
    for (std::size_t j = 0; j < file.joints.size(); ++j)
      if (file.joints[j].name == jointName(b)) joint[static_cast<std::size_t>(b)] = static_cast<int>(j);
    if (joint[static_cast<std::size_t>(b)] < 0)
      return Result<std::vector<HandPose>>::error(std::string(sourceName) + ": no joint named " + jointName(b));
  }
  std::vector<HandPose> poses;
  for (std::size_t f = 0; f < file.frames.size(); ++f) {
    const std::vector<BvhJointMotion> m = bvhFrameMotion(file, f);
    std::array<Mat3f, kBoneCount> local;
    Eigen::Isometry3f palm = Eigen::Isometry3f::Identity();
    const BvhJointMotion& root = m[static_cast<std::size_t>(joint[kPalmBone])];
    palm.linear() = root.rotation;
    palm.translation() = root.position;
    local[kPalmBone] = root.rotation;
    for (int b = 1; b < kBoneCount; ++b) {
      const int p = parentBone(b);
      // Undo formatBvh: W_p^-1 W_b = Q_p^T * BVH local * Q_b.
      local[static_cast<std::size_t>(b)] = restOrientation(model, p).transpose() *
                                           m[static_cast<std::size_t>(joint[static_cast<std::size_t>(b)])].rotation *
                                           restOrientation(model, b);
    }
    poses.push_back(poseFromLocalRotations(model, palm, local));
  }
  return poses;
}

}  // namespace chromocap::exporting
