// §3.3 colour assignment: which two of the twenty patches share each of the ten colours.
//
// Patch distance (§3.3): AMD(p1, p2) = (1/N) sum over hand images of the minimal pixel
// distance between p1 and p2 in that image, capped at sigma_max = 5 px (a patch missing from
// an image counts as sigma_max: it cannot be confused there). An assignment's score is
// S(a) = min AMD over the pairs of patches that share a colour; random assignments are
// tried and the best kept (Figure 3-6). The score prefers pairings whose members are never
// close in any common pose, which is where the thesis' fingertip rule comes from (Figure
// 3-7: fingertips touch the palm, never the back of the hand); fingertipRuleViolations counts
// the fingertips that nevertheless share a colour with a palm-side patch.
//
// Which colour goes to which pair does not change S(a). We choose it second, exactly, for
// adjacency distinctness: over the 10! maps of the selected colours onto the pairs, maximise
// the smallest §3.1 colour distance between two patches that are adjacent (AMD below 2.5 px:
// they touch in most images that show both; a hidden patch counts 5), ties broken by the sum of those distances.
#pragma once

#include "colour_selection.h"
#include "hand_images.h"

#include "chromocap/garment.h"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace chromocap::garment {

inline constexpr double kSigmaMax = 5.0;  // §3.3: px in the 40 x 40 image

using PatchDistances = std::array<std::array<double, kPatchCount>, kPatchCount>;  // 0-based
PatchDistances averageMinimalDistances(std::span<const TinyPatchImage> images,
                                       double sigmaMax = kSigmaMax);

// pairOf[p] (0-based patch) is the 0-based "colour slot" 0..9 shared by exactly two patches.
using Pairing = std::array<std::uint8_t, kPatchCount>;
double assignmentScore(const PatchDistances& amd, const Pairing& pairing);

struct AssignmentSearch {
  std::uint64_t tries = 10'000'000;  // §3.3: 10^7
  std::uint64_t seed = 1;
};
struct ConvergencePoint {
  std::uint64_t tries = 0;
  double bestScore = 0.0;
};
struct AssignmentResult {
  Pairing pairing{};
  double score = 0.0;
  std::vector<ConvergencePoint> convergence;  // every improvement, and the last try
};
// Uniformly random pairings (a shuffle of 0,0,1,1,...,9,9), the best kept. Deterministic in
// the seed.
AssignmentResult searchAssignment(const PatchDistances& amd, const AssignmentSearch& search);

// Fingertips (patch.h isFingerTip) whose colour partner is a palm-side patch.
int fingertipRuleViolations(const Pairing& pairing);

// The colour-to-pair map of the header comment: colourOfSlot[slot] = index into `colours`
// (10 chart Gaussians), exact over all 10! permutations. Returns the map and its smallest
// adjacent colour distance in sigma.
struct ColourLabelling {
  std::array<std::uint8_t, kColourCount> colourOfSlot{};
  double minAdjacentSeparation = 0.0;
};
// The slot pairs (a, b), a != b, of every two patches closer than adjacentBelowPx in the
// patch distances: the pairs whose colours labelPairs (and the twin glove's search) keep apart.
struct SlotPair {
  int a, b;
};
std::vector<SlotPair> adjacentSlotPairs(const PatchDistances& amd, const Pairing& pairing,
                                        double adjacentBelowPx);

ColourLabelling labelPairs(const PatchDistances& amd, const Pairing& pairing,
                           const DistanceMatrix& colourDistances, double adjacentBelowPx = 2.5);

// The garment file: colour c (1-based) is `colours[c - 1]` (chart hue indices) printed at its
// nominal chart sRGB, named by hue in degrees ("hue030"); patch p gets the colour of its slot.
Garment buildGarment(const std::string& name, std::span<const int> chartHues, int hueCount,
                     const Pairing& pairing, const ColourLabelling& labelling);

// Pairing of an existing garment (slot = colour id - 1).
Pairing pairingOf(const Garment& garment);

}  // namespace chromocap::garment
