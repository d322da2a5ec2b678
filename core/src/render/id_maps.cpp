// Id-map helpers shared by the database builder and the tracker: patch -> colour remapping
// (the garment decides which colour each patch wears, §3.3) and per-id centroids (§4.3 uses the
// patch centroids of the rasterized estimate as IK correspondences).
#include "chromocap/rasterizer.h"

#include <algorithm>
#include <array>
#include <limits>

namespace chromocap {

void remapIds(IdImageView ids, std::span<const std::uint8_t, kPatchCount + 1> table) {
  std::array<std::uint8_t, 256> full{};  // every id above kPatchCount maps to background
  for (int p = 1; p <= kPatchCount; ++p) full[static_cast<std::size_t>(p)] = table[static_cast<std::size_t>(p)];
  for (int y = 0; y < ids.height; ++y) {
    std::uint8_t* row = ids.row(y);
    for (int x = 0; x < ids.width; ++x) row[x] = full[row[x]];
  }
}

void computeIdCentroids(ConstIdImageView ids, int maxId, std::span<Vec2f> centroid,
                        std::span<std::uint32_t> count) {
  maxId = std::clamp(maxId, 0, 255);
  const auto n = std::min({static_cast<std::size_t>(maxId), centroid.size(), count.size()});
  // Integer sums are exact: 2^32 pixels times a coordinate below 2^16 fits 64 bits.
  std::array<std::uint64_t, 256> sumX{}, sumY{};
  std::array<std::uint32_t, 256> pixels{};
  for (int y = 0; y < ids.height; ++y) {
    const std::uint8_t* row = ids.row(y);
    for (int x = 0; x < ids.width; ++x) {
      const std::uint8_t id = row[x];
      sumX[id] += static_cast<std::uint64_t>(x);
      sumY[id] += static_cast<std::uint64_t>(y);
      ++pixels[id];
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t c = pixels[i + 1];
    count[i] = c;
    centroid[i] = c == 0 ? Vec2f::Zero()
                         : Vec2f(static_cast<float>(static_cast<double>(sumX[i + 1]) / c),
                                 static_cast<float>(static_cast<double>(sumY[i + 1]) / c));
  }
}

PatchCentroids computePatchCentroids(ConstIdImageView patchIds) {
  PatchCentroids out;
  std::array<std::uint32_t, kPatchCount> count{};
  computeIdCentroids(patchIds, kPatchCount, out.position, count);
  for (int i = 0; i < kPatchCount; ++i) {
    out.pixelCount[static_cast<std::size_t>(i)] = static_cast<std::uint16_t>(
        std::min<std::uint32_t>(count[static_cast<std::size_t>(i)], std::numeric_limits<std::uint16_t>::max()));
  }
  return out;
}

}  // namespace chromocap
