// §4.3 patch shape: second moments of each patch's pixels.
#include "chromocap/ik_patch_shape.h"

#include <cmath>

namespace chromocap {

void computePatchEllipses(ConstIdImageView ids, const ImageRegion& region,
                          std::span<PatchEllipse, kPatchCount> out) {
  // Integer sums are exact: a region's pixel count (below 2^32) times a squared coordinate
  // (below 2^32 for regions under 65536 pixels wide and high) fits 64 bits. Coordinates are the
  // region's own, which keeps the sums small and the central moments below well conditioned.
  std::array<std::uint64_t, 256> n{}, sx{}, sy{}, sxx{}, sxy{}, syy{};
  for (int y = region.y0; y < region.y1; ++y) {
    const std::uint8_t* row = ids.row(y);
    const auto ly = static_cast<std::uint64_t>(y - region.y0);
    for (int x = region.x0; x < region.x1; ++x) {
      const std::uint8_t id = row[x];
      const auto lx = static_cast<std::uint64_t>(x - region.x0);
      ++n[id];
      sx[id] += lx;
      sy[id] += ly;
      sxx[id] += lx * lx;
      sxy[id] += lx * ly;
      syy[id] += ly * ly;
    }
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    const std::size_t id = i + 1;
    PatchEllipse& e = out[i];
    e = PatchEllipse{};
    e.count = static_cast<std::uint32_t>(n[id]);
    if (n[id] == 0) continue;
    const double c = static_cast<double>(n[id]);
    const double mx = static_cast<double>(sx[id]) / c, my = static_cast<double>(sy[id]) / c;
    const double cxx = static_cast<double>(sxx[id]) / c - mx * mx;
    const double cxy = static_cast<double>(sxy[id]) / c - mx * my;
    const double cyy = static_cast<double>(syy[id]) / c - my * my;
    e.centroid = Vec2f(static_cast<float>(mx + region.x0), static_cast<float>(my + region.y0));
    // Eigen-decomposition of the symmetric 2x2 [cxx cxy; cxy cyy] in closed form.
    const double half = 0.5 * (cxx + cyy);
    const double r = std::hypot(0.5 * (cxx - cyy), cxy);
    const double major = std::max(half + r, 0.0), minor = std::max(half - r, 0.0);
    const double angle = 0.5 * std::atan2(2.0 * cxy, cxx - cyy);  // of the major axis
    const auto ca = static_cast<float>(std::cos(angle)), sa = static_cast<float>(std::sin(angle));
    e.axis = {Vec2f(ca, sa), Vec2f(-sa, ca)};
    e.sigma = {static_cast<float>(std::sqrt(major)), static_cast<float>(std::sqrt(minor))};
  }
}

std::array<Vec2f, 4> axisEnds(const PatchEllipse& e, const PatchEllipse& reference) {
  std::array<Vec2f, 4> ends;
  for (std::size_t k = 0; k < 2; ++k) {
    const float sign = e.axis[k].dot(reference.axis[k]) < 0.0f ? -1.0f : 1.0f;
    const Vec2f half = sign * e.sigma[k] * e.axis[k];
    ends[2 * k] = e.centroid + half;
    ends[2 * k + 1] = e.centroid - half;
  }
  return ends;
}

}  // namespace chromocap
