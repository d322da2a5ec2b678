// The full §4.2 lookup on a real database (issue 3): query features (distance field), code,
// Hamming top-K over every entry, exact re-rank, Eq. 4.1 blend of the best 10 — against the
// brute-force lookup over the same mmap'd file in the same run, plus each stage alone.
//
// usage: lookup_bench --db=DB --queries=QDB [Google Benchmark flags]
//   DB: a database with codes (chromocap db build); QDB: held-out entries (another seed).
#include "lookup_queries.h"

#include "chromocap/code_features.h"
#include "chromocap/hamming.h"
#include "chromocap/hamming_lookup.h"
#include "chromocap/lookup.h"
#include "chromocap/platform/mapped_file.h"

#include <benchmark/benchmark.h>

#include <array>
#include <cstdio>
#include <cstring>
#include <string>

namespace chromocap::bench {
namespace {

struct Fixture {
  const DatabaseView* db = nullptr;
  std::vector<TinyImage> queries;
};
Fixture fixture;

const TinyImage& nextQuery(std::size_t& q) {
  const TinyImage& image = fixture.queries[q];
  q = (q + 1) % fixture.queries.size();
  return image;
}

void fullHamming(benchmark::State& state) {
  auto lookup = HammingLookup::create(*fixture.db, static_cast<std::size_t>(state.range(0)));
  if (!lookup) return state.SkipWithError(lookup.message().c_str());
  std::array<Neighbour, kBlendNeighbours> best{};
  std::size_t q = 0, exact = 0;
  for (auto _ : state) {
    const std::size_t n = (*lookup)->search(nextQuery(q), best);
    BlendedEstimate estimate = blendNeighbours(*fixture.db, std::span(best).first(n));
    benchmark::DoNotOptimize(estimate);
    exact += (*lookup)->exactDistancesComputed();
  }
  state.counters["exact_per_query"] = static_cast<double>(exact) / static_cast<double>(state.iterations());
}

void fullBruteForce(benchmark::State& state) {
  BruteForceLookup lookup(*fixture.db);
  std::array<Neighbour, kBlendNeighbours> best{};
  std::size_t q = 0;
  for (auto _ : state) {
    const std::size_t n = lookup.search(nextQuery(q), best);
    BlendedEstimate estimate = blendNeighbours(*fixture.db, std::span(best).first(n));
    benchmark::DoNotOptimize(estimate);
  }
}

// The stages one by one, with the same public pieces HammingLookup uses.
struct Stages {
  std::vector<CodeStump> stumps;
  std::size_t words = 0;
  std::unique_ptr<TinyDistanceField> field = std::make_unique<TinyDistanceField>();
  std::array<std::uint64_t, codeWords(kMaxCodeBits)> code{};
  std::vector<HammingCandidate> candidates = std::vector<HammingCandidate>(kDefaultRerank);
  std::vector<std::uint32_t> indices = std::vector<std::uint32_t>(kDefaultRerank);
  const std::uint64_t* rows() const {
    return static_cast<const std::uint64_t*>(static_cast<const void*>(fixture.db->codeRows().data()));
  }
  Stages() : stumps(databaseStumps(*fixture.db)), words(codeWords(stumps.size())) {}
  std::size_t scan(const TinyImage& query) {
    computeDistanceField(query, *field);
    computeCode(*field, stumps, code.data());
    const std::size_t n = hammingTopK(rows(), fixture.db->size(), words, code.data(), kDefaultRerank, candidates.data());
    for (std::size_t c = 0; c < n; ++c) indices[c] = candidates[c].index;
    return n;
  }
};

void stageField(benchmark::State& state) {
  Stages s;
  std::size_t q = 0;
  for (auto _ : state) {
    computeDistanceField(nextQuery(q), *s.field);
    benchmark::DoNotOptimize(s.field->squared.data());
  }
}

void stageCode(benchmark::State& state) {
  Stages s;
  std::size_t q = 0;
  computeDistanceField(nextQuery(q), *s.field);
  for (auto _ : state) {
    computeCode(*s.field, s.stumps, s.code.data());
    benchmark::DoNotOptimize(s.code.data());
  }
}

void stageScan(benchmark::State& state) {
  Stages s;
  std::size_t q = 0;
  computeDistanceField(nextQuery(q), *s.field);
  computeCode(*s.field, s.stumps, s.code.data());
  for (auto _ : state) {
    const std::size_t n =
        hammingTopK(s.rows(), fixture.db->size(), s.words, s.code.data(), kDefaultRerank, s.candidates.data());
    benchmark::DoNotOptimize(n);
  }
}

// The re-rank of the K = 300 Hamming candidates, cycling over the queries (candidates
// computed outside the timed region).
void stageRerank(benchmark::State& state) {
  Stages s;
  struct Prepared {
    std::unique_ptr<TinyDistanceField> field;
    std::vector<std::uint32_t> candidates;
  };
  std::vector<Prepared> prepared;
  for (std::size_t q = 0; q < fixture.queries.size(); ++q) {
    const std::size_t n = s.scan(fixture.queries[q]);
    prepared.push_back({std::make_unique<TinyDistanceField>(*s.field),
                        std::vector<std::uint32_t>(s.indices.begin(), s.indices.begin() + static_cast<std::ptrdiff_t>(n))});
  }
  CandidateReranker reranker(*fixture.db, kDefaultRerank);
  std::array<Neighbour, kBlendNeighbours> best{};
  std::size_t q = 0;
  for (auto _ : state) {
    const Prepared& p = prepared[q];
    benchmark::DoNotOptimize(reranker.rerank(fixture.queries[q], *p.field, p.candidates, best));
    q = (q + 1) % prepared.size();
  }
}

void stageBlend(benchmark::State& state) {
  auto lookup = HammingLookup::create(*fixture.db);
  if (!lookup) return state.SkipWithError(lookup.message().c_str());
  std::array<Neighbour, kBlendNeighbours> best{};
  std::size_t q = 0;
  const std::size_t n = (*lookup)->search(nextQuery(q), best);
  for (auto _ : state) {
    BlendedEstimate estimate = blendNeighbours(*fixture.db, std::span(best).first(n));
    benchmark::DoNotOptimize(estimate);
  }
}

// Strips --db= and --queries= from argv (Google Benchmark rejects flags it does not know).
std::string takeFlag(int& argc, char** argv, const char* name) {
  const std::size_t len = std::strlen(name);
  for (int i = 1; i < argc; ++i)
    if (std::strncmp(argv[i], name, len) == 0) {
      std::string value = argv[i] + len;
      for (int j = i; j + 1 < argc; ++j) argv[j] = argv[j + 1];
      --argc;
      return value;
    }
  return {};
}

}  // namespace
}  // namespace chromocap::bench

int main(int argc, char** argv) {
  using namespace chromocap;
  const std::string dbPath = bench::takeFlag(argc, argv, "--db="), queryPath = bench::takeFlag(argc, argv, "--queries=");
  benchmark::Initialize(&argc, argv);
  if (dbPath.empty() || queryPath.empty()) {
    std::fprintf(stderr, "usage: %s --db=DB --queries=QDB [benchmark flags]\n", argv[0]);
    return 2;
  }
  auto db = platform::openDatabase(dbPath, Verify::Full);
  auto queries = platform::openDatabase(queryPath, Verify::Full);
  for (const auto* r : {&db, &queries})
    if (!*r) {
      std::fprintf(stderr, "%s\n", r->message().c_str());
      return 1;
    }
  bench::fixture.db = &db->view();
  bench::fixture.queries = bench::queryImages(queries->view());
  std::printf("database %s: %zu entries, %u code bits, %zu bytes; %zu queries; Hamming kernel %s\n",
              dbPath.c_str(), db->view().size(), db->view().codeBits(), db->file().bytes().size(),
              bench::fixture.queries.size(), kernelName(activeHammingKernel()));
  benchmark::RegisterBenchmark("FullLookup/Hamming", bench::fullHamming)->Arg(100)->Arg(300)->ArgName("K");
  benchmark::RegisterBenchmark("FullLookup/BruteForce", bench::fullBruteForce)->Iterations(20);
  benchmark::RegisterBenchmark("Stage/QueryDistanceField", bench::stageField);
  benchmark::RegisterBenchmark("Stage/QueryCode", bench::stageCode);
  benchmark::RegisterBenchmark("Stage/HammingTop300", bench::stageScan);
  benchmark::RegisterBenchmark("Stage/Rerank300", bench::stageRerank);
  benchmark::RegisterBenchmark("Stage/Blend10", bench::stageBlend);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
