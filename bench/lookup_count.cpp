// Runs Q full lookups (features, code, Hamming top-300, re-rank, blend of 10 — or the brute-force
// lookup and blend) and prints a checksum, for counting instructions per lookup: under valgrind
// --tool=callgrind on x86, under bench/qemu_insn_count.py for aarch64 (docs/bench-hamming.md
// describes both). Core only, so it cross-builds: the files are read into memory, not mapped.
//
// usage: lookup_count DB QDB <hamming|brute> <queries>
#include "lookup_queries.h"

#include "chromocap/hamming_lookup.h"
#include "chromocap/lookup.h"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <string>

int main(int argc, char** argv) {
  using namespace chromocap;
  if (argc != 5) {
    std::fprintf(stderr, "usage: %s DB QDB <hamming|brute> <queries>\n", argv[0]);
    return 2;
  }
  const bench::AlignedFile dbFile(argv[1]), queryFile(argv[2]);
  // HeaderOnly: a Full check of the file would dominate a count of a few lookups.
  auto db = DatabaseView::open(dbFile.bytes(), argv[1], Verify::HeaderOnly);
  auto queryDb = DatabaseView::open(queryFile.bytes(), argv[2], Verify::HeaderOnly);
  for (const auto* r : {&db, &queryDb})
    if (!*r) {
      std::fprintf(stderr, "%s\n", r->message().c_str());
      return 1;
    }
  const std::vector<TinyImage> queries = bench::queryImages(*queryDb);
  const std::string method = argv[3];
  const std::size_t count = std::strtoul(argv[4], nullptr, 10);
  std::unique_ptr<HammingLookup> hamming;
  std::unique_ptr<BruteForceLookup> brute;
  if (method == "hamming") {
    auto created = HammingLookup::create(*db);
    if (!created) {
      std::fprintf(stderr, "%s\n", created.message().c_str());
      return 1;
    }
    hamming = std::move(*created);
  } else if (method == "brute") {
    brute = std::make_unique<BruteForceLookup>(*db);
  } else {
    std::fprintf(stderr, "method must be hamming or brute, not %s\n", method.c_str());
    return 2;
  }
  std::array<Neighbour, kBlendNeighbours> best{};
  double checksum = 0;
  for (std::size_t q = 0; q < count; ++q) {
    const TinyImage& query = queries[q % queries.size()];
    const std::size_t n = hamming ? hamming->search(query, best) : brute->search(query, best);
    checksum += blendNeighbours(*db, std::span(best).first(n)).pose.sum();
  }
  std::printf("%s: %zu lookups, checksum %.6f\n", method.c_str(), count, checksum);
  return 0;
}
