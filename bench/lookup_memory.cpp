// Memory of the tracker's lookup (issue 3): the database mmap'd read-only as chromocapd does,
// then 1, 10, 100 and 1,000 Hamming lookups (K = 300, blend of 10). Prints, at each step, the
// process's resident set split into file-backed and anonymous pages, its private memory, and
// how much of the database mapping is resident — "a query touches only the codes and the
// re-ranked entries" is checked by the last column, which stays well under the file size while
// the codes (every query scans them) are resident from the first query.
//
// usage: lookup_memory DB QDB [full|header]   (the verification the database is opened with)
#include "lookup_queries.h"

#include "chromocap/hamming_lookup.h"
#include "chromocap/lookup.h"
#include "chromocap/platform/mapped_file.h"

#include <array>
#include <cctype>
#include <cstdlib>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace {

struct Memory {
  long rssKb = 0, rssAnonKb = 0, rssFileKb = 0;  // /proc/self/status
  long privateKb = 0;                             // smaps_rollup Private_Clean + Private_Dirty
  long privateDirtyKb = 0;
  long dbResidentKb = 0;                          // Rss of the database mapping (smaps)
};

long field(const std::string& line, const char* name) {
  if (line.rfind(name, 0) != 0) return -1;
  return std::stol(line.substr(std::string(name).size()));
}

Memory measure(const std::string& dbPath) {
  Memory m;
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (long v = field(line, "VmRSS:"); v >= 0) m.rssKb = v;
    if (long v = field(line, "RssAnon:"); v >= 0) m.rssAnonKb = v;
    if (long v = field(line, "RssFile:"); v >= 0) m.rssFileKb = v;
  }
  std::ifstream rollup("/proc/self/smaps_rollup");
  for (std::string line; std::getline(rollup, line);) {
    if (long v = field(line, "Private_Clean:"); v >= 0) m.privateKb += v;
    if (long v = field(line, "Private_Dirty:"); v >= 0) m.privateKb += v, m.privateDirtyKb = v;
  }
  // The mapping whose header line ends with the database path; its Rss line follows.
  std::ifstream smaps("/proc/self/smaps");
  bool inDb = false;
  for (std::string line; std::getline(smaps, line);) {
    if (!line.empty() && std::isxdigit(static_cast<unsigned char>(line[0])) && line.find('-') < 17) {
      inDb = line.size() >= dbPath.size() && line.compare(line.size() - dbPath.size(), dbPath.size(), dbPath) == 0;
      continue;
    }
    if (long v = field(line, "Rss:"); inDb && v >= 0) m.dbResidentKb += v;
  }
  return m;
}

void print(const char* when, const Memory& m) {
  std::printf("| %-22s | %8.1f | %8.1f | %8.1f | %8.1f | %8.1f | %8.1f |\n", when, m.rssKb / 1024.0,
              m.rssFileKb / 1024.0, m.rssAnonKb / 1024.0, m.privateKb / 1024.0, m.privateDirtyKb / 1024.0,
              m.dbResidentKb / 1024.0);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace chromocap;
  if (argc < 3 || argc > 4) {
    std::fprintf(stderr, "usage: %s DB QDB [full|header]\n", argv[0]);
    return 2;
  }
  const std::string mode = argc == 4 ? argv[3] : "full";
  if (mode != "full" && mode != "header") {
    std::fprintf(stderr, "verification must be full or header, not %s\n", mode.c_str());
    return 2;
  }
  // Real path, as /proc/self/smaps names the mapping.
  char resolved[4096];
  if (!realpath(argv[1], resolved)) {
    std::perror(argv[1]);
    return 1;
  }
  const std::string dbPath = resolved;
  // The queries first, so their pages are not counted against the lookup.
  auto queryDb = platform::openDatabase(argv[2], Verify::Full);
  if (!queryDb) {
    std::fprintf(stderr, "%s\n", queryDb.message().c_str());
    return 1;
  }
  const std::vector<TinyImage> queries = bench::queryImages(queryDb->view());
  const Memory before = measure(dbPath);
  auto db = platform::openDatabase(dbPath, mode == "full" ? Verify::Full : Verify::HeaderOnly);
  if (!db) {
    std::fprintf(stderr, "%s\n", db.message().c_str());
    return 1;
  }
  auto lookup = HammingLookup::create(db->view());
  if (!lookup) {
    std::fprintf(stderr, "%s\n", lookup.message().c_str());
    return 1;
  }
  std::printf("database %s: %zu entries, file %.1f MB, codes %.1f MB; opened with Verify::%s\n", dbPath.c_str(),
              db->view().size(), db->file().bytes().size() / 1048576.0, db->view().codeRows().size() / 1048576.0,
              mode == "full" ? "Full" : "HeaderOnly");
  std::printf("| %-22s | %8s | %8s | %8s | %8s | %8s | %8s |\n", "after", "RSS MB", "file MB", "anon MB",
              "private", "priv.dirty", "db res. MB");
  std::printf("|%s|\n", std::string(24 + 6 * 11 - 1, '-').c_str());
  print("start (queries loaded)", before);
  print("open + create", measure(dbPath));
  std::array<Neighbour, kBlendNeighbours> best{};
  double checksum = 0;
  std::size_t done = 0;
  for (std::size_t target : {1u, 10u, 100u, 1000u}) {
    for (; done < target; ++done) {
      const std::size_t n = (*lookup)->search(queries[done % queries.size()], best);
      checksum += blendNeighbours(db->view(), std::span(best).first(n)).pose.sum();
    }
    const std::string when = std::to_string(target) + (target == 1 ? " query" : " queries");
    print(when.c_str(), measure(dbPath));
  }
  std::printf("checksum %.6f\n", checksum);
  return 0;
}
