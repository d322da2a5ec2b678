#include "hand_rig.h"

#include "chromocap/pose_math.h"

#include <cmath>

namespace chromocap::exporting {
namespace {

constexpr const char* kFingerNames[kFingerCount] = {"thumb", "index", "middle", "ring", "little"};

}  // namespace

Eigen::Matrix3f cameraToWorld() { return Vec3f(1.0f, -1.0f, -1.0f).asDiagonal(); }

int parentBone(int bone) {
  if (bone == kPalmBone) return -1;
  return (bone - 1) % 3 == 0 ? kPalmBone : bone - 1;
}

std::string boneName(int bone) {
  if (bone == kPalmBone) return "palm";
  const int f = (bone - 1) / 3, s = (bone - 1) % 3;
  static const char* kFinger[3] = {"proximal", "middle", "distal"};
  static const char* kThumb[3] = {"metacarpal", "proximal", "distal"};
  return std::string(kFingerNames[f]) + "-" + (f == 0 ? kThumb[s] : kFinger[s]);
}

HandRig::HandRig(const HandModel& model, const Garment& garment) : model_(model) {
  std::array<Eigen::Isometry3f, kBoneCount> rest;
  model_.boneTransforms(HandPose::Zero(), rest);  // hand frame: the root is the identity
  const Mesh& mesh = model_.mesh();
  // Every triangle lies on one bone (tests/core/hand/glove_mesh_test.cpp checks it), so each
  // vertex is copied once, into its bone's mesh, in that bone's rest frame.
  std::vector<std::uint32_t> index(mesh.vertices.size());
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    BoneMesh& m = meshes_[mesh.vertexBone[v]];
    const Eigen::Isometry3f toBone = rest[mesh.vertexBone[v]].inverse();
    index[v] = static_cast<std::uint32_t>(m.positions.size());
    m.positions.push_back(toBone * mesh.vertices[v]);
    m.normals.push_back(toBone.linear() * mesh.normals[v]);
  }
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const int colour = garment.patchColour[static_cast<std::size_t>(mesh.trianglePatch[t] - 1)];
    auto& out = meshes_[mesh.vertexBone[tri[0]]].triangles[static_cast<std::size_t>(colour - 1)];
    for (std::uint32_t v : tri) out.push_back(index[v]);
  }
}

std::array<Eigen::Isometry3f, kBoneCount> HandRig::localTransforms(const HandPose& q) const {
  std::array<Eigen::Isometry3f, kBoneCount> world;
  model_.boneTransforms(q, world);
  std::array<Eigen::Isometry3f, kBoneCount> local;
  for (int b = 0; b < kBoneCount; ++b) {
    const int p = parentBone(b);
    if (p < 0) {
      Eigen::Isometry3f w = Eigen::Isometry3f::Identity();
      w.linear() = cameraToWorld() * world[static_cast<std::size_t>(b)].linear();
      w.translation() = cameraToWorld() * world[static_cast<std::size_t>(b)].translation();
      local[static_cast<std::size_t>(b)] = w;
    } else {
      local[static_cast<std::size_t>(b)] = world[static_cast<std::size_t>(p)].inverse() * world[static_cast<std::size_t>(b)];
    }
  }
  return local;
}

HandPose poseFromLocalRotations(const HandModel& model, const Eigen::Isometry3f& palmWorld,
                                const std::array<Eigen::Matrix3f, kBoneCount>& local) {
  HandPose q = HandPose::Zero();
  const Mat3f c = cameraToWorld();
  q.segment<3>(dof::kTx) = c.transpose() * palmWorld.translation();
  setPoseRotation(q, Eigen::Quaternionf(Mat3f(c.transpose() * palmWorld.linear())).normalized());
  for (int f = 0; f < kFingerCount; ++f) {
    const FingerChain& chain = model.finger(f);
    // base: restFrame * Rz(abduction) * Rx(-flexion).
    const Mat3f m = chain.restFrame.transpose() * local[static_cast<std::size_t>(fingerBone(f, 0))];
    q[dof::finger(f, 1)] = std::atan2(m(1, 0), m(0, 0)) / chain.abductionSign;
    q[dof::finger(f, 0)] = -std::atan2(m(2, 1), m(2, 2));
    for (int s = 1; s < 3; ++s) {  // Rx(-flexion)
      const Mat3f& r = local[static_cast<std::size_t>(fingerBone(f, s))];
      q[dof::finger(f, s + 1)] = -std::atan2(r(2, 1), r(1, 1));
    }
  }
  return q;
}

}  // namespace chromocap::exporting
