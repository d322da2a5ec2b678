// Regenerates the numbers of docs/bench-codes.md:
//   codes_bench <database with codes> <held-out query database> [queries]
// 1. rank of the true NN in the Hamming ranking vs code length (prefixes of the learned code:
//    GentleBoost is greedy, so the first L learned bits are the L-bit code), and random stumps;
// 2. recall: how often the Hamming lookup with re-rank K returns the exact NN;
// 3. time per lookup, Hamming + re-rank (K = 300) against brute force.
#include "code_eval.h"
#include "code_trainer.h"

#include "chromocap/hamming_lookup.h"
#include "chromocap/lookup.h"
#include "chromocap/platform/mapped_file.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

namespace chromocap {
namespace {

struct Stats {
  double mean = 0, stddev = 0, median = 0;
};
Stats stats(std::vector<double> v) {
  Stats s;
  for (double x : v) s.mean += x;
  s.mean /= static_cast<double>(v.size());
  for (double x : v) s.stddev += (x - s.mean) * (x - s.mean);
  s.stddev = std::sqrt(s.stddev / static_cast<double>(v.size()));
  std::sort(v.begin(), v.end());
  s.median = v[v.size() / 2];
  return s;
}

// The rows cut to their first `bits` bits, repacked at the stride of a `bits`-bit code.
std::vector<std::byte> prefixRows(std::span<const std::byte> rows, std::size_t n, std::size_t stride,
                                  std::size_t bits) {
  const std::size_t outStride = codeWords(bits) * 8;
  std::vector<std::byte> out(n * outStride);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t b = 0; b < outStride; ++b) {
      const std::size_t bit0 = b * 8;
      std::byte v = rows[i * stride + b];
      if (bit0 >= bits) v = std::byte{0};
      else if (bit0 + 8 > bits) v &= static_cast<std::byte>((1u << (bits - bit0)) - 1u);
      out[i * outStride + b] = v;
    }
  return out;
}

int run(const char* dbPath, const char* queryPath, std::size_t maxQueries) {
  auto db = platform::openDatabase(dbPath, Verify::HeaderOnly);
  auto qdb = platform::openDatabase(queryPath, Verify::HeaderOnly);
  if (!db || !qdb) {
    std::fprintf(stderr, "%s\n", (!db ? db.message() : qdb.message()).c_str());
    return 1;
  }
  const DatabaseView& v = db->view();
  const DatabaseView& qv = qdb->view();
  if (!v.hasCodes()) return std::fprintf(stderr, "%s: no codes\n", dbPath), 1;
  const std::size_t nq = std::min(maxQueries, qv.size());
  std::printf("database %s: %zu entries, %u-bit codes; %zu held-out queries from %s\n", dbPath,
              v.size(), v.codeBits(), nq, queryPath);

  // Exact NN of every query (and the brute-force time).
  BruteForceLookup brute(v);
  std::vector<TinyImage> queries(nq);
  std::vector<Neighbour> truth(nq);
  std::vector<double> bruteUs;
  for (std::size_t i = 0; i < nq; ++i) {
    qv.tinyImage(i, queries[i]);
    std::array<Neighbour, kBlendNeighbours> nn{};  // the tracker's k, as for the Hamming lookup
    const auto t0 = std::chrono::steady_clock::now();
    brute.search(queries[i], nn);
    bruteUs.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    truth[i] = nn[0];
  }

  const auto learned = databaseStumps(v);
  auto field = std::make_unique<TinyDistanceField>();
  std::printf("\n| code | bits | mean rank | std | median |\n|---|---|---|---|---|\n");
  auto rankRow = [&](const char* name, std::span<const CodeStump> stumps, std::span<const std::byte> rows) {
    std::vector<double> ranks;
    for (std::size_t i = 0; i < nq; ++i) {
      computeDistanceField(queries[i], *field);
      ranks.push_back(codes_eval::hammingRank(rows, v.size(), stumps, *field, truth[i].index));
    }
    const Stats s = stats(ranks);
    std::printf("| %s | %zu | %.1f | %.1f | %.1f |\n", name, stumps.size(), s.mean, s.stddev, s.median);
  };
  for (std::size_t bits : {19, 32, 64, 96, 128, 192, 256, 384, 512}) {
    if (bits > learned.size()) break;
    const auto rows = prefixRows(v.codeRows(), v.size(), v.codeStride(), bits);
    rankRow("learned", std::span<const CodeStump>(learned.data(), bits), rows);
  }
  const auto random = dbbuild::randomStumps(v, static_cast<int>(learned.size()), 1);
  const auto randomRows = dbbuild::encodeEntries(v, random, 0);
  for (std::size_t bits : {32, 64, 192}) {
    if (bits > random.size()) break;
    rankRow("random", std::span<const CodeStump>(random.data(), bits),
            prefixRows(randomRows, v.size(), codeWords(random.size()) * 8, bits));
  }

  std::printf("\n| K | recall of the exact NN | exact d(q->e) per query | us per lookup (median) |\n|---|---|---|---|\n");
  for (std::size_t k : {50, 100, 200, 300, 500, 1000}) {
    auto lookup = HammingLookup::create(v, k);
    if (!lookup) return std::fprintf(stderr, "%s\n", lookup.message().c_str()), 1;
    int found = 0;
    std::size_t exact = 0;
    std::vector<double> us;
    for (std::size_t i = 0; i < nq; ++i) {
      std::array<Neighbour, kBlendNeighbours> out{};
      const auto t0 = std::chrono::steady_clock::now();
      (*lookup)->search(queries[i], out);
      us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
      found += out[0] == truth[i];
      exact += (*lookup)->exactDistancesComputed();
    }
    std::printf("| %zu | %.1f%% | %.1f | %.0f |\n", k, 100.0 * found / static_cast<double>(nq),
                static_cast<double>(exact) / static_cast<double>(nq), stats(us).median);
  }
  std::printf("\nbrute force (k = 10): median %.0f us per lookup\n", stats(bruteUs).median);
  return 0;
}

}  // namespace
}  // namespace chromocap

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: codes_bench <database> <query database> [queries]\n");
    return 2;
  }
  return chromocap::run(argv[1], argv[2], argc > 3 ? std::strtoul(argv[3], nullptr, 10) : 200);
}
