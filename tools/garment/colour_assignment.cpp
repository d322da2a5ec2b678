#include "colour_assignment.h"

#include "chromocap/patch_layout.h"
#include "prng.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace chromocap::garment {
namespace {

struct Pixel {
  int x, y;
};

}  // namespace

PatchDistances averageMinimalDistances(std::span<const TinyPatchImage> images, double sigmaMax) {
  PatchDistances sum{};
  const double cap2 = sigmaMax * sigmaMax;
  std::array<std::vector<Pixel>, kPatchCount> pixels;
  for (const TinyPatchImage& image : images) {
    for (auto& p : pixels) p.clear();
    for (int y = 0; y < kTinySize; ++y)
      for (int x = 0; x < kTinySize; ++x) {
        const int id = image[static_cast<std::size_t>(y * kTinySize + x)];
        if (id >= 1 && id <= kPatchCount) pixels[static_cast<std::size_t>(id - 1)].push_back({x, y});
      }
    for (int a = 0; a < kPatchCount; ++a)
      for (int b = a + 1; b < kPatchCount; ++b) {
        double best = cap2;
        for (const Pixel& p : pixels[static_cast<std::size_t>(a)]) {
          for (const Pixel& q : pixels[static_cast<std::size_t>(b)]) {
            const double dx = p.x - q.x, dy = p.y - q.y;
            best = std::min(best, dx * dx + dy * dy);
          }
          if (best <= 1.0) break;  // adjacent pixels: the minimum over a grid
        }
        sum[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)] += std::sqrt(best);
      }
  }
  PatchDistances amd{};
  const double n = images.empty() ? 1.0 : static_cast<double>(images.size());
  for (int a = 0; a < kPatchCount; ++a)
    for (int b = a + 1; b < kPatchCount; ++b) {
      const double v = images.empty() ? sigmaMax : sum[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)] / n;
      amd[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)] = amd[static_cast<std::size_t>(b)][static_cast<std::size_t>(a)] = v;
    }
  return amd;
}

double assignmentScore(const PatchDistances& amd, const Pairing& pairing) {
  std::array<int, kColourCount> first;
  first.fill(-1);
  double score = kSigmaMax * 1e9;
  for (int p = 0; p < kPatchCount; ++p) {
    const int slot = pairing[static_cast<std::size_t>(p)];
    int& f = first[static_cast<std::size_t>(slot)];
    if (f < 0) {
      f = p;
    } else {
      score = std::min(score, amd[static_cast<std::size_t>(f)][static_cast<std::size_t>(p)]);
    }
  }
  return score;
}

AssignmentResult searchAssignment(const PatchDistances& amd, const AssignmentSearch& search) {
  prng::SplitMix64 rng(search.seed);
  Pairing trial;
  for (int p = 0; p < kPatchCount; ++p) trial[static_cast<std::size_t>(p)] = static_cast<std::uint8_t>(p / 2);
  AssignmentResult result;
  result.score = -1.0;
  for (std::uint64_t t = 1; t <= search.tries; ++t) {
    // Fisher-Yates: every arrangement of the multiset equally likely.
    for (int i = kPatchCount - 1; i > 0; --i) {
      const auto j = static_cast<int>(rng.next() % static_cast<std::uint64_t>(i + 1));
      std::swap(trial[static_cast<std::size_t>(i)], trial[static_cast<std::size_t>(j)]);
    }
    const double s = assignmentScore(amd, trial);
    if (s > result.score) {
      result.score = s;
      result.pairing = trial;
      result.convergence.push_back({t, s});
    }
  }
  if (result.convergence.empty() || result.convergence.back().tries != search.tries)
    result.convergence.push_back({search.tries, result.score});
  return result;
}

int fingertipRuleViolations(const Pairing& pairing) {
  int violations = 0;
  for (int p = 0; p < kPatchCount; ++p) {
    if (!patch::isFingerTip(p + 1)) continue;
    for (int q = 0; q < kPatchCount; ++q)
      if (q != p && pairing[static_cast<std::size_t>(q)] == pairing[static_cast<std::size_t>(p)] &&
          patch::isPalmSide(q + 1))
        ++violations;
  }
  return violations;
}

std::vector<SlotPair> adjacentSlotPairs(const PatchDistances& amd, const Pairing& pairing,
                                        double adjacentBelowPx) {
  std::vector<SlotPair> adjacent;
  for (int p = 0; p < kPatchCount; ++p)
    for (int q = p + 1; q < kPatchCount; ++q) {
      const int a = pairing[static_cast<std::size_t>(p)], b = pairing[static_cast<std::size_t>(q)];
      if (a != b && amd[static_cast<std::size_t>(p)][static_cast<std::size_t>(q)] < adjacentBelowPx)
        adjacent.push_back({a, b});
    }
  return adjacent;
}

ColourLabelling labelPairs(const PatchDistances& amd, const Pairing& pairing,
                           const DistanceMatrix& colours, double adjacentBelowPx) {
  const std::vector<SlotPair> adjacent = adjacentSlotPairs(amd, pairing, adjacentBelowPx);
  std::array<std::uint8_t, kColourCount> perm;
  std::iota(perm.begin(), perm.end(), std::uint8_t{0});
  ColourLabelling best;
  best.colourOfSlot = perm;
  best.minAdjacentSeparation = -1.0;
  double bestSum = -1.0;
  do {
    double minimum = 1e300, sum = 0.0;
    for (const SlotPair& s : adjacent) {
      const double d = colours.at(perm[static_cast<std::size_t>(s.a)], perm[static_cast<std::size_t>(s.b)]);
      minimum = std::min(minimum, d);
      sum += d;
      if (minimum < best.minAdjacentSeparation) break;  // cannot win
    }
    if (minimum > best.minAdjacentSeparation || (minimum == best.minAdjacentSeparation && sum > bestSum)) {
      best.minAdjacentSeparation = minimum;
      best.colourOfSlot = perm;
      bestSum = sum;
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  if (adjacent.empty()) best.minAdjacentSeparation = 0.0;
  return best;
}

Garment buildGarment(const std::string& name, std::span<const int> chartHues, int hueCount,
                     const Pairing& pairing, const ColourLabelling& labelling) {
  Garment g;
  g.name = name;
  for (int c = 0; c < kColourCount; ++c) {
    const int hue = chartHues[static_cast<std::size_t>(c)];
    char label[16];
    std::snprintf(label, sizeof label, "hue%03d", static_cast<int>(std::lround(chartHueDegrees(hue, hueCount))));
    g.colourNames[static_cast<std::size_t>(c)] = label;
    g.albedo[static_cast<std::size_t>(c)] = chartHueSrgb(hue, hueCount);
  }
  for (int p = 0; p < kPatchCount; ++p) {
    const int slot = pairing[static_cast<std::size_t>(p)];
    g.patchColour[static_cast<std::size_t>(p)] =
        static_cast<std::uint8_t>(1 + labelling.colourOfSlot[static_cast<std::size_t>(slot)]);
  }
  return g;
}

Pairing pairingOf(const Garment& garment) {
  Pairing p{};
  for (int i = 0; i < kPatchCount; ++i)
    p[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(garment.patchColour[static_cast<std::size_t>(i)] - 1);
  return p;
}

}  // namespace chromocap::garment
