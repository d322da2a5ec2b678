// Exact top-K over a Hamming scan (§4.2: scan every code, keep the K best for exact re-ranking).
//
// Why this method. The scan produces small integer distances (0..512) in index order, and almost
// every code is rejected once the first few thousand have been seen (for K = 300 over 100,000
// random codes about K * (1 + ln(n / K)) ~ 2,000 are ever candidates). So the selection is built
// to make rejection nearly free and acceptance O(1):
//  - distances are computed a block at a time by the ISA kernel into a 2 KB buffer (stays in L1);
//  - a running bound U is kept *exact* with a histogram of accepted distances: U is the smallest
//    distance u such that at least K accepted codes have distance <= u. A new code (whose index
//    is larger than every earlier one) can only enter the result if its distance is < U, so the
//    filter is a single compare, done by the ISA (8 to 32 lanes per instruction) per block;
//  - accepted codes are appended to a buffer, which therefore stays in index order. At most 2K-1
//    of them have distance <= U at any time, so when the buffer fills it is compacted in one
//    stable pass without any sorting;
//  - the final K are emitted by a counting sort on distance (the histogram again), which is
//    stable and so yields ties by ascending index — the total order every kernel must agree on.
// A bounded max-heap does the same filtering but pays O(log K) per acceptance and a final
// O(K log K) sort; the histogram keeps the whole selection linear. A two-pass histogram (count all,
// then collect) would need either all n distances stored (200 KB for 100k codes) or a second scan.
#include <cstring>

#include "simd/dispatch.h"

namespace chromocap {
namespace {

constexpr std::size_t kBlock = 1024;                      // distances per kernel call
constexpr std::size_t kCapacity = 3 * kHammingMaxK;       // >= 2K-1 survivors + room to append
constexpr std::size_t kMaxDistance = 64 * kHammingMaxWords;

class TopKSelector {
 public:
  TopKSelector(std::size_t k, std::uint32_t maxDistance) : k_(k), bound_(maxDistance + 1) {
    std::memset(hist_, 0, sizeof(std::uint32_t) * (maxDistance + 2));
  }

  // Offers the distances of codes base .. base + count - 1 (count <= kBlock). The ISA's filter
  // runs with the bound as it is now; the bound only falls, so nothing it drops could be kept,
  // and offer() re-checks each survivor against the bound as it falls within the block.
  void offerBlock(const simd::HammingOps& ops, const std::uint16_t* d, std::size_t count,
                  std::uint32_t base) {
    const std::size_t survivors =
        ops.below(d, count, static_cast<std::uint16_t>(bound_), positions_);
    for (std::size_t j = 0; j < survivors; ++j) {
      const std::uint16_t pos = positions_[j];
      offer(d[pos], base + pos);
    }
  }

  // Writes the K best by (distance, index) to out; returns K.
  std::size_t finish(HammingCandidate* out) {
    // hist_ becomes the output offset of each distance below the bound; ties at the bound fill
    // the remaining k_ - below_ slots in index order.
    std::uint32_t offset = 0;
    for (std::uint32_t dist = 0; dist < bound_; ++dist) {
      const std::uint32_t count = hist_[dist];
      hist_[dist] = offset;
      offset += count;
    }
    std::size_t atBound = k_ - below_;
    std::uint32_t atBoundNext = offset;
    for (std::size_t i = 0; i < size_; ++i) {
      const HammingCandidate c = buffer_[i];
      if (c.distance < bound_) {
        out[hist_[c.distance]++] = c;
      } else if (c.distance == bound_ && atBound > 0) {
        out[atBoundNext++] = c;
        --atBound;
      }
    }
    return k_;
  }

 private:
  void offer(std::uint32_t dist, std::uint32_t index) {
    if (dist >= bound_) return;
    if (size_ == kCapacity) compact();
    buffer_[size_++] = HammingCandidate{index, dist};
    ++hist_[dist];
    if (++below_ < k_) return;
    // Lower the bound while at least k_ accepted codes lie strictly below it.
    do {
      --bound_;
      below_ -= hist_[bound_];
    } while (below_ >= k_);
  }

  // Drops candidates that can no longer be in the result (distance above the bound), keeping
  // index order. Leaves at most 2K-1: the < K below the bound and the at most K at the bound.
  void compact() {
    std::size_t kept = 0;
    for (std::size_t i = 0; i < size_; ++i) {
      if (buffer_[i].distance <= bound_) buffer_[kept++] = buffer_[i];
    }
    size_ = kept;
  }

  std::size_t k_;
  std::uint32_t bound_;     // accept iff distance < bound_
  std::size_t below_ = 0;   // accepted codes with distance < bound_ (always < k_ between offers)
  std::size_t size_ = 0;
  std::uint32_t hist_[kMaxDistance + 2];
  std::uint16_t positions_[kBlock];
  HammingCandidate buffer_[kCapacity];
};

}  // namespace

std::size_t hammingTopKWith(HammingKernel kernel, const std::uint64_t* codes, std::size_t n,
                            std::size_t words, const std::uint64_t* query, std::size_t k,
                            HammingCandidate* out) {
  const simd::HammingOps* ops = simd::hammingOpsFor(kernel);
  if (ops == nullptr || words == 0 || words > kHammingMaxWords || n > UINT32_MAX) return 0;
  if (k > n) k = n;
  if (k > kHammingMaxK) k = kHammingMaxK;
  if (k == 0) return 0;

  TopKSelector selector(k, static_cast<std::uint32_t>(64 * words));
  std::uint16_t distances[kBlock];
  for (std::size_t base = 0; base < n; base += kBlock) {
    const std::size_t count = n - base < kBlock ? n - base : kBlock;
    ops->distances(codes + base * words, count, words, query, distances);
    selector.offerBlock(*ops, distances, count, static_cast<std::uint32_t>(base));
  }
  return selector.finish(out);
}

std::size_t hammingTopK(const std::uint64_t* codes, std::size_t n, std::size_t words,
                        const std::uint64_t* query, std::size_t k, HammingCandidate* out) {
  return hammingTopKWith(activeHammingKernel(), codes, n, words, query, k, out);
}

}  // namespace chromocap
