#include "bvh_body.h"

#include "hand_rig.h"

#include <array>
#include <cmath>
#include <cstdio>

namespace chromocap::exporting {
namespace {

constexpr double kDegrees = 180.0 / M_PI;

struct Node {
  const char* name;
  int bone;   // its rotation
  int joint;  // where it sits (BodyJoints3 index)
  int parent; // node index
  int end;    // the End Site's joint, or -1
};
// Hips, Chest, Head, RightShoulder, RightElbow, LeftShoulder, LeftElbow.
constexpr std::array<Node, 7> kNodes = {{{"Hips", body_bone::kHips, 0, -1, -1},
                                         {"Chest", body_bone::kChest, 1, 0, -1},
                                         {"Head", body_bone::kHead, 2, 1, 3},
                                         {"RightShoulder", body_bone::upperArm(0), 4, 1, -1},
                                         {"RightElbow", body_bone::forearm(0), 5, 3, 6},
                                         {"LeftShoulder", body_bone::upperArm(1), 7, 1, -1},
                                         {"LeftElbow", body_bone::forearm(1), 8, 5, 9}}};

void appendVec(std::string& out, const Vec3d& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, " %.6f %.6f %.6f", v.x(), v.y(), v.z());
  out += buf;
}

Vec3d zxy(const Mat3f& r) { return r.eulerAngles(2, 0, 1).cast<double>() * kDegrees; }

void writeNode(std::string& out, int n, const BodyJoints3& rest, const std::string& indent) {
  const Node& node = kNodes[static_cast<std::size_t>(n)];
  const bool root = node.parent < 0;
  out += indent + (root ? "ROOT " : "JOINT ") + node.name + "\n" + indent + "{\n" + indent + "  OFFSET";
  const Vec3f offset = root ? Vec3f::Zero()
                            : Vec3f(rest[static_cast<std::size_t>(node.joint)] -
                                    rest[static_cast<std::size_t>(kNodes[static_cast<std::size_t>(node.parent)].joint)]);
  appendVec(out, offset.cast<double>());
  out += "\n" + indent + (root ? "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
                               : "  CHANNELS 3 Zrotation Xrotation Yrotation\n");
  if (node.end >= 0) {
    out += indent + "  End Site\n" + indent + "  {\n" + indent + "    OFFSET";
    appendVec(out, Vec3f(rest[static_cast<std::size_t>(node.end)] - rest[static_cast<std::size_t>(node.joint)]).cast<double>());
    out += "\n" + indent + "  }\n";
  }
  for (int c = 0; c < static_cast<int>(kNodes.size()); ++c)
    if (kNodes[static_cast<std::size_t>(c)].parent == n) writeNode(out, c, rest, indent + "  ");
  out += indent + "}\n";
}

// File order of the nodes (depth first, as writeNode visits them).
void order(int n, std::vector<int>& out) {
  out.push_back(n);
  for (int c = 0; c < static_cast<int>(kNodes.size()); ++c)
    if (kNodes[static_cast<std::size_t>(c)].parent == n) order(c, out);
}

}  // namespace

std::string formatBodyBvh(const BodyModel& model, std::span<const BodyPose> poses, double frameTime) {
  BodyJoints3 rest;
  model.forwardKinematics(BodyPose::Zero(), rest);  // body frame: the BVH rest pose
  std::string out = "HIERARCHY\n";
  writeNode(out, 0, rest, "");
  std::vector<int> nodes;
  order(0, nodes);
  out += "MOTION\nFrames: " + std::to_string(poses.size()) + "\n";
  char buf[64];
  std::snprintf(buf, sizeof buf, "Frame Time: %.6f\n", frameTime);
  out += buf;
  const Mat3f c = cameraToWorld();
  std::array<Eigen::Isometry3f, kBodyBoneCount> world;
  for (const BodyPose& q : poses) {
    model.boneTransforms(q, world);
    std::string line;
    for (int n : nodes) {
      const Node& node = kNodes[static_cast<std::size_t>(n)];
      const Eigen::Isometry3f& w = world[static_cast<std::size_t>(node.bone)];
      if (node.parent < 0) {
        appendVec(line, Vec3f(c * w.translation()).cast<double>());
        appendVec(line, zxy(c * w.linear()));
      } else {
        const Eigen::Isometry3f& p = world[static_cast<std::size_t>(kNodes[static_cast<std::size_t>(node.parent)].bone)];
        appendVec(line, zxy(p.linear().transpose() * w.linear()));
      }
    }
    out += line.substr(1) + "\n";
  }
  return out;
}

}  // namespace chromocap::exporting
