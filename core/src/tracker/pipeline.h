// The tracker's stages and their scratch, created once by Tracker::create (tracker.h). One
// member per stage of Figure 5-6, in the order track() runs them.
#pragma once

#include "chromocap/tracker.h"
#include "tracker/region_classifier.h"
#include "tracker/search_region.h"

#include <memory>

namespace chromocap {

struct Tracker::Pipeline {
  tracking::SearchRegion region;
  tracking::RegionClassifier classify;
  // Exactly one of the two lookups is set.
  std::unique_ptr<BruteForceLookup> bruteForce;
  std::unique_ptr<HammingLookup> hamming;

  std::size_t search(const TinyImage& query, std::span<Neighbour> out) {
    return hamming ? hamming->search(query, out) : bruteForce->search(query, out);
  }
};

}  // namespace chromocap
