// A second glove for the other hand (two-hand tracking, issue 11): the same ten printed colours
// as a first glove, so one colour model classifies both, but a colouring that tells the two
// apart wherever a patch is seen.
//
// The pairs come from §3.3's search as for any glove (on the other hand's images); only the
// colour-to-pair map differs from labelPairs'. Over all 10! maps of the twin's colours onto the
// pairs, lexicographically:
//   1. maximise the smallest §3.1 colour distance between a patch's colour on this glove and
//      the same patch's colour on the twin (the two gloves differ at every patch when it is
//      above zero; the mirrored hand shows each patch where the twin shows it, mirrored, so
//      this is what a lookup in the wrong hand's database sees);
//   2. then labelPairs' criterion: the smallest colour distance between adjacent patches;
//   3. then the sum of the per-patch twin distances.
#pragma once

#include "colour_assignment.h"
#include "colour_selection.h"

#include "chromocap/garment.h"
#include "chromocap/status.h"

#include <array>
#include <cstdint>
#include <string>

namespace chromocap::garment {

struct TwinLabelling {
  std::array<std::uint8_t, kColourCount> colourOfSlot{};  // slot -> twin colour id - 1
  double minTwinSeparation = 0.0;      // sigma; 0 when some patch has the twin's colour
  double minAdjacentSeparation = 0.0;  // sigma, as ColourLabelling
  int sharedPatches = 0;               // patches with the same colour id as on the twin
};

// `colours` is the 10 x 10 §3.1 distance matrix between the twin's colour ids (entry (i, j):
// ids i + 1 and j + 1). Exact over the 10! maps.
TwinLabelling labelTwinPairs(const PatchDistances& amd, const Pairing& pairing,
                             const DistanceMatrix& colours, const Garment& twin,
                             double adjacentBelowPx = 2.5);

// The chart hue index of each of the garment's colours (its albedo's HSV hue, rounded to the
// nearest of `hueCount`); an error names the colour whose albedo is not a saturated chart hue.
Result<std::array<int, kColourCount>> chartHuesOf(const Garment& garment, int hueCount = kChartHues);

// The twin's colour table (names and albedo, ids unchanged) with this pairing and labelling.
Garment buildTwinGarment(const std::string& name, const Garment& twin, const Pairing& pairing,
                         const TwinLabelling& labelling);

}  // namespace chromocap::garment
