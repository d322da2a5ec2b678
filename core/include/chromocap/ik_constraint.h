// One §4.3 inverse-kinematics point constraint (Figure 4-7): a mesh vertex of the predicted
// pose that should project onto the centroid of its patch in the observed image.
#pragma once

#include "chromocap/types.h"

#include <array>
#include <cstdint>
#include <span>

namespace chromocap {

struct IkConstraint {
  std::int32_t vertex = 0;          // index into HandModel::mesh().vertices
  Vec2f observed = Vec2f::Zero();   // c_i: the patch's centroid in the observed id map, pixels
  float weight = 1.0f;              // in (0, 1]; scales R^-1 (more pixels, firmer centroid)
  std::uint8_t patch = 0;           // 1..kPatchCount, for diagnostics
  Vec2f predicted = Vec2f::Zero();  // the patch's centroid in the predicted render, pixels
};

// At most one constraint per patch, so a fixed array holds every frame's set.
struct IkConstraintSet {
  std::array<IkConstraint, kPatchCount> items{};
  int count = 0;

  std::span<const IkConstraint> view() const {
    return {items.data(), static_cast<std::size_t>(count)};
  }
};

}  // namespace chromocap
