// §4.2 fast nearest neighbours: the query's tiny image -> its distance field (the features
// D_xyz) -> its learned binary code -> Hamming scan of every entry's code with exact top-K
// (hamming.h) -> exact re-rank of the K candidates under the Hausdorff-like distance
// (tiny_distance.h) -> the best k.
//
// The result is exact *among the K candidates*: the distances are tinyDistance() bit for bit
// and ties are broken by the lower index, as BruteForceLookup does. It equals the brute-force
// answer whenever the true neighbours are among the K (docs/bench-codes.md: recall vs K).
#pragma once

#include "chromocap/database.h"
#include "chromocap/database_writer.h"
#include "chromocap/distance_field.h"
#include "chromocap/hamming.h"
#include "chromocap/lookup.h"
#include "chromocap/status.h"
#include "chromocap/tiny_image.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace chromocap {

inline constexpr std::size_t kDefaultRerank = 300;  // K of §4.2
// A `below` that bounds nothing (every tinyDistance is smaller).
inline constexpr std::uint32_t kNoDistanceBound = 0xFFFFFFFFu;

// Exact tinyDistance nearest neighbours among a given candidate list: the re-rank of the
// Hamming lookup, also used by the code trainer to find true neighbours (with every entry as a
// candidate). Representation and pruning: core/src/codes/colour_masks.h. Allocates its
// buffers at construction for up to maxCandidates; nothing per call. One object per thread.
class CandidateReranker {
 public:
  CandidateReranker(const DatabaseView& database, std::size_t maxCandidates);
  ~CandidateReranker();

  // The min(out.size(), kMaxNeighbours, candidates) nearest candidates to `query` by
  // tinyDistance, ties to the lower index, written to `out`; returns how many. queryField must
  // be computeDistanceField(query). Candidates beyond maxCandidates are ignored; indices must
  // be < database size and distinct. With `below`, only candidates whose distance is < below
  // are written: the same answer filtered, found faster, since a candidate's exact distance is
  // abandoned once it must reach `below` (a question "is anything nearer than d?").
  std::size_t rerank(const TinyImage& query, const TinyDistanceField& queryField,
                     std::span<const std::uint32_t> candidates, std::span<Neighbour> out,
                     std::uint32_t below = kNoDistanceBound);

  // Candidates whose d(query -> candidate) the last call computed (the others were pruned by
  // the one-sided lower bound d(candidate -> query)).
  std::size_t exactDistancesComputed() const { return exactComputed_; }

 private:
  struct Scratch;
  DatabaseView database_;
  std::unique_ptr<Scratch> scratch_;
  std::vector<Neighbour> bounds_;
  std::size_t exactComputed_ = 0;
  NeighbourSelector selector_;
};

// Memory: about 110 KB of scratch (the query's distance field, 32 KB; the re-rank's prefix-sum
// table and masks, 78 KB) plus 8 bytes per re-rank slot, allocated by create(); nothing per
// query. Reads the code block and only the K candidates' tiny images. Not thread-safe: one
// object per thread.
class HammingLookup {
 public:
  // Refuses a database without codes (the message names the database and how to rebuild it)
  // and a rerank outside 1..kHammingMaxK. The view's bytes must outlive the lookup.
  static Result<std::unique_ptr<HammingLookup>> create(const DatabaseView& database,
                                                       std::size_t rerank = kDefaultRerank);
  ~HammingLookup();

  // Writes the min(out.size(), kMaxNeighbours, rerank, database size) nearest of the Hamming
  // candidates to `out`, by tinyDistance ascending then index; returns how many. With `below`,
  // only those nearer than it (CandidateReranker::rerank).
  std::size_t search(const TinyImage& query, std::span<Neighbour> out, std::uint32_t below = kNoDistanceBound);

  std::size_t rerank() const { return rerank_; }
  // The last search's Hamming candidates, by Hamming distance then index (for recall studies).
  std::span<const HammingCandidate> candidates() const {
    return {candidates_.data(), candidateCount_};
  }
  // Candidates whose d(query -> candidate) the last search computed (the rest were pruned by
  // the one-sided lower bound).
  std::size_t exactDistancesComputed() const { return reranker_.exactDistancesComputed(); }
  // The last query's code, codeWords(bits) words.
  std::span<const std::uint64_t> queryCode() const { return {queryCode_.data(), words_}; }

 private:
  HammingLookup(const DatabaseView& database, std::size_t rerank);

  DatabaseView database_;
  std::vector<CodeStump> stumps_;
  std::size_t rerank_ = kDefaultRerank;
  std::size_t words_ = 0;
  std::unique_ptr<TinyDistanceField> queryField_;
  std::vector<HammingCandidate> candidates_;
  std::vector<std::uint32_t> candidateIndices_;
  std::size_t candidateCount_ = 0;
  std::array<std::uint64_t, kHammingMaxWords> queryCode_{};
  CandidateReranker reranker_;
};

}  // namespace chromocap
