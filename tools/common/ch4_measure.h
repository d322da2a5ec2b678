// The thesis' chapter-4 lookup claims (§4.1.3, §4.1.4, §4.2), measured on our data: a database
// with learned codes, queried with the tiny images of a held-out database (another builder
// seed, so no query was a training pair or a database entry); the held-out entries' poses are
// the ground truth.
//
// Measures, per held-out query:
// - the exact nearest neighbour (NN) under the Hausdorff-like distance (the order of
//   BruteForceLookup: distance, then index), and its 25 nearest for blending;
// - Figure 4-6: the 1-based rank of that NN when every entry is sorted by Hamming distance to
//   the query's code, ties with it counting half, for learned codes of L bits (the first L bits
//   of the stored code: GentleBoost is greedy, so they are the L-round code) and for random
//   stumps (dbbuild::randomStumps) of the same lengths;
// - §4.2 recall: whether HammingLookup with re-rank K returns the exact NN as its best (it does
//   exactly when the NN is among the K Hamming candidates), and what fraction of the exact 10
//   nearest are among its 10; its median time per search (one thread, k = 10, the tracker's);
// - brute-force time per search (one thread, k = 10) on the first `timedQueries` queries, and
//   that of the exact scan of every entry with the re-rank's representation, interleaved with
//   the Hamming lookup's at every K (the speed-ups divide these);
// - §4.1.3 Hausdorff-like vs L2: the NN under L2 on id maps, L2 = the number of pixels whose
//   colour ids differ (tinyL2Distance; the squared Euclidean distance of the one-hot colour
//   encodings is exactly twice that, so both give the same neighbour); ties to the lower index;
// - §4.1.4 blending: the pose error of the Eq. 4.1 blend (blendNeighbours) of the k nearest,
//   k in blendK, for the exact neighbours and for HammingLookup's (K = 300).
// Pose error is Figure 4-5's pose distance (tools/common/coverage.h): RMS vertex distance in mm
// between the posed hands, wrist at the origin, global rotation included.
//
// Accuracy numbers are deterministic (integer lookup, fixed query order, per-query slots filled
// in parallel); only the times vary between runs.
#pragma once

#include "natural_poses.h"

#include "chromocap/database.h"
#include "chromocap/hand_model.h"
#include "chromocap/lookup.h"
#include "chromocap/status.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace chromocap::eval::ch4 {

struct Options {
  // Figure 4-6's axis; lengths above the database's code length are dropped.
  std::vector<std::size_t> codeBits{19, 38, 58, 77, 96, 115, 134, 154, 173, 192};
  std::vector<std::size_t> rerankK{50, 100, 200, 300, 500, 1000};  // each 1..kHammingMaxK
  std::vector<std::size_t> blendK{1, 5, 10, 15, 25};               // each 1..kMaxNeighbours
  std::size_t maxQueries = 300;    // the first this many held-out entries
  std::size_t timedQueries = 30;   // brute-force searches timed (the slow part)
  std::size_t blendRerank = 300;   // K of the Hamming lookup whose neighbours are also blended
  std::uint64_t randomStumpSeed = 1;
  int threads = 0;                 // 0: all hardware threads (timed searches use one)

  Status validate() const;         // names the offending field
};

struct Stats {
  double mean = 0, stddev = 0, median = 0;  // population std; median = upper middle element
};
Stats summarise(std::vector<double> values);

// What one held-out query gave.
struct QueryRecord {
  Neighbour exact{};                  // brute-force NN
  std::uint32_t exactL2 = 0;          // its tinyL2Distance
  Neighbour l2{};                     // NN under tinyL2Distance (distance = that L2)
  std::uint32_t l2Hausdorff = 0;      // tinyDistance of the L2 NN
  float exactPoseMm = 0, l2PoseMm = 0;
  std::vector<double> learnedRank;    // per Results::codeBits
  std::vector<double> randomRank;     // per Results::codeBits
  std::vector<Neighbour> hammingBest; // per Options::rerankK: the lookup's best neighbour
  std::vector<double> top10Found;     // per rerankK: fraction of the exact 10 nearest found
  std::vector<float> blendMm;         // per blendK: Eq. 4.1 blend of the exact k nearest
  std::vector<float> hammingBlendMm;  // per blendK: ... of HammingLookup(blendRerank)'s k nearest
};

struct RankRow {
  std::size_t bits = 0;
  Stats learned, random;
};

struct RecallRow {
  std::size_t rerank = 0;               // K
  double recallPct = 0;                 // queries whose best is the exact NN
  double top10Pct = 0;                  // mean fraction of the exact 10 nearest returned
  double exactDistancesPerQuery = 0;    // HammingLookup::exactDistancesComputed, mean
  double medianUs = 0;                  // per search, one thread
};

struct BlendRow {
  std::size_t k = 0;
  Stats exactMm, hammingMm;
  double exactGainPct = 0, hammingGainPct = 0;  // (error at k = 1 - error at k) / error at k = 1
};

struct MetricRow {  // §4.1.3: pose error of the NN each image distance retrieves
  Stats hausdorffMm, l2Mm;
  double closerPct = 0;     // (l2 - hausdorff) / l2 of the means
  double sameNnPct = 0;     // queries for which both give the same entry
};

// "Equal accuracy", two ways. For each, the smallest K of rerankK that meets it (0 if none),
// its median time, and brute force's median time divided by it.
// Each is also given over the exact scan of every entry with the re-rank's representation
// (CandidateReranker over all entries): brute force in the thesis' sense is one baseline, but
// a much faster exact search exists, and the codes' gain over it is the smaller, honest number.
struct SpeedUp {
  // Medians over the first timedQueries queries, one thread, k = 10, measured interleaved
  // (each query: brute force, exact scan, then the Hamming lookup at every K).
  double bruteMedianUs = 0;      // BruteForceLookup
  double exactScanMedianUs = 0;  // distance field + CandidateReranker over every entry
  std::vector<double> interleavedUs;  // per rerankK: the Hamming lookup
  // Recall: the Hamming lookup returned the exact NN for every query.
  std::size_t recallK = 0;
  double recallUs = 0, recallSpeedUp = 0, recallSpeedUpOverScan = 0;
  // Blend: the mean pose error of the k = 10 blend of the lookup's neighbours is within 1% of
  // the blend of the exact 10 nearest (the tracker's output, not just its first neighbour).
  std::size_t blendK = 0;
  double blendUs = 0, blendSpeedUp = 0, blendSpeedUpOverScan = 0, blendErrorMm = 0, exactBlendErrorMm = 0;
  std::vector<double> blend10Mm;  // per rerankK: the mean k = 10 blend error
};

struct Results {
  std::size_t entries = 0, queries = 0;
  unsigned storedCodeBits = 0;
  std::string kernel;              // the Hamming kernel the timed lookups ran
  std::vector<std::size_t> codeBits;
  Options options;
  std::vector<QueryRecord> perQuery;
  std::vector<RankRow> ranks;      // per codeBits
  std::vector<RecallRow> recall;   // per rerankK
  std::vector<BlendRow> blend;     // per blendK
  MetricRow metric;
  SpeedUp speed;
};

// Refuses a database without codes or a query database that is empty or rendered with
// another tiny-image size. `progress` is called from the calling thread only.
Result<Results> measureChapter4(const HandModel& model, const DatabaseView& database,
                                const DatabaseView& queries, const Options& options,
                                const dbbuild::Progress& progress = {});

}  // namespace chromocap::eval::ch4
