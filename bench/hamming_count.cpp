// Runs Q queries of the benchmark's problem with one method and prints a checksum. For counting
// instructions per query: run under valgrind --tool=callgrind with Q = 1 and Q = 1 + m, and divide
// the difference by m (setup cancels out). Usage: hamming_count <method> <queries>, where method
// is active, scalar, sse4.2, avx2, avx512-vpopcntdq, neon, faiss or opencv.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "hamming_peers.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s <method> <queries>\n", argv[0]);
    return 2;
  }
  const std::string method = argv[1];
  const std::size_t queries = std::strtoul(argv[2], nullptr, 10);
  const auto problem = chromocap::bench::HammingProblem::random(100000, 3, 300, 64, 2011);

  std::unique_ptr<chromocap::bench::HammingPeer> peer;
  if (method == "faiss") {
    peer = chromocap::bench::makeFaissPeer(problem);
  } else if (method == "opencv") {
    peer = chromocap::bench::makeOpenCvPeer(problem);
  } else if (method == "active") {
    peer = chromocap::bench::makeChromocapPeer(problem, chromocap::activeHammingKernel());
  } else {
    for (chromocap::HammingKernel k : chromocap::availableHammingKernels()) {
      if (method == chromocap::kernelName(k)) peer = chromocap::bench::makeChromocapPeer(problem, k);
    }
  }
  if (!peer) {
    std::fprintf(stderr, "method %s is not available in this build or on this CPU\n", argv[1]);
    return 1;
  }
  std::vector<std::uint32_t> distances;
  unsigned long long checksum = 0;
  for (std::size_t q = 0; q < queries; ++q) {
    peer->search(&problem.queries[(q % problem.numQueries) * problem.words], distances);
    for (std::uint32_t d : distances) checksum = checksum * 31 + d;
  }
  std::printf("%s: %zu queries, checksum %llx\n", peer->name().c_str(), queries, checksum);
  return 0;
}
