// Nearest-neighbour pose lookup over the database (§4.1.3) and the RBF blend of the k nearest
// (§4.1.4, Eq. 4.1).
//
// BruteForceLookup is the exact reference: it compares the query with every entry under the
// Hausdorff-like tiny distance. It is what the §4.2 code scan re-ranks with and what its recall
// is measured against.
#pragma once

#include "chromocap/database.h"
#include "chromocap/distance_field.h"
#include "chromocap/tiny_image.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>

namespace chromocap {

struct Neighbour {
  std::uint32_t index;     // database entry
  std::uint32_t distance;  // tinyDistance(), Q8 tiny pixels
  friend bool operator==(const Neighbour&, const Neighbour&) = default;
};

inline constexpr std::size_t kMaxNeighbours = 32;
inline constexpr std::size_t kBlendNeighbours = 10;  // §4.1.4: "the ten nearest tiny images"

// The k best (distance, index) pairs seen so far, under the total order distance ascending,
// then index ascending; a fixed-size max-heap, no allocation.
class NeighbourSelector {
 public:
  void reset(std::size_t k);  // k is clamped to kMaxNeighbours
  // The candidate would enter the selection.
  bool accepts(std::uint32_t index, std::uint32_t distance) const;
  void offer(std::uint32_t index, std::uint32_t distance);
  bool full() const { return size_ == k_; }
  // The worst kept; only meaningful when full().
  const Neighbour& worst() const { return heap_[0]; }
  // Writes the selection sorted best first and returns its size.
  std::size_t sorted(std::span<Neighbour> out) const;

 private:
  std::array<Neighbour, kMaxNeighbours> heap_{};
  std::size_t size_ = 0, k_ = 0;
};

// Memory: about 66 KB of scratch (two distance fields of 32 KB and a tiny image), allocated
// once at construction; nothing per query, nothing proportional to the database. A query
// reads the whole tiny-image section. Not thread-safe: one object per thread.
class BruteForceLookup {
 public:
  // Keeps a copy of the view; the bytes behind it must outlive the lookup.
  explicit BruteForceLookup(const DatabaseView& database);

  // Writes the min(out.size(), kMaxNeighbours, database size) nearest entries to `out`, by
  // distance ascending, ties broken by the lower index; returns how many.
  //
  // Per entry: d(entry -> query) from the query's distance field first; only an entry that can
  // still enter the k best (that partial sum is already a lower bound of the distance) gets its
  // own distance field for d(query -> entry). The result equals a full scan exactly.
  std::size_t search(const TinyImage& query, std::span<Neighbour> out);

  // Entries whose distance field was computed by the last search (the pruning's effect).
  std::size_t fieldsComputed() const { return fieldsComputed_; }

 private:
  struct Scratch {
    TinyDistanceField queryField;
    TinyDistanceField entryField;
    TinyImage entry;
  };
  DatabaseView database_;
  std::unique_ptr<Scratch> scratch_;
  NeighbourSelector selector_;
  std::size_t fieldsComputed_ = 0;
};

// The Eq. 4.1 weights: w_i = exp(-d_i^2 / sigma^2) / sum_j exp(-d_j^2 / sigma^2), sigma the mean
// neighbour distance. When sigma is 0 every neighbour is an exact match and they share the
// weight equally. Writes n = min(neighbours.size(), weights.size(), kMaxNeighbours) weights
// summing to 1, computed from the first n neighbours.
void blendWeights(std::span<const Neighbour> neighbours, std::span<float> weights);

struct BlendedEstimate {
  HandPose pose = HandPose::Zero();  // articulation + orientation; translation zero (the tracker
                                     // recovers it from the geometry)
  EntryGeometry geometry;            // the entries' geometries, averaged with the same weights
};

// §4.1.4: blends the neighbours' poses (pose_math.h blendPoses: angles linearly, rotations by
// the weighted quaternion mean) and geometries with the Eq. 4.1 weights. At most
// kMaxNeighbours are used; an empty span gives the zero estimate. No allocation.
BlendedEstimate blendNeighbours(const DatabaseView& database, std::span<const Neighbour> neighbours);
// The same blend with the caller's weights instead of Eq. 4.1's (temporal_blend.h re-weights them
// by the previous frame's pose), one per neighbour, >= 0 and summing to 1 as blendWeights() and
// reweightByPrevious() give them (the geometry is their plain weighted sum). A zero sum, or no
// neighbour, gives the zero estimate.
BlendedEstimate blendNeighbours(const DatabaseView& database, std::span<const Neighbour> neighbours,
                                std::span<const float> weights);

}  // namespace chromocap
