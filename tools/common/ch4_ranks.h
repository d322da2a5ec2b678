// Figure 4-6's measure (§4.2): where the true nearest neighbour lands when every entry is
// sorted by Hamming distance to the query's code, for learned codes of several lengths (the
// first L bits of the database's code: GentleBoost is greedy, so they are the L-round code)
// and for random stumps of the same lengths (dbbuild::randomStumps, the untrained baseline).
#pragma once

#include "natural_poses.h"

#include "chromocap/database.h"
#include "chromocap/tiny_image.h"

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace chromocap::eval::ch4 {

struct CodeRanks {
  std::vector<std::vector<double>> learned;  // [query][length]
  std::vector<std::vector<double>> random;
};

// Rank: 1-based; entries tied with the true NN count half (the scan's tie order, by index, is
// arbitrary with respect to the image distance). `db` must have codes and every length must be
// <= its code length; trueNn[q] is the exact NN of queries[q]. Encoding every entry with the
// random stumps dominates the cost (a distance field per entry, on `threads` threads).
// Deterministic; `progress` runs on the calling thread.
CodeRanks codeRanks(const DatabaseView& db, std::span<const TinyImage> queries,
                    std::span<const std::uint32_t> trueNn, const std::vector<std::size_t>& bits,
                    std::uint64_t randomSeed, int threads, const dbbuild::Progress& progress);

}  // namespace chromocap::eval::ch4
