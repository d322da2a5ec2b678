#include "twin_garment.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace chromocap::garment {

TwinLabelling labelTwinPairs(const PatchDistances& amd, const Pairing& pairing,
                             const DistanceMatrix& colours, const Garment& twin,
                             double adjacentBelowPx) {
  const std::vector<SlotPair> adjacent = adjacentSlotPairs(amd, pairing, adjacentBelowPx);
  std::array<std::uint8_t, kColourCount> perm;
  std::iota(perm.begin(), perm.end(), std::uint8_t{0});
  TwinLabelling best;
  best.minTwinSeparation = -1.0;
  best.minAdjacentSeparation = -1.0;
  double bestSum = -1.0;
  do {
    double twinMin = 1e300, twinSum = 0.0;
    for (int p = 0; p < kPatchCount; ++p) {
      const int mine = perm[pairing[static_cast<std::size_t>(p)]];
      const double d = colours.at(mine, twin.patchColour[static_cast<std::size_t>(p)] - 1);
      twinMin = std::min(twinMin, d);
      twinSum += d;
    }
    if (twinMin < best.minTwinSeparation) continue;
    double adjacentMin = adjacent.empty() ? 0.0 : 1e300;
    for (const SlotPair& s : adjacent)
      adjacentMin = std::min(adjacentMin, colours.at(perm[static_cast<std::size_t>(s.a)],
                                                     perm[static_cast<std::size_t>(s.b)]));
    const bool better =
        twinMin > best.minTwinSeparation ||
        (adjacentMin > best.minAdjacentSeparation ||
         (adjacentMin == best.minAdjacentSeparation && twinSum > bestSum));
    if (!better) continue;
    best.colourOfSlot = perm;
    best.minTwinSeparation = twinMin;
    best.minAdjacentSeparation = adjacentMin;
    bestSum = twinSum;
  } while (std::next_permutation(perm.begin(), perm.end()));
  best.sharedPatches = 0;
  for (int p = 0; p < kPatchCount; ++p)
    if (1 + best.colourOfSlot[pairing[static_cast<std::size_t>(p)]] == twin.patchColour[static_cast<std::size_t>(p)])
      ++best.sharedPatches;
  return best;
}

Result<std::array<int, kColourCount>> chartHuesOf(const Garment& garment, int hueCount) {
  std::array<int, kColourCount> hues{};
  for (int c = 0; c < kColourCount; ++c) {
    const auto& rgb = garment.albedo[static_cast<std::size_t>(c)];
    const double r = rgb[0], g = rgb[1], b = rgb[2];
    const double hi = std::max({r, g, b}), lo = std::min({r, g, b});
    if (hi <= 0.0 || (hi - lo) / hi < 0.5)
      return Status::error("garment '" + garment.name + "': colour " + std::to_string(c + 1) + " (" +
                           garment.colourNames[static_cast<std::size_t>(c)] +
                           ") is not a saturated chart hue");
    double h = hi == r ? 60.0 * (g - b) / (hi - lo) : hi == g ? 120.0 + 60.0 * (b - r) / (hi - lo)
                                                             : 240.0 + 60.0 * (r - g) / (hi - lo);
    if (h < 0.0) h += 360.0;
    hues[static_cast<std::size_t>(c)] = static_cast<int>(std::lround(h * hueCount / 360.0)) % hueCount;
  }
  return hues;
}

Garment buildTwinGarment(const std::string& name, const Garment& twin, const Pairing& pairing,
                         const TwinLabelling& labelling) {
  Garment g = twin;
  g.name = name;
  for (int p = 0; p < kPatchCount; ++p)
    g.patchColour[static_cast<std::size_t>(p)] = static_cast<std::uint8_t>(
        1 + labelling.colourOfSlot[static_cast<std::size_t>(pairing[static_cast<std::size_t>(p)])]);
  return g;
}

}  // namespace chromocap::garment
