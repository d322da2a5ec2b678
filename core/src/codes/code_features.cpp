// §4.2 code evaluation; contract in code_features.h.
#include "chromocap/code_features.h"

#include <algorithm>
#include <cassert>
#include <vector>

namespace chromocap {

void computeCode(const TinyDistanceField& field, std::span<const CodeStump> stumps,
                 std::uint64_t* codeOut) {
  assert(stumps.size() <= kMaxCodeBits);
  const std::size_t words = codeWords(stumps.size());
  for (std::size_t w = 0; w < words; ++w) {
    std::uint64_t word = 0;
    const std::size_t end = std::min(stumps.size(), (w + 1) * 64);
    for (std::size_t n = w * 64; n < end; ++n) {
      const CodeStump& s = stumps[n];
      assert(s.feature < kCodeFeatureCount);
      const std::uint64_t bit = std::int32_t{field.squared[s.feature]} > s.threshold ? 1u : 0u;
      word |= bit << (n - w * 64);
    }
    codeOut[w] = word;
  }
}

std::vector<CodeStump> databaseStumps(const DatabaseView& database) {
  std::vector<CodeStump> stumps(database.hasCodes() ? database.codeBits() : 0);
  for (std::uint32_t n = 0; n < stumps.size(); ++n)
    stumps[n] = CodeStump{database.stumpFeature(n), database.stumpThreshold(n)};
  return stumps;
}

}  // namespace chromocap
