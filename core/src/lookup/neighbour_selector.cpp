#include "chromocap/lookup.h"

#include <algorithm>

namespace chromocap {

namespace {

// The total order of the lookup: a is better than b.
bool better(const Neighbour& a, const Neighbour& b) {
  return a.distance != b.distance ? a.distance < b.distance : a.index < b.index;
}

}  // namespace

void NeighbourSelector::reset(std::size_t k) {
  k_ = std::min(k, kMaxNeighbours);
  size_ = 0;
}

bool NeighbourSelector::accepts(std::uint32_t index, std::uint32_t distance) const {
  if (k_ == 0) return false;
  return size_ < k_ || better(Neighbour{index, distance}, heap_[0]);
}

void NeighbourSelector::offer(std::uint32_t index, std::uint32_t distance) {
  if (!accepts(index, distance)) return;
  // A max-heap under `better`: the root is the worst kept.
  if (size_ == k_) {
    std::pop_heap(heap_.begin(), heap_.begin() + static_cast<std::ptrdiff_t>(size_), better);
    --size_;
  }
  heap_[size_++] = Neighbour{index, distance};
  std::push_heap(heap_.begin(), heap_.begin() + static_cast<std::ptrdiff_t>(size_), better);
}

std::size_t NeighbourSelector::sorted(std::span<Neighbour> out) const {
  const std::size_t n = std::min(out.size(), size_);
  std::array<Neighbour, kMaxNeighbours> copy = heap_;
  std::sort(copy.begin(), copy.begin() + static_cast<std::ptrdiff_t>(size_), better);
  std::copy_n(copy.begin(), n, out.begin());
  return n;
}

}  // namespace chromocap
