// §4.2 code scan + exact re-rank; contract in hamming_lookup.h, the re-rank's representation
// in codes/colour_masks.h.
#include "chromocap/hamming_lookup.h"

#include "chromocap/code_features.h"
#include "chromocap/tiny_distance.h"
#include "codes/colour_masks.h"

#include <algorithm>
#include <string>

namespace chromocap {

struct CandidateReranker::Scratch {
  codes::ColourMasks queryMasks;
  codes::MaskRows queryRows;
  codes::DivergenceTable queryCosts;
  codes::ColourMasks entryMasks;
};

CandidateReranker::CandidateReranker(const DatabaseView& database, std::size_t maxCandidates)
    : database_(database), scratch_(std::make_unique<Scratch>()), bounds_(maxCandidates) {}

CandidateReranker::~CandidateReranker() = default;

std::size_t CandidateReranker::rerank(const TinyImage& query, const TinyDistanceField& queryField,
                                      std::span<const std::uint32_t> candidates,
                                      std::span<Neighbour> out, std::uint32_t below) {
  Scratch& s = *scratch_;
  const std::size_t n = std::min(candidates.size(), bounds_.size());
  exactComputed_ = 0;
  selector_.reset(std::min(out.size(), n));
  if (out.empty() || n == 0) return 0;
  codes::buildColourMasks(query, s.queryMasks);
  codes::listRows(s.queryMasks, s.queryRows);
  codes::buildDivergenceTable(queryField, s.queryCosts);
  // Lower bounds first: d(candidate -> query) from the query's field, one prefix-sum
  // difference per run of the record (cheaper than the masks for the far candidates).
  for (std::size_t c = 0; c < n; ++c)
    bounds_[c] = Neighbour{candidates[c], codes::divergenceFromRuns(database_.tinyRecord(candidates[c]), s.queryCosts)};
  const auto begin = bounds_.begin();
  std::sort(begin, begin + static_cast<std::ptrdiff_t>(n), [](const Neighbour& a, const Neighbour& b) {
    return a.distance != b.distance ? a.distance < b.distance : a.index < b.index;
  });
  for (std::size_t c = 0; c < n; ++c) {
    const Neighbour& b = bounds_[c];
    // Bounds ascend, so once one exceeds the k-th best (or reaches `below`) no later candidate
    // can enter.
    if (b.distance >= below) break;
    if (selector_.full() && b.distance > selector_.worst().distance) break;
    if (!selector_.accepts(b.index, b.distance)) continue;
    codes::buildColourMasks(database_.tinyRecord(b.index), s.entryMasks);
    ++exactComputed_;
    // When full, only a total <= the k-th best can enter, and never one >= below: let the
    // divergence give up beyond (it then returns limit + 1).
    std::uint32_t limit = selector_.full() ? selector_.worst().distance - b.distance : 0xFFFFFFFFu - 1;
    limit = std::min(limit, below - 1 - b.distance);
    const std::uint32_t total = b.distance + codes::divergenceBetweenMasks(s.queryRows, s.entryMasks, limit);
    if (total < below) selector_.offer(b.index, total);
  }
  return selector_.sorted(out);
}

Result<std::unique_ptr<HammingLookup>> HammingLookup::create(const DatabaseView& database,
                                                             std::size_t rerank) {
  if (!database.hasCodes())
    return Status::error(database.sourceName() +
                         ": the database has no §4.2 codes, so the Hamming lookup cannot use it "
                         "(rebuild it with `chromocap db build --code-bits 192`, or select the "
                         "brute-force lookup)");
  if (database.codeBits() == 0 || database.codeBits() > kMaxCodeBits ||
      database.codeStride() != codeWords(database.codeBits()) * 8)
    return Status::error(database.sourceName() + ": unsupported code layout (" +
                         std::to_string(database.codeBits()) + " bits, stride " +
                         std::to_string(database.codeStride()) + " bytes)");
  if (rerank < 1 || rerank > kHammingMaxK)
    return Status::error("rerank: " + std::to_string(rerank) + " is outside 1.." +
                         std::to_string(kHammingMaxK));
  return std::unique_ptr<HammingLookup>(new HammingLookup(database, rerank));
}

HammingLookup::HammingLookup(const DatabaseView& database, std::size_t rerank)
    : database_(database),
      stumps_(databaseStumps(database)),
      rerank_(rerank),
      words_(codeWords(stumps_.size())),
      queryField_(std::make_unique<TinyDistanceField>()),
      candidates_(rerank),
      candidateIndices_(rerank),
      reranker_(database, rerank) {}

HammingLookup::~HammingLookup() = default;

std::size_t HammingLookup::search(const TinyImage& query, std::span<Neighbour> out, std::uint32_t below) {
  candidateCount_ = 0;
  if (out.empty() || database_.size() == 0) return 0;
  computeDistanceField(query, *queryField_);
  computeCode(*queryField_, stumps_, queryCode_.data());
  // The code rows are 8-byte aligned (DatabaseView::open) with stride = words * 8 (create()).
  const auto* rows = static_cast<const std::uint64_t*>(
      static_cast<const void*>(database_.codeRows().data()));
  candidateCount_ = hammingTopK(rows, database_.size(), words_, queryCode_.data(), rerank_,
                                candidates_.data());
  for (std::size_t c = 0; c < candidateCount_; ++c) candidateIndices_[c] = candidates_[c].index;
  return reranker_.rerank(query, *queryField_,
                          std::span<const std::uint32_t>(candidateIndices_.data(), candidateCount_), out,
                          below);
}

}  // namespace chromocap
