// Hamming top-300 over 100,000 x 192-bit codes, one thread, one query at a time (issue 3): every
// chromocap kernel available here, FAISS IndexBinaryFlat and OpenCV BFMatcher on the same data in
// the same run. Each peer's results are checked against ours before anything is timed.
#include <benchmark/benchmark.h>

#include <cstdio>

#include "hamming_peers.h"

namespace {

using chromocap::bench::HammingPeer;
using chromocap::bench::HammingProblem;

constexpr std::size_t kCodes = 100000;
constexpr std::size_t kWords = 3;  // 192 bits
constexpr std::size_t kK = 300;
constexpr std::size_t kQueries = 64;

void runPeer(benchmark::State& state, HammingPeer* peer, const HammingProblem* p) {
  std::vector<std::uint32_t> distances;
  distances.reserve(p->k);
  std::size_t q = 0;
  for (auto _ : state) {
    peer->search(&p->queries[q * p->words], distances);
    benchmark::DoNotOptimize(distances.data());
    benchmark::ClobberMemory();
    q = (q + 1) % p->numQueries;
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(p->n));
}

// The raw scan alone, to show how the time splits between distances and selection.
void runScan(benchmark::State& state, chromocap::HammingKernel kernel, const HammingProblem* p) {
  std::vector<std::uint16_t> d(p->n);
  std::size_t q = 0;
  for (auto _ : state) {
    chromocap::hammingDistances(kernel, p->codes(), p->n, p->words, &p->queries[q * p->words],
                                d.data());
    benchmark::DoNotOptimize(d.data());
    benchmark::ClobberMemory();
    q = (q + 1) % p->numQueries;
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(p->n));
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  static const HammingProblem problem = HammingProblem::random(kCodes, kWords, kK, kQueries, 2011);

  static std::vector<std::unique_ptr<HammingPeer>> peers;
  peers.push_back(chromocap::bench::makeChromocapPeer(problem, chromocap::activeHammingKernel()));
  for (chromocap::HammingKernel k : chromocap::availableHammingKernels()) {
    peers.push_back(chromocap::bench::makeChromocapPeer(problem, k));
  }
  auto faiss = chromocap::bench::makeFaissPeer(problem);
  auto opencv = chromocap::bench::makeOpenCvPeer(problem);
  std::printf("peers: FAISS %s, OpenCV %s; active kernel %s\n",
              faiss ? "built in" : "NOT BUILT (libfaiss-dev missing)",
              opencv ? "built in" : "NOT BUILT (libopencv-dev missing)",
              chromocap::kernelName(chromocap::activeHammingKernel()));
  if (faiss) peers.push_back(std::move(faiss));
  if (opencv) peers.push_back(std::move(opencv));

  for (std::size_t i = 0; i < peers.size(); ++i) {
    chromocap::bench::verifyAgainstReference(problem, *peers[i], 8);
    const std::string name = (i == 0 ? std::string("topk/chromocap/active") : "topk/" + peers[i]->name());
    benchmark::RegisterBenchmark(name.c_str(), runPeer, peers[i].get(), &problem)
        ->Unit(benchmark::kMicrosecond);
  }
  for (chromocap::HammingKernel k : chromocap::availableHammingKernels()) {
    const std::string name = std::string("scan/chromocap/") + chromocap::kernelName(k);
    benchmark::RegisterBenchmark(name.c_str(), runScan, k, &problem)->Unit(benchmark::kMicrosecond);
  }
  std::printf("verified: every peer returns the scalar reference's distance multiset\n");
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
