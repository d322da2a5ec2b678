#include "ch4_ranks.h"

#include "ch4_parallel.h"
#include "code_trainer.h"

#include "chromocap/code_features.h"
#include "chromocap/distance_field.h"
#include "chromocap/hamming.h"

#include <cstring>
#include <memory>

namespace chromocap::eval::ch4 {

namespace {

// Codes of one length, repacked at codeWords(bits) words per row (what the Hamming kernels
// stream): a prefix of the stored (or random) rows.
struct CodeTable {
  std::size_t bits = 0, words = 0;
  std::vector<std::uint64_t> rows;
};

std::uint64_t prefixMask(std::size_t bits, std::size_t word) {
  const std::size_t used = bits - 64 * word;  // bits in this word, >= 1
  return used >= 64 ? ~0ull : (1ull << used) - 1ull;
}

CodeTable prefixTable(std::span<const std::byte> rows, std::size_t n, std::size_t strideBytes,
                      std::size_t bits) {
  CodeTable t{bits, codeWords(bits), {}};
  t.rows.resize(n * t.words);
  for (std::size_t i = 0; i < n; ++i) {
    std::memcpy(&t.rows[i * t.words], rows.data() + i * strideBytes, t.words * 8);
    t.rows[i * t.words + t.words - 1] &= prefixMask(bits, t.words - 1);
  }
  return t;
}

// Figure 4-6's measure: 1-based rank of `target` among all rows by Hamming distance to the
// query code's first t.bits bits; rows tied with the target count half (the scan's tie order,
// by index, is arbitrary with respect to the image distance).
double hammingRank(const CodeTable& t, std::size_t n, const std::uint64_t* fullQuery,
                   std::uint32_t target, std::vector<std::uint16_t>& distances) {
  std::uint64_t query[kHammingMaxWords] = {};
  for (std::size_t w = 0; w < t.words; ++w) query[w] = fullQuery[w];
  query[t.words - 1] &= prefixMask(t.bits, t.words - 1);
  hammingDistances(activeHammingKernel(), t.rows.data(), n, t.words, query, distances.data());
  std::size_t less = 0, tied = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (i == target) continue;
    less += distances[i] < distances[target];
    tied += distances[i] == distances[target];
  }
  return 1.0 + static_cast<double>(less) + 0.5 * static_cast<double>(tied);
}

}  // namespace

CodeRanks codeRanks(const DatabaseView& db, std::span<const TinyImage> queries,
                    std::span<const std::uint32_t> trueNn, const std::vector<std::size_t>& bits,
                    std::uint64_t randomSeed, int threads, const dbbuild::Progress& progress) {
  const std::size_t n = db.size(), fullBits = db.codeBits(), nq = queries.size();
  const std::vector<CodeStump> learned = databaseStumps(db);
  const std::vector<CodeStump> random = dbbuild::randomStumps(db, static_cast<int>(fullBits), randomSeed);
  const std::vector<std::byte> randomRows = dbbuild::encodeEntries(db, random, threads, progress);
  std::vector<CodeTable> learnedTables, randomTables;
  for (std::size_t b : bits) {
    learnedTables.push_back(prefixTable(db.codeRows(), n, db.codeStride(), b));
    randomTables.push_back(prefixTable(randomRows, n, codeWords(fullBits) * 8, b));
  }
  CodeRanks out{std::vector<std::vector<double>>(nq), std::vector<std::vector<double>>(nq)};
  parallelFor(nq, threads, [&](int, std::size_t q) {
    auto field = std::make_unique<TinyDistanceField>();
    computeDistanceField(queries[q], *field);
    std::uint64_t learnedCode[kHammingMaxWords] = {}, randomCode[kHammingMaxWords] = {};
    computeCode(*field, learned, learnedCode);
    computeCode(*field, random, randomCode);
    std::vector<std::uint16_t> distances(n);
    for (std::size_t i = 0; i < bits.size(); ++i) {
      out.learned[q].push_back(hammingRank(learnedTables[i], n, learnedCode, trueNn[q], distances));
      out.random[q].push_back(hammingRank(randomTables[i], n, randomCode, trueNn[q], distances));
    }
  }, [&](std::size_t done) {
    if (progress) progress("code ranks", done, nq);
  });
  return out;
}

}  // namespace chromocap::eval::ch4
