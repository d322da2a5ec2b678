#include "ch4_measure.h"

#include "ch4_parallel.h"
#include "ch4_ranks.h"

#include "chromocap/code_features.h"
#include "chromocap/distance_field.h"
#include "chromocap/hamming.h"
#include "chromocap/hamming_lookup.h"
#include "chromocap/tiny_distance.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>

namespace chromocap::eval::ch4 {

namespace {

using Clock = std::chrono::steady_clock;

double microsecondsSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

// Figure 4-5's pose distance (tools/common/coverage.cpp): RMS over the vertex signature, mm.
float rms(const std::vector<float>& a, const std::vector<float>& b) {
  float sum = 0.0f;
  for (std::size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(sum / static_cast<float>(a.size() / 3));
}

struct PoseError {
  const HandModel& model;
  PosedMesh scratch;
  float operator()(const std::vector<float>& truth, const HandPose& pose) {
    return rms(truth, dbbuild::vertexSignature(model, pose, true, scratch));
  }
};

// Everything the passes share.
struct Context {
  Context(const HandModel& m, const DatabaseView& d, const Options& o, const dbbuild::Progress& p)
      : model(m), db(d), options(o), progress(p) {}
  const HandModel& model;
  const DatabaseView& db;
  const Options& options;
  const dbbuild::Progress& progress;
  int threads = 1;
  std::size_t nq = 0;
  std::vector<TinyImage> query;
  std::vector<std::vector<float>> truth;          // query pose signatures
  std::vector<std::vector<Neighbour>> exactNn;    // per query, best first
  std::vector<QueryRecord> records;

  auto reporter(const char* stage, std::size_t total) const {
    return [this, stage, total](std::size_t done) {
      if (progress) progress(stage, done, total);
    };
  }
};

std::size_t maxBlendK(const Options& o) {
  std::size_t k = kBlendNeighbours;
  for (std::size_t b : o.blendK) k = std::max(k, b);
  return k;
}

float blendError(Context& c, PoseError& error, std::size_t q, std::span<const Neighbour> nn) {
  return error(c.truth[q], blendNeighbours(c.db, nn).pose);
}

// The exact neighbours of every query, and the blends of the exact k nearest. Found with
// CandidateReranker over every entry: the same distances and tie order as BruteForceLookup
// (hamming_lookup.h; the test checks it against a plain scan) but several times faster, so the
// exact 25 nearest of 300 queries in 100k entries take seconds, not minutes. BruteForceLookup
// itself is what bruteForceMedianUs() times.
void exactPass(Context& c) {
  const std::size_t want = std::min(maxBlendK(c.options), kMaxNeighbours), n = c.db.size();
  std::vector<std::uint32_t> everyEntry(n);
  for (std::size_t i = 0; i < n; ++i) everyEntry[i] = static_cast<std::uint32_t>(i);
  std::vector<std::unique_ptr<CandidateReranker>> rerankers;
  std::vector<std::unique_ptr<TinyDistanceField>> fields;
  std::vector<PoseError> errors;
  for (int t = 0; t < c.threads; ++t) {
    rerankers.push_back(std::make_unique<CandidateReranker>(c.db, n));
    fields.push_back(std::make_unique<TinyDistanceField>());
    errors.push_back(PoseError{c.model, {}});
  }
  parallelFor(c.nq, c.threads, [&](int w, std::size_t q) {
    const auto worker = static_cast<std::size_t>(w);
    computeDistanceField(c.query[q], *fields[worker]);
    std::vector<Neighbour> nn(want);
    nn.resize(rerankers[worker]->rerank(c.query[q], *fields[worker], everyEntry, nn));
    QueryRecord& r = c.records[q];
    r.exact = nn.front();
    for (std::size_t k : c.options.blendK)
      r.blendMm.push_back(blendError(c, errors[worker], q, std::span<const Neighbour>(nn.data(), std::min(k, nn.size()))));
    r.exactPoseMm = errors[worker](c.truth[q], c.db.pose(r.exact.index));
    c.exactNn[q] = std::move(nn);
  }, c.reporter("exact neighbours", c.nq));
}

// §4.1.3's L2 baseline: entries in the outer loop (each unpacked once), queries inside.
void l2Pass(Context& c) {
  const std::size_t n = c.db.size(), block = 256, blocks = (n + block - 1) / block;
  const Neighbour none{UINT32_MAX, UINT32_MAX};
  std::vector<std::vector<Neighbour>> best(static_cast<std::size_t>(c.threads),
                                           std::vector<Neighbour>(c.nq, none));
  parallelFor(blocks, c.threads, [&](int w, std::size_t b) {
    TinyImage entry;
    std::vector<Neighbour>& mine = best[static_cast<std::size_t>(w)];
    for (std::size_t i = b * block; i < std::min(n, (b + 1) * block); ++i) {
      c.db.tinyImage(i, entry);
      for (std::size_t q = 0; q < c.nq; ++q) {
        const std::uint32_t d = tinyL2Distance(c.query[q], entry);
        if (d < mine[q].distance || (d == mine[q].distance && i < mine[q].index))
          mine[q] = {static_cast<std::uint32_t>(i), d};
      }
    }
  }, c.reporter("L2 neighbours (entries)", blocks));
  PoseError error{c.model, {}};
  auto queryField = std::make_unique<TinyDistanceField>();
  auto entryField = std::make_unique<TinyDistanceField>();
  TinyImage entry;
  for (std::size_t q = 0; q < c.nq; ++q) {
    QueryRecord& r = c.records[q];
    r.l2 = none;
    for (const auto& mine : best)
      if (mine[q].distance < r.l2.distance || (mine[q].distance == r.l2.distance && mine[q].index < r.l2.index))
        r.l2 = mine[q];
    computeDistanceField(c.query[q], *queryField);
    c.db.tinyImage(r.l2.index, entry);
    computeDistanceField(entry, *entryField);
    r.l2Hausdorff = tinyDistance(c.query[q], *queryField, entry, *entryField);
    c.db.tinyImage(r.exact.index, entry);
    r.exactL2 = tinyL2Distance(c.query[q], entry);
    r.l2PoseMm = error(c.truth[q], c.db.pose(r.l2.index));
  }
}

// Figure 4-6 (ch4_ranks.h).
void rankPass(Context& c, const std::vector<std::size_t>& bits) {
  std::vector<std::uint32_t> truth;
  for (const QueryRecord& r : c.records) truth.push_back(r.exact.index);
  CodeRanks ranks = codeRanks(c.db, c.query, truth, bits, c.options.randomStumpSeed, c.threads, c.progress);
  for (std::size_t q = 0; q < c.nq; ++q) {
    c.records[q].learnedRank = std::move(ranks.learned[q]);
    c.records[q].randomRank = std::move(ranks.random[q]);
  }
}

// §4.2 recall and time per K: one thread, the tracker's k = 10, every query.
Status recallPass(Context& c, Results& out) {
  PoseError error{c.model, {}};
  for (std::size_t k : c.options.rerankK) {
    Result<std::unique_ptr<HammingLookup>> lookup = HammingLookup::create(c.db, k);
    if (!lookup) return Status::error(lookup.message());
    RecallRow row;
    row.rerank = k;
    std::vector<double> us, blend;
    double found = 0, top10 = 0, exact = 0;
    for (std::size_t q = 0; q < c.nq; ++q) {
      std::array<Neighbour, kBlendNeighbours> nn{};
      const auto t0 = Clock::now();
      const std::size_t got = (*lookup)->search(c.query[q], nn);
      us.push_back(microsecondsSince(t0));
      exact += static_cast<double>((*lookup)->exactDistancesComputed());
      QueryRecord& r = c.records[q];
      r.hammingBest.push_back(nn[0]);
      found += nn[0] == r.exact;
      const std::size_t truthCount = std::min(kBlendNeighbours, c.exactNn[q].size());
      std::size_t hits = 0;
      for (std::size_t j = 0; j < got; ++j)
        for (std::size_t e = 0; e < truthCount; ++e) hits += nn[j].index == c.exactNn[q][e].index;
      r.top10Found.push_back(static_cast<double>(hits) / static_cast<double>(std::max<std::size_t>(1, truthCount)));
      top10 += r.top10Found.back();
      blend.push_back(blendError(c, error, q, std::span<const Neighbour>(nn.data(), got)));
    }
    const double nq = static_cast<double>(c.nq);
    row.recallPct = 100.0 * found / nq;
    row.top10Pct = 100.0 * top10 / nq;
    row.exactDistancesPerQuery = exact / nq;
    row.medianUs = summarise(us).median;
    out.recall.push_back(row);
    out.speed.blend10Mm.push_back(mean(blend));
    if (c.progress) c.progress(("hamming lookups, K = " + std::to_string(k)).c_str(), c.nq, c.nq);
  }
  return Status::ok();
}

// The blends of HammingLookup(blendRerank)'s neighbours (the tracker's path), in parallel.
Status hammingBlendPass(Context& c) {
  std::vector<std::unique_ptr<HammingLookup>> lookups;
  std::vector<PoseError> errors;
  for (int t = 0; t < c.threads; ++t) {
    Result<std::unique_ptr<HammingLookup>> lookup = HammingLookup::create(c.db, c.options.blendRerank);
    if (!lookup) return Status::error(lookup.message());
    lookups.push_back(std::move(lookup).value());
    errors.push_back(PoseError{c.model, {}});
  }
  const std::size_t want = std::min(maxBlendK(c.options), kMaxNeighbours);
  parallelFor(c.nq, c.threads, [&](int w, std::size_t q) {
    std::vector<Neighbour> nn(want);
    nn.resize(lookups[static_cast<std::size_t>(w)]->search(c.query[q], nn));
    for (std::size_t k : c.options.blendK)
      c.records[q].hammingBlendMm.push_back(blendError(
          c, errors[static_cast<std::size_t>(w)], q, std::span<const Neighbour>(nn.data(), std::min(k, nn.size()))));
  }, c.reporter("hamming blends", c.nq));
  return Status::ok();
}

// One thread, k = 10, the first timedQueries queries: BruteForceLookup (the reference brute
// force, a distance field per surviving entry), the exact scan of every entry with the
// re-rank's representation (CandidateReranker, the fastest exact search we have) and the
// Hamming lookup at every K, interleaved query by query, so that the load of the shared
// machine drifting during the run affects all of them alike. Each K sees each timed query once.
Status timeBaselines(Context& c, SpeedUp& s) {
  BruteForceLookup brute(c.db);
  const std::size_t n = c.db.size(), ks = c.options.rerankK.size();
  std::vector<std::uint32_t> everyEntry(n);
  for (std::size_t i = 0; i < n; ++i) everyEntry[i] = static_cast<std::uint32_t>(i);
  CandidateReranker scan(c.db, n);
  auto field = std::make_unique<TinyDistanceField>();
  std::vector<std::unique_ptr<HammingLookup>> lookups;
  for (std::size_t k : c.options.rerankK) {
    Result<std::unique_ptr<HammingLookup>> lookup = HammingLookup::create(c.db, k);
    if (!lookup) return Status::error(lookup.message());
    lookups.push_back(std::move(lookup).value());
  }
  std::vector<double> bruteUs, scanUs;
  std::vector<std::vector<double>> hammingUs(ks);
  const std::size_t timed = std::min(c.options.timedQueries, c.nq);
  for (std::size_t q = 0; q < timed; ++q) {
    std::array<Neighbour, kBlendNeighbours> nn{};
    auto t0 = Clock::now();
    brute.search(c.query[q], nn);
    bruteUs.push_back(microsecondsSince(t0));
    t0 = Clock::now();
    computeDistanceField(c.query[q], *field);
    scan.rerank(c.query[q], *field, everyEntry, nn);
    scanUs.push_back(microsecondsSince(t0));
    // The baselines streamed the whole database through the caches; the tracker does nothing but
    // lookups, so its code block stays warm. One untimed search restores that, on a query not
    // timed in this round; then K number i runs query q + i, so that every K sees each timed
    // query once and none finds its own candidates cached by a smaller K.
    lookups.back()->search(c.query[(q + ks) % timed], nn);
    for (std::size_t i = 0; i < ks; ++i) {
      const TinyImage& query = c.query[(q + i) % timed];
      t0 = Clock::now();
      lookups[i]->search(query, nn);
      hammingUs[i].push_back(microsecondsSince(t0));
    }
    if (c.progress) c.progress("timing against brute force", q + 1, timed);
  }
  s.bruteMedianUs = summarise(bruteUs).median;
  s.exactScanMedianUs = summarise(scanUs).median;
  for (const auto& us : hammingUs) s.interleavedUs.push_back(summarise(us).median);
  return Status::ok();
}

void aggregate(const Context& c, Results& out) {
  for (std::size_t i = 0; i < out.codeBits.size(); ++i) {
    std::vector<double> learned, random;
    for (const QueryRecord& r : c.records) learned.push_back(r.learnedRank[i]), random.push_back(r.randomRank[i]);
    out.ranks.push_back({out.codeBits[i], summarise(learned), summarise(random)});
  }
  const auto& blendK = c.options.blendK;
  for (std::size_t i = 0; i < blendK.size(); ++i) {
    BlendRow row;
    row.k = blendK[i];
    std::vector<double> exact, hamming;
    for (const QueryRecord& r : c.records) exact.push_back(r.blendMm[i]), hamming.push_back(r.hammingBlendMm[i]);
    row.exactMm = summarise(exact);
    row.hammingMm = summarise(hamming);
    out.blend.push_back(row);
  }
  const auto k1 = std::find(blendK.begin(), blendK.end(), std::size_t{1});
  if (k1 != blendK.end())
    for (BlendRow& row : out.blend) {
      const BlendRow& base = out.blend[static_cast<std::size_t>(k1 - blendK.begin())];
      row.exactGainPct = 100.0 * (base.exactMm.mean - row.exactMm.mean) / base.exactMm.mean;
      row.hammingGainPct = 100.0 * (base.hammingMm.mean - row.hammingMm.mean) / base.hammingMm.mean;
    }
  std::vector<double> hausdorff, l2;
  double same = 0;
  for (const QueryRecord& r : c.records) {
    hausdorff.push_back(r.exactPoseMm);
    l2.push_back(r.l2PoseMm);
    same += r.l2.index == r.exact.index;
  }
  out.metric.hausdorffMm = summarise(hausdorff);
  out.metric.l2Mm = summarise(l2);
  out.metric.closerPct = 100.0 * (out.metric.l2Mm.mean - out.metric.hausdorffMm.mean) / out.metric.l2Mm.mean;
  out.metric.sameNnPct = 100.0 * same / static_cast<double>(c.nq);
}

void speedUps(const Context& c, Results& out) {
  SpeedUp& s = out.speed;
  PoseError error{c.model, {}};
  std::vector<double> exact10;
  for (std::size_t q = 0; q < c.nq; ++q) {
    const std::size_t k = std::min(kBlendNeighbours, c.exactNn[q].size());
    exact10.push_back(error(c.truth[q], blendNeighbours(c.db, std::span<const Neighbour>(c.exactNn[q].data(), k)).pose));
  }
  s.exactBlendErrorMm = mean(exact10);
  for (std::size_t i = 0; i < out.recall.size(); ++i) {
    const RecallRow& row = out.recall[i];
    if (s.recallK == 0 && row.recallPct >= 100.0) {
      s.recallK = row.rerank;
      s.recallUs = s.interleavedUs[i];
    }
    if (s.blendK == 0 && s.blend10Mm[i] <= 1.01 * s.exactBlendErrorMm) {
      s.blendK = row.rerank;
      s.blendUs = s.interleavedUs[i];
      s.blendErrorMm = s.blend10Mm[i];
    }
  }
  if (s.recallUs > 0) s.recallSpeedUp = s.bruteMedianUs / s.recallUs;
  if (s.blendUs > 0) s.blendSpeedUp = s.bruteMedianUs / s.blendUs;
  if (s.recallUs > 0) s.recallSpeedUpOverScan = s.exactScanMedianUs / s.recallUs;
  if (s.blendUs > 0) s.blendSpeedUpOverScan = s.exactScanMedianUs / s.blendUs;
}

}  // namespace

Status Options::validate() const {
  if (maxQueries == 0) return Status::error("maxQueries: must be at least 1");
  for (std::size_t k : rerankK)
    if (k == 0 || k > kHammingMaxK)
      return Status::error("rerankK: " + std::to_string(k) + " is outside 1.." + std::to_string(kHammingMaxK));
  if (blendRerank == 0 || blendRerank > kHammingMaxK)
    return Status::error("blendRerank: outside 1.." + std::to_string(kHammingMaxK));
  for (std::size_t k : blendK)
    if (k == 0 || k > kMaxNeighbours)
      return Status::error("blendK: " + std::to_string(k) + " is outside 1.." + std::to_string(kMaxNeighbours));
  for (std::size_t b : codeBits)
    if (b == 0 || b > kMaxCodeBits) return Status::error("codeBits: " + std::to_string(b) + " is outside 1..512");
  return Status::ok();
}

Stats summarise(std::vector<double> v) {
  Stats s;
  if (v.empty()) return s;
  s.mean = mean(v);
  for (double x : v) s.stddev += (x - s.mean) * (x - s.mean);
  s.stddev = std::sqrt(s.stddev / static_cast<double>(v.size()));
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  s.median = v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
  return s;
}

Result<Results> measureChapter4(const HandModel& model, const DatabaseView& database,
                                const DatabaseView& queries, const Options& options,
                                const dbbuild::Progress& progress) {
  if (Status s = options.validate(); !s) return Status::error("chapter-4 options: " + s.message());
  if (!database.hasCodes())
    return Status::error(database.sourceName() + ": no §4.2 codes (rebuild it with --code-bits 192)");
  if (queries.size() == 0) return Status::error(queries.sourceName() + ": no entries to query with");
  if (queries.metadata().tinySize != database.metadata().tinySize)
    return Status::error(queries.sourceName() + ": tiny images of another size than " + database.sourceName());
  Results out;
  out.options = options;
  out.entries = database.size();
  out.storedCodeBits = database.codeBits();
  out.kernel = kernelName(activeHammingKernel());
  for (std::size_t b : options.codeBits)
    if (b <= database.codeBits()) out.codeBits.push_back(b);
  Context c(model, database, options, progress);
  c.threads = resolveThreads(options.threads);
  c.nq = out.queries = std::min(options.maxQueries, queries.size());
  c.query.resize(c.nq);
  c.exactNn.resize(c.nq);
  c.records.resize(c.nq);
  PosedMesh scratch;
  for (std::size_t q = 0; q < c.nq; ++q) {
    queries.tinyImage(q, c.query[q]);
    c.truth.push_back(dbbuild::vertexSignature(model, queries.pose(q), true, scratch));
  }
  exactPass(c);
  l2Pass(c);
  rankPass(c, out.codeBits);
  if (Status s = hammingBlendPass(c); !s) return s;
  if (Status s = recallPass(c, out); !s) return s;
  if (Status s = timeBaselines(c, out.speed); !s) return s;
  aggregate(c, out);
  speedUps(c, out);
  out.perQuery = std::move(c.records);
  return out;
}

}  // namespace chromocap::eval::ch4
