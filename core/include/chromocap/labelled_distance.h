// Squared Euclidean distance transform with the label of the nearest site, on a small grid
// (§5.3.3: the distance d_xy(r_b, k) from a pixel to the nearest pixel of colour k in the
// rasterized pose, and which patch that pixel belongs to).
//
// Input: a grid of labels, 0 = no site. Output per cell: the squared distance (in cells) to the
// nearest site, exact in integers, or kNoSite when the grid has none; and that site's label
// (0 with kNoSite). Where two sites are equally near, the one earlier in the column sweep and
// then the row envelope wins (deterministic). Felzenszwalb-Huttenlocher, integer arithmetic
// only (bit-identical on every architecture); scratch sized at creation, no allocation.
#pragma once

#include <cstdint>
#include <vector>

namespace chromocap {

inline constexpr std::uint16_t kNoSite = 0xFFFF;

class LabelledDistanceTransform {
 public:
  // Grids up to maxSide x maxSide cells; maxSide <= 180 keeps every distance below kNoSite.
  explicit LabelledDistanceTransform(int maxSide);

  int maxSide() const { return maxSide_; }

  // `sites`, `squared` and `labels` are width x height, row-major, rows packed; width and height
  // at most maxSide(). Returns false (writing nothing) for a grid without any site.
  bool compute(const std::uint8_t* sites, int width, int height, std::uint16_t* squared,
               std::uint8_t* labels);

 private:
  int maxSide_;
  std::vector<std::int32_t> column_;      // after the column pass: squared distance per cell
  std::vector<std::uint8_t> columnLabel_; // and the label of that column's nearest site
  std::vector<std::int32_t> v_, zNum_, zDen_;
};

}  // namespace chromocap
