// Shared by the code tests and the code benchmark: where the true nearest neighbour lands in
// the Hamming ranking (Figure 4-6's measure).
#pragma once

#include "chromocap/code_features.h"
#include "chromocap/distance_field.h"
#include "chromocap/hamming.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace chromocap::codes_eval {

// 1-based rank of entry `target` when all rows are sorted by Hamming distance to the query's
// code (entry `exclude`, e.g. the query itself, left out); entries tied with the target count half (the scan breaks ties by index, which is
// arbitrary with respect to the image distance).
inline double hammingRank(std::span<const std::byte> rows, std::size_t n,
                          std::span<const CodeStump> stumps, const TinyDistanceField& queryField,
                          std::uint32_t target, std::size_t exclude = SIZE_MAX) {
  const std::size_t words = codeWords(stumps.size());
  std::vector<std::uint64_t> query(words);
  computeCode(queryField, stumps, query.data());
  std::vector<std::uint16_t> d(n);
  hammingDistances(HammingKernel::Scalar,
                   static_cast<const std::uint64_t*>(static_cast<const void*>(rows.data())), n,
                   words, query.data(), d.data());
  std::size_t less = 0, tied = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (i == target || i == exclude) continue;
    less += d[i] < d[target];
    tied += d[i] == d[target];
  }
  return 1.0 + static_cast<double>(less) + 0.5 * static_cast<double>(tied);
}

}  // namespace chromocap::codes_eval
