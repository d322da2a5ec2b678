// §4.1.3 exact nearest neighbours: every entry against the query under the Hausdorff-like
// distance d(q, e) = d(q -> e) + d(e -> q) (tiny_distance.h).
#include "chromocap/lookup.h"
#include "chromocap/tiny_distance.h"

#include <algorithm>

namespace chromocap {

BruteForceLookup::BruteForceLookup(const DatabaseView& database)
    : database_(database), scratch_(std::make_unique<Scratch>()) {}

std::size_t BruteForceLookup::search(const TinyImage& query, std::span<Neighbour> out) {
  Scratch& s = *scratch_;
  const std::size_t n = database_.size();  // <= 2^32 - 1, checked when the file was opened
  selector_.reset(std::min(out.size(), n));
  fieldsComputed_ = 0;
  if (out.empty() || n == 0) return 0;
  computeDistanceField(query, s.queryField);
  for (std::size_t i = 0; i < n; ++i) {
    const auto index = static_cast<std::uint32_t>(i);
    database_.tinyImage(i, s.entry);
    // d(e -> q) alone bounds the distance from below: skip the entry's distance field (the
    // expensive half) when even that cannot beat the current k-th best.
    const std::uint32_t toQuery = tinyDivergence(s.entry, s.queryField);
    if (!selector_.accepts(index, toQuery)) continue;
    computeDistanceField(s.entry, s.entryField);
    ++fieldsComputed_;
    selector_.offer(index, toQuery + tinyDivergence(query, s.entryField));
  }
  return selector_.sorted(out);
}

}  // namespace chromocap
