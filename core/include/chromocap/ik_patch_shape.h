// The shape of a patch for §4.3's correspondences: the ellipse of its pixels' second moments
// (centroid, principal axes and the standard deviation along each) and the four points at the
// ends of its axes, centroid ± sigma_k * axis_k. A centroid pins where a patch is; the axes add
// which way it is turned and how wide it is, the information a flat palm patch or a curled
// finger's visible sliver carries about the global rotation (docs/IK.md, "Patch shape").
#pragma once

#include "chromocap/image.h"
#include "chromocap/types.h"

#include <array>
#include <cstdint>
#include <span>

namespace chromocap {

struct PatchEllipse {
  std::uint32_t count = 0;                  // pixels
  Vec2f centroid = Vec2f::Zero();           // pixel centres at integer coordinates
  std::array<Vec2f, 2> axis{Vec2f::UnitX(), Vec2f::UnitY()};  // unit, major first
  std::array<float, 2> sigma{};             // sqrt of the covariance's eigenvalues, major first

  // sigma_minor^2 / sigma_major^2: 0 for a line, 1 for a disc (the axes are then arbitrary).
  float roundness() const { return sigma[0] > 0.0f ? (sigma[1] * sigma[1]) / (sigma[0] * sigma[0]) : 1.0f; }
};

// Per-patch ellipses of ids 1..kPatchCount inside `region` (which must lie within `ids`), in
// the coordinates of `ids` (not of the region); entry i describes id i + 1. One pass, integer
// sums (exact), no allocation. A patch with no pixels has count 0.
void computePatchEllipses(ConstIdImageView ids, const ImageRegion& region,
                          std::span<PatchEllipse, kPatchCount> out);

// The four axis ends of `e`: centroid + sigma_0 axis_0, centroid - sigma_0 axis_0, then the same
// for axis 1. Each axis's sign is flipped where it points away from `reference`'s same axis
// (reference = e itself: the signs as stored), so the ends of an observed and a predicted
// ellipse pair up end for end as long as the two are turned less than 90° from each other.
std::array<Vec2f, 4> axisEnds(const PatchEllipse& e, const PatchEllipse& reference);

}  // namespace chromocap
