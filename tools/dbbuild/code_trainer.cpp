// §4.2 GentleBoost code learning; the method and its contract are in code_trainer.h.
#include "code_trainer.h"

#include "parallel_for.h"

#include "prng.h"

#include "chromocap/code_features.h"
#include "chromocap/distance_field.h"
#include "chromocap/hamming_lookup.h"
#include "chromocap/lookup.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <thread>

namespace chromocap::dbbuild {

Status CodeTrainingOptions::validate() const {
  if (bits < 1 || bits > static_cast<int>(kMaxCodeBits))
    return Status::error("code_bits: " + std::to_string(bits) + " is outside 1.." +
                         std::to_string(kMaxCodeBits));
  if (neighboursPerQuery < 1 || neighboursPerQuery > static_cast<int>(kMaxNeighbours) - 1)
    return Status::error("code_training.neighbours_per_query: must be within 1.." +
                         std::to_string(kMaxNeighbours - 1));
  if (negativesPerPositive < 1) return Status::error("code_training.negatives_per_positive: must be at least 1");
  if (candidateFeatures < 1) return Status::error("code_training.candidate_features: must be at least 1");
  if (threads < 0) return Status::error("code_training.threads: must not be negative");
  return Status::ok();
}

namespace {

// SplitMix64 (prng.h): a fixed generator, because the standard distributions differ between
// libraries.
using Rng = prng::SplitMix64;

// The squared distances a field can hold (sums of two squares up to the cap), in order: a
// feature's value is stored as its rank, so a threshold is one of 145 ranks.
struct SquaredLevels {
  std::array<std::uint8_t, kDistanceCapSquared + 1> rank{};
  std::array<std::uint16_t, kDistanceCapSquared + 1> value{};
  int count = 0;
};
constexpr SquaredLevels kLevels = [] {
  SquaredLevels l;
  std::array<bool, kDistanceCapSquared + 1> possible{};
  for (int a = 0; a <= kDistanceCap; ++a)
    for (int b = 0; a * a + b * b <= kDistanceCapSquared; ++b) possible[static_cast<std::size_t>(a * a + b * b)] = true;
  for (int s = 0; s <= kDistanceCapSquared; ++s) {
    if (possible[static_cast<std::size_t>(s)]) l.value[static_cast<std::size_t>(l.count++)] = static_cast<std::uint16_t>(s);
    l.rank[static_cast<std::size_t>(s)] = static_cast<std::uint8_t>(l.count - 1);
  }
  return l;
}();
static_assert(kLevels.count == 146);

std::vector<std::uint32_t> sampleDistinct(std::size_t n, std::size_t count, Rng& rng) {
  std::vector<std::uint32_t> all(n);
  for (std::size_t i = 0; i < n; ++i) all[i] = static_cast<std::uint32_t>(i);
  count = std::min(count, n);
  for (std::size_t i = 0; i < count; ++i) std::swap(all[i], all[i + rng.below(n - i)]);
  all.resize(count);
  return all;
}

struct Pairs {
  std::vector<std::uint32_t> a, b;  // indices into the training entries
  std::vector<std::int8_t> z;       // +1 neighbours, -1 random
};

// Positives (query, one of its nearest other entries) as database indices, query-major.
std::vector<std::array<std::uint32_t, 2>> findPositives(const DatabaseView& db,
                                                        const std::vector<std::uint32_t>& queries,
                                                        int perQuery, int threads,
                                                        const Progress& progress) {
  constexpr std::uint32_t kNone = 0xFFFFFFFFu;
  const std::size_t k = static_cast<std::size_t>(perQuery);
  std::vector<std::uint32_t> found(queries.size() * k, kNone);
  // Exact neighbours over every entry, with the re-rank's lower-bound pruning (hamming_lookup.h).
  std::vector<std::uint32_t> all(db.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<std::uint32_t>(i);
  struct Scratch {
    explicit Scratch(const DatabaseView& d) : reranker(d, d.size()) {}
    CandidateReranker reranker;
    TinyImage tiny;
    TinyDistanceField field;
  };
  std::vector<std::unique_ptr<Scratch>> scratch;
  for (int t = 0; t < threads; ++t) scratch.push_back(std::make_unique<Scratch>(db));
  parallelFor(queries.size(), threads, "finding code training pairs", progress,
              [&](int w, std::size_t q) {
                Scratch& s = *scratch[static_cast<std::size_t>(w)];
                std::array<Neighbour, kMaxNeighbours> nn{};
                db.tinyImage(queries[q], s.tiny);
                computeDistanceField(s.tiny, s.field);
                const std::size_t got =
                    s.reranker.rerank(s.tiny, s.field, all, std::span<Neighbour>(nn.data(), k + 1));
                std::size_t kept = 0;
                for (std::size_t j = 0; j < got && kept < k; ++j)
                  if (nn[j].index != queries[q]) found[q * k + kept++] = nn[j].index;
              });
  std::vector<std::array<std::uint32_t, 2>> positives;
  for (std::size_t q = 0; q < queries.size(); ++q)
    for (std::size_t j = 0; j < k; ++j)
      if (found[q * k + j] != kNone) positives.push_back({queries[q], found[q * k + j]});
  return positives;
}

// Feature ranks of the training entries, feature-major (one row of entries per feature), for
// the features whose value varies over them.
struct FeatureMatrix {
  std::vector<std::uint16_t> feature;  // kept feature -> feature index
  std::vector<std::uint8_t> ranks;     // [kept feature][entry]
  std::size_t entries = 0;
  const std::uint8_t* row(std::size_t f) const { return ranks.data() + f * entries; }
};

FeatureMatrix computeFeatures(const DatabaseView& db, const std::vector<std::uint32_t>& entries,
                              int threads, const Progress& progress) {
  const std::size_t e = entries.size();
  std::vector<std::uint8_t> entryMajor(e * kCodeFeatureCount);
  struct Scratch {
    TinyImage tiny;
    TinyDistanceField field;
  };
  std::vector<std::unique_ptr<Scratch>> scratch;
  for (int t = 0; t < threads; ++t) scratch.push_back(std::make_unique<Scratch>());
  parallelFor(e, threads, "code training features", progress, [&](int w, std::size_t i) {
    Scratch& s = *scratch[static_cast<std::size_t>(w)];
    db.tinyImage(entries[i], s.tiny);
    computeDistanceField(s.tiny, s.field);
    for (std::uint32_t f = 0; f < kCodeFeatureCount; ++f)
      entryMajor[i * kCodeFeatureCount + f] = kLevels.rank[std::min<std::size_t>(s.field.squared[f], kDistanceCapSquared)];
  });
  FeatureMatrix m;
  m.entries = e;
  for (std::uint32_t f = 0; f < kCodeFeatureCount; ++f) {
    bool varies = false;
    for (std::size_t i = 1; i < e && !varies; ++i)
      varies = entryMajor[i * kCodeFeatureCount + f] != entryMajor[f];
    if (varies) m.feature.push_back(static_cast<std::uint16_t>(f));
  }
  m.ranks.resize(m.feature.size() * e);
  for (std::size_t k = 0; k < m.feature.size(); ++k)
    for (std::size_t i = 0; i < e; ++i) m.ranks[k * e + i] = entryMajor[i * kCodeFeatureCount + m.feature[k]];
  return m;
}

// One GentleBoost candidate: the best threshold of one feature and its responses.
struct StumpFit {
  double score = -1.0;  // weighted squared error removed (larger is better)
  int threshold = 0;    // rank: bit = rank > threshold
  double agree = 0.0, disagree = 0.0;  // f when the pair's bits agree / disagree
};

StumpFit fitFeature(const std::uint8_t* ranks, const Pairs& pairs, const std::vector<double>& w,
                    double totalW, double totalWZ) {
  // Bits disagree exactly for thresholds lo <= t < hi (lo, hi the pair's two ranks): add the
  // pair's weight to that range of thresholds with a difference array.
  std::array<double, kDistanceCapSquared + 2> dw{}, dwz{};
  for (std::size_t i = 0; i < w.size(); ++i) {
    const std::uint8_t ra = ranks[pairs.a[i]], rb = ranks[pairs.b[i]];
    if (ra == rb) continue;
    const std::size_t lo = std::min(ra, rb), hi = std::max(ra, rb);
    const double wz = pairs.z[i] > 0 ? w[i] : -w[i];
    dw[lo] += w[i];
    dw[hi] -= w[i];
    dwz[lo] += wz;
    dwz[hi] -= wz;
  }
  constexpr double kTiny = 1e-12;
  StumpFit best;
  double dW = 0.0, dWZ = 0.0;
  for (int t = 0; t + 1 < kLevels.count; ++t) {
    dW += dw[static_cast<std::size_t>(t)];
    dWZ += dwz[static_cast<std::size_t>(t)];
    if (dW <= kTiny) continue;  // every pair agrees: the constant learner
    const double aW = totalW - dW, aWZ = totalWZ - dWZ;
    const double score = dWZ * dWZ / dW + (aW > kTiny ? aWZ * aWZ / aW : 0.0);
    if (score > best.score) best = {score, t, aW > kTiny ? aWZ / aW : 0.0, dWZ / dW};
  }
  return best;
}

// Picks bit `round`: the best stump over the round's sampled features.
std::pair<std::size_t, StumpFit> boostRound(const FeatureMatrix& m, const Pairs& pairs,
                                            const std::vector<double>& w, int candidates,
                                            int threads, Rng& rng) {
  double totalW = 0.0, totalWZ = 0.0;
  for (std::size_t i = 0; i < w.size(); ++i) {
    totalW += w[i];
    totalWZ += pairs.z[i] > 0 ? w[i] : -w[i];
  }
  std::vector<std::size_t> sampled(static_cast<std::size_t>(candidates));
  for (auto& f : sampled) f = rng.below(m.feature.size());
  std::vector<StumpFit> fits(sampled.size());
  auto work = [&](int t) {
    for (std::size_t c = static_cast<std::size_t>(t); c < sampled.size(); c += static_cast<std::size_t>(threads))
      fits[c] = fitFeature(m.row(sampled[c]), pairs, w, totalW, totalWZ);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work, t);
  work(0);
  for (auto& th : pool) th.join();
  std::size_t best = 0;
  for (std::size_t c = 1; c < fits.size(); ++c)
    if (fits[c].score > fits[best].score) best = c;
  return {sampled[best], fits[best]};
}

void reweight(const std::uint8_t* ranks, const StumpFit& fit, const Pairs& pairs, std::vector<double>& w) {
  double sum = 0.0;
  for (std::size_t i = 0; i < w.size(); ++i) {
    const bool agree = (ranks[pairs.a[i]] > fit.threshold) == (ranks[pairs.b[i]] > fit.threshold);
    const double f = agree ? fit.agree : fit.disagree;
    w[i] *= std::exp(-static_cast<double>(pairs.z[i]) * f);
    sum += w[i];
  }
  for (double& x : w) x /= sum;
}

// Training entries (sorted database indices) and the pairs over them.
void makePairs(const std::vector<std::array<std::uint32_t, 2>>& positives, int negativesPerPositive,
               Rng& rng, std::vector<std::uint32_t>& entries, Pairs& pairs) {
  for (const auto& p : positives) entries.insert(entries.end(), {p[0], p[1]});
  std::sort(entries.begin(), entries.end());
  entries.erase(std::unique(entries.begin(), entries.end()), entries.end());
  auto local = [&](std::uint32_t index) {
    return static_cast<std::uint32_t>(std::lower_bound(entries.begin(), entries.end(), index) - entries.begin());
  };
  for (const auto& p : positives) {
    pairs.a.push_back(local(p[0]));
    pairs.b.push_back(local(p[1]));
    pairs.z.push_back(1);
  }
  const std::size_t negatives = positives.size() * static_cast<std::size_t>(negativesPerPositive);
  for (std::size_t i = 0; i < negatives; ++i) {
    const auto a = static_cast<std::uint32_t>(rng.below(entries.size()));
    auto b = static_cast<std::uint32_t>(rng.below(entries.size() - 1));
    if (b >= a) ++b;  // never a pair of an entry with itself
    pairs.a.push_back(a);
    pairs.b.push_back(b);
    pairs.z.push_back(-1);
  }
}

}  // namespace

Result<TrainedCodes> trainCodes(const DatabaseView& database, const CodeTrainingOptions& options,
                                const Progress& progress) {
  if (Status s = options.validate(); !s) return s;
  if (database.size() < 2) return Status::error(database.sourceName() + ": codes need at least 2 entries");
  const int threads = resolveThreads(options.threads);
  Rng rng(options.seed ^ 0xC0DE5EEDull);
  const std::size_t queryCount =
      options.queries > 0 ? options.queries
                          : std::max<std::size_t>(400, std::min<std::size_t>(2000, database.size() / 50));
  const std::vector<std::uint32_t> queries = sampleDistinct(database.size(), queryCount, rng);
  const auto positives = findPositives(database, queries, options.neighboursPerQuery, threads, progress);
  std::vector<std::uint32_t> entries;
  Pairs pairs;
  if (positives.empty()) return Status::error(database.sourceName() + ": no neighbour pairs to learn codes from");
  makePairs(positives, options.negativesPerPositive, rng, entries, pairs);
  const FeatureMatrix features = computeFeatures(database, entries, threads, progress);
  if (features.feature.empty())
    return Status::error(database.sourceName() + ": every training entry has the same features; cannot learn codes");

  // Positives and negatives start with equal total weight.
  std::vector<double> w(pairs.z.size());
  const double nPos = static_cast<double>(positives.size()), nNeg = static_cast<double>(w.size()) - nPos;
  for (std::size_t i = 0; i < w.size(); ++i) w[i] = pairs.z[i] > 0 ? 0.5 / nPos : 0.5 / nNeg;

  TrainedCodes out;
  for (int bit = 0; bit < options.bits; ++bit) {
    if (progress) progress("learning code bits", static_cast<std::size_t>(bit), static_cast<std::size_t>(options.bits));
    const auto [f, fit] = boostRound(features, pairs, w, options.candidateFeatures, threads, rng);
    out.stumps.push_back(CodeStump{features.feature[f], kLevels.value[static_cast<std::size_t>(fit.threshold)]});
    reweight(features.row(f), fit, pairs, w);
  }
  if (progress) progress("learning code bits", static_cast<std::size_t>(options.bits), static_cast<std::size_t>(options.bits));
  out.stride = codeWords(out.stumps.size()) * 8;
  out.rows = encodeEntries(database, out.stumps, threads, progress);
  return out;
}

std::vector<CodeStump> randomStumps(const DatabaseView& database, int bits, std::uint64_t seed) {
  Rng rng(seed ^ 0x5A5A0001ull);
  const std::vector<std::uint32_t> sample = sampleDistinct(database.size(), 200, rng);
  const FeatureMatrix m = computeFeatures(database, sample, 1, {});
  std::vector<CodeStump> stumps;
  for (int n = 0; n < bits && !m.feature.empty(); ++n) {
    const std::uint16_t feature = m.feature[rng.below(m.feature.size())];
    const auto rank = rng.below(static_cast<std::size_t>(kLevels.count - 1));
    stumps.push_back(CodeStump{feature, kLevels.value[rank]});
  }
  return stumps;
}

std::vector<std::byte> encodeEntries(const DatabaseView& database, std::span<const CodeStump> stumps,
                                     int threads, const Progress& progress) {
  threads = resolveThreads(threads);
  const std::size_t words = codeWords(stumps.size()), stride = words * 8;
  std::vector<std::byte> rows(database.size() * stride);
  struct Scratch {
    TinyImage tiny;
    TinyDistanceField field;
    std::array<std::uint64_t, kMaxCodeBits / 64> code;
  };
  std::vector<std::unique_ptr<Scratch>> scratch;
  for (int t = 0; t < threads; ++t) scratch.push_back(std::make_unique<Scratch>());
  parallelFor(database.size(), threads, "encoding entries", progress, [&](int w, std::size_t i) {
    Scratch& s = *scratch[static_cast<std::size_t>(w)];
    database.tinyImage(i, s.tiny);
    computeDistanceField(s.tiny, s.field);
    computeCode(s.field, stumps, s.code.data());
    for (std::size_t b = 0; b < stride; ++b)  // little-endian words (database_format.h)
      rows[i * stride + b] = static_cast<std::byte>((s.code[b / 8] >> (8 * (b % 8))) & 0xFFu);
  });
  return rows;
}

}  // namespace chromocap::dbbuild
