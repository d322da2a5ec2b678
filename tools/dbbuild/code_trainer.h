// §4.2 code learning: GentleBoost in the similarity-sensitive-coding formulation
// (Shakhnarovich 2005; Torralba, Fergus and Weiss 2008), run by the database builder.
//
// Training pairs come from the database itself. Positives: each of `queries` sampled entries
// with its `neighboursPerQuery` nearest other entries under the Hausdorff-like distance
// (BruteForceLookup over the whole database). Negatives: uniformly random pairs of the
// training entries, `negativesPerPositive` per positive. Pair labels z = +1 / -1.
//
// Bit n is a stump on one feature of code_features.h, b_n(r) = [D^2 > T]. On a pair (a, b) its
// weak learner responds f(a, b) = alpha if b_n(a) == b_n(b) else beta; GentleBoost picks, each
// round, the stump and (alpha, beta) minimising the weighted squared error sum w (z - f)^2, then
// re-weights w *= exp(-z f), so later bits concentrate on the pairs the code still confuses.
// Candidates per round: `candidateFeatures` features drawn at random from those whose value
// varies over the training entries, each tried at every squared-distance threshold (one pass
// over the pairs per feature, with a difference array over the 146 possible squared values).
//
// Deterministic: the same database and options give the same stumps and codes whatever the
// thread count (fixed sampling from the seed, fixed summation order, ties to the lowest
// candidate).
#pragma once

#include "natural_poses.h"

#include "chromocap/database.h"
#include "chromocap/database_writer.h"
#include "chromocap/status.h"

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace chromocap::dbbuild {

struct CodeTrainingOptions {
  int bits = 192;
  // Entries whose neighbours become positives; 0: max(400, min(2000, entries / 50)), so a
  // large database gets more varied pairs (at 100k entries 400 queries left the later bits
  // no better than random ones; docs/bench-codes.md).
  std::size_t queries = 0;
  int neighboursPerQuery = 3;
  int negativesPerPositive = 2;
  int candidateFeatures = 200;
  std::uint64_t seed = 1;
  int threads = 0;  // 0: all hardware threads

  Status validate() const;  // names the offending field
};

struct TrainedCodes {
  std::vector<CodeStump> stumps;
  std::size_t stride = 0;        // bytes per row (DatabaseWriter::setCodes)
  std::vector<std::byte> rows;   // database.size() rows
};

// Learns the stumps on `database` (which need not have codes) and encodes every entry.
// `progress` is called from the calling thread only.
Result<TrainedCodes> trainCodes(const DatabaseView& database, const CodeTrainingOptions& options,
                                const Progress& progress = {});

// The untrained baseline: `bits` stumps on features drawn uniformly from those that vary over
// a sample of the database, thresholds uniform over the squared-distance values 1..399.
std::vector<CodeStump> randomStumps(const DatabaseView& database, int bits, std::uint64_t seed);

// Every entry's code under `stumps`: rows of codeWords(bits) * 8 bytes, in parallel.
std::vector<std::byte> encodeEntries(const DatabaseView& database,
                                     std::span<const CodeStump> stumps, int threads,
                                     const Progress& progress = {});

}  // namespace chromocap::dbbuild
