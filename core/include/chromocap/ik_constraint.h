// One §4.3 inverse-kinematics point constraint (Figure 4-7): a mesh vertex of the predicted
// pose that should project onto the centroid of its patch in the observed image.
#pragma once

#include "chromocap/types.h"

#include <array>
#include <cstdint>
#include <span>

namespace chromocap {

// The solver moves the vertex onto target() = observed + offset. §4.3 uses offset = 0 (the
// vertex nearest the predicted centroid should land on the observed centroid);
// CorrespondenceBuilder can instead keep the vertex's offset from the predicted centroid, so a
// vertex a few pixels off its patch's centre is not pulled onto it (docs/IK.md measures both).
struct IkConstraint {
  std::int32_t vertex = 0;          // index into HandModel::mesh().vertices
  Vec2f observed = Vec2f::Zero();   // c_i: the patch's centroid in the observed id map, pixels
  Vec2f offset = Vec2f::Zero();     // added to `observed` to give the target, pixels
  float weight = 1.0f;              // in (0, 1]; scales R^-1 (more pixels, firmer centroid)
  std::uint8_t patch = 0;           // 1..kPatchCount, for diagnostics
  // 0: the patch's centroid; 1..4: an end of its ellipse's axes (CorrespondenceConfig::
  // shapeWeight): 1 and 2 the major axis (+, -), 3 and 4 the minor one. `observed` and
  // `predicted` are then that end's, not the centroid's.
  std::uint8_t point = 0;
  Vec2f predicted = Vec2f::Zero();  // the patch's centroid in the predicted render, pixels
  // Zero: the residual is the 2-D gap to target(). A unit vector: only the gap along it counts
  // (a point-to-line constraint; ik_silhouette.h's outline points, free to slide along it).
  Vec2f normal = Vec2f::Zero();

  Vec2f target() const { return observed + offset; }
};

// At most five constraints per patch (its centroid and its four axis ends), so a fixed array
// holds every frame's set.
inline constexpr int kMaxIkConstraints = 5 * kPatchCount;

struct IkConstraintSet {
  std::array<IkConstraint, kMaxIkConstraints> items{};
  int count = 0;

  std::span<const IkConstraint> view() const {
    return {items.data(), static_cast<std::size_t>(count)};
  }
};

}  // namespace chromocap
