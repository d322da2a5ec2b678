// The hand model as a rig for exporters: sixteen rigid bones (mesh.h) in a hierarchy, each
// carrying the glove triangles skinned to it, and per pose the bones' local transforms.
//
// Frames. Exported files are Y-up, right-handed, as glTF and Blender's BVH import expect: the
// world is the OpenCV camera frame turned by C = diag(1, -1, -1) (x right, y up, z toward the
// viewer; the camera at the origin looks down -z, which is also a glTF camera's view).
#pragma once

#include "chromocap/garment.h"
#include "chromocap/hand_model.h"

#include <Eigen/Geometry>

#include <array>
#include <string>
#include <vector>

namespace chromocap::exporting {

// OpenCV camera frame -> exported world.
Eigen::Matrix3f cameraToWorld();

// Parent bone of each bone (-1 for the palm): a phalanx hangs off the previous one, the first
// phalanx (thumb metacarpal) off the palm.
int parentBone(int bone);
// "palm", "thumb-metacarpal", "thumb-proximal", "thumb-distal", "index-proximal", ...
std::string boneName(int bone);

struct BoneMesh {
  std::vector<Vec3f> positions;  // bone frame, millimetres
  std::vector<Vec3f> normals;
  // Triangles grouped by garment colour: triangles[c - 1] are the indices of colour c.
  std::array<std::vector<std::uint32_t>, kColourCount> triangles;
};

class HandRig {
 public:
  HandRig(const HandModel& model, const Garment& garment);

  const HandModel& model() const { return model_; }
  const BoneMesh& boneMesh(int bone) const { return meshes_[static_cast<std::size_t>(bone)]; }

  // Each bone's transform relative to its parent (the palm's: relative to the exported world),
  // millimetres. world(bone) = local(root) * ... * local(bone) reproduces
  // cameraToWorld() * HandModel::boneTransforms(q).
  std::array<Eigen::Isometry3f, kBoneCount> localTransforms(const HandPose& q) const;

 private:
  HandModel model_;
  std::array<BoneMesh, kBoneCount> meshes_;
};

// The inverse of the finger part of localTransforms: each finger's four angles from the local
// rotations of its three bones (exact for rotations of the model's form; anything else is
// projected onto it), and the global DOFs from the palm's world transform.
HandPose poseFromLocalRotations(const HandModel& model, const Eigen::Isometry3f& palmWorld,
                                const std::array<Eigen::Matrix3f, kBoneCount>& localRotation);

}  // namespace chromocap::exporting
