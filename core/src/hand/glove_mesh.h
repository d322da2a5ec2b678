// The rigid-segment glove mesh of the hand model (patch_layout.h gives the patch table).
#pragma once

#include "chromocap/hand_model.h"
#include "chromocap/mesh.h"

#include <Eigen/Geometry>

#include <array>

namespace chromocap::hand {

// Builds the rest-pose mesh in the hand frame: one closed palm slab and one closed tapered
// capsule per phalanx, each vertex on one bone, patches assigned per triangle. `restBones`
// are the bone -> hand-frame transforms at the rest pose (all angles zero).
Mesh buildGloveMesh(float handLength, const std::array<FingerChain, kFingerCount>& fingers,
                    const std::array<Eigen::Isometry3f, kBoneCount>& restBones);

}  // namespace chromocap::hand
