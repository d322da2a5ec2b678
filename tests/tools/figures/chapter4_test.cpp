// The chapter-4 measurements (tools/common/ch4_measure.h) and their report files, on a
// 1,000-entry database built by the CLI and 40 held-out queries (another seed): what the numbers
// in docs/figures/ch4 rely on — the "exact" neighbours really are the exact ones under each
// distance, the lookup can never beat them, recall is 100% when K covers the database, k = 1
// blending is the nearest neighbour, the result does not depend on the thread count, and the
// files are written and parse.
#include "ch4_measure.h"
#include "ch4_report.h"

#include "chromocap/distance_field.h"
#include "chromocap/platform/mapped_file.h"
#include "chromocap/platform/png_file.h"
#include "chromocap/tiny_distance.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>

namespace chromocap::eval::ch4 {
namespace {

platform::DatabaseFile open(const char* variable) {
  const char* path = std::getenv(variable);
  if (path == nullptr) {
    ADD_FAILURE() << variable << " is not set (run through ctest)";
    std::abort();
  }
  Result<platform::DatabaseFile> db = platform::openDatabase(path, Verify::Full);
  if (!db) {
    ADD_FAILURE() << db.message();
    std::abort();
  }
  return std::move(db).value();
}

Options smallOptions(int threads) {
  Options o;
  o.codeBits = {19, 64, 192};
  o.rerankK = {50, 300, 1000};  // 1000 = the whole database
  o.blendK = {1, 5, 10, 25};
  o.maxQueries = 40;
  o.timedQueries = 3;
  o.threads = threads;
  return o;
}

class Chapter4 : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    db_.emplace(open("CH4_TEST_DB"));
    queries_.emplace(open("CH4_TEST_QUERIES"));
    model_.emplace(HandModel::create(db_->view().metadata().handLengthMm));
    Result<Results> r = measureChapter4(*model_, db_->view(), queries_->view(), smallOptions(2));
    ASSERT_TRUE(r.isOk()) << r.message();
    results_.emplace(std::move(r).value());
  }
  static void TearDownTestSuite() {
    results_.reset();
    model_.reset();
    queries_.reset();
    db_.reset();
  }
  static const DatabaseView& db() { return db_->view(); }
  static const DatabaseView& queries() { return queries_->view(); }
  static const Results& results() { return *results_; }

  static std::optional<platform::DatabaseFile> db_, queries_;
  static std::optional<HandModel> model_;
  static std::optional<Results> results_;
};
std::optional<platform::DatabaseFile> Chapter4::db_, Chapter4::queries_;
std::optional<HandModel> Chapter4::model_;
std::optional<Results> Chapter4::results_;

TEST_F(Chapter4, ExactNeighboursAreTheFullScanMinimaOfEachDistance) {
  ASSERT_EQ(results().queries, 40u);
  ASSERT_EQ(db().size(), 1000u);
  TinyImage query, entry;
  auto queryField = std::make_unique<TinyDistanceField>();
  auto entryField = std::make_unique<TinyDistanceField>();
  for (std::size_t q = 0; q < 40; q += 8) {  // a full scan in the test itself, for five queries
    queries().tinyImage(q, query);
    computeDistanceField(query, *queryField);
    Neighbour bestHausdorff{0, UINT32_MAX}, bestL2{0, UINT32_MAX};
    for (std::uint32_t i = 0; i < db().size(); ++i) {
      db().tinyImage(i, entry);
      computeDistanceField(entry, *entryField);
      const std::uint32_t h = tinyDistance(query, *queryField, entry, *entryField), l2 = tinyL2Distance(query, entry);
      if (h < bestHausdorff.distance) bestHausdorff = {i, h};
      if (l2 < bestL2.distance) bestL2 = {i, l2};
    }
    EXPECT_EQ(results().perQuery[q].exact, bestHausdorff) << "query " << q;
    EXPECT_EQ(results().perQuery[q].l2, bestL2) << "query " << q;
  }
}

TEST_F(Chapter4, EachDistancesNeighbourIsNeverBeatenUnderItsOwnMetric) {
  for (std::size_t q = 0; q < results().queries; ++q) {
    const QueryRecord& r = results().perQuery[q];
    EXPECT_LE(r.exact.distance, r.l2Hausdorff) << "query " << q;  // Hausdorff-like NN under Hausdorff-like
    EXPECT_LE(r.l2.distance, r.exactL2) << "query " << q;         // L2 NN under L2
    if (r.l2.index == r.exact.index) {
      EXPECT_EQ(r.l2PoseMm, r.exactPoseMm);
    }
    ASSERT_EQ(r.hammingBest.size(), 3u);
    for (const Neighbour& n : r.hammingBest) EXPECT_GE(n.distance, r.exact.distance) << "query " << q;
  }
  EXPECT_GE(results().metric.sameNnPct, 0.0);
  EXPECT_LE(results().metric.sameNnPct, 100.0);
}

TEST_F(Chapter4, RecallIsCompleteWhenTheRerankCoversTheDatabase) {
  const RecallRow& all = results().recall.back();
  ASSERT_EQ(all.rerank, 1000u);
  EXPECT_EQ(all.recallPct, 100.0);
  EXPECT_EQ(all.top10Pct, 100.0);
  for (const QueryRecord& r : results().perQuery) EXPECT_EQ(r.hammingBest.back(), r.exact);
  // Recall cannot fall as K grows (the K candidates are a prefix of the same Hamming order).
  for (std::size_t i = 1; i < results().recall.size(); ++i)
    EXPECT_GE(results().recall[i].recallPct, results().recall[i - 1].recallPct);
  // With every query's NN found, the speed-up by recall is measured at the first such K.
  const SpeedUp& s = results().speed;
  ASSERT_NE(s.recallK, 0u);
  EXPECT_LE(s.recallK, 1000u);
  EXPECT_GT(s.bruteMedianUs, 0.0);
  EXPECT_GT(s.exactScanMedianUs, 0.0);
  EXPECT_EQ(s.interleavedUs.size(), 3u);
  EXPECT_GT(s.recallSpeedUp, 0.0);
}

TEST_F(Chapter4, BlendingOneNeighbourIsTheNearestNeighboursPose) {
  ASSERT_EQ(results().blend.front().k, 1u);
  for (const QueryRecord& r : results().perQuery) EXPECT_NEAR(r.blendMm[0], r.exactPoseMm, 1e-3);
  EXPECT_EQ(results().blend.front().exactGainPct, 0.0);
  // At K = database size the lookup's neighbours are the exact ones, so are its blends
  // (blendRerank is 300 here; checked through the k = 10 blend of the K = 1000 row).
  EXPECT_NEAR(results().speed.blend10Mm.back(), results().speed.exactBlendErrorMm, 1e-6);
}

TEST_F(Chapter4, LearnedCodesRankTheTrueNeighbourHigherWithMoreBitsAndThanRandomStumps) {
  ASSERT_EQ(results().ranks.size(), 3u);
  const RankRow &shortest = results().ranks.front(), &longest = results().ranks.back();
  EXPECT_LT(longest.learned.mean, shortest.learned.mean);
  EXPECT_LT(shortest.learned.mean, shortest.random.mean);
  for (const QueryRecord& r : results().perQuery)
    for (double rank : r.learnedRank) {
      EXPECT_GE(rank, 1.0);
      EXPECT_LE(rank, 1000.0);
    }
}

TEST_F(Chapter4, SameResultsWithOneThread) {
  Result<Results> one = measureChapter4(*model_, db(), queries(), smallOptions(1));
  ASSERT_TRUE(one.isOk()) << one.message();
  for (std::size_t q = 0; q < results().queries; ++q) {
    const QueryRecord &a = one->perQuery[q], &b = results().perQuery[q];
    EXPECT_EQ(a.exact, b.exact);
    EXPECT_EQ(a.l2, b.l2);
    EXPECT_EQ(a.learnedRank, b.learnedRank);
    EXPECT_EQ(a.randomRank, b.randomRank);
    EXPECT_EQ(a.hammingBest, b.hammingBest);
    EXPECT_EQ(a.blendMm, b.blendMm);
    EXPECT_EQ(a.hammingBlendMm, b.hammingBlendMm);
  }
}

TEST_F(Chapter4, RefusesADatabaseWithoutCodes) {
  Result<Results> r = measureChapter4(*model_, queries(), queries(), smallOptions(1));
  ASSERT_FALSE(r.isOk());
  EXPECT_NE(r.message().find("no §4.2 codes"), std::string::npos) << r.message();
  Options bad = smallOptions(1);
  bad.rerankK = {2000};
  r = measureChapter4(*model_, db(), queries(), bad);
  ASSERT_FALSE(r.isOk());
  EXPECT_NE(r.message().find("rerankK"), std::string::npos) << r.message();
}

std::vector<std::vector<std::string>> readCsv(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

TEST_F(Chapter4, ReportFilesAreWrittenAndParse) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "ch4-report";
  std::filesystem::remove_all(dir);
  ASSERT_TRUE(writeChapter4Report(results(), {"db.chromodb", "queries.chromodb", 22}, dir.string()).isOk());
  const std::pair<const char*, std::size_t> csvs[] = {  // file, data rows
      {"rank_vs_bits.csv", 6}, {"recall_vs_k.csv", 3}, {"speedup.csv", 3},
      {"metric.csv", 2},       {"blending.csv", 4},    {"queries.csv", 40}};
  for (const auto& [name, rows] : csvs) {
    const auto table = readCsv(dir / name);
    ASSERT_EQ(table.size(), rows + 1) << name;
    for (const auto& row : table) EXPECT_EQ(row.size(), table.front().size()) << name;
    for (std::size_t i = 1; i < table.size(); ++i)
      for (std::size_t c = 1; c < table[i].size(); ++c) {
        char* end = nullptr;
        std::strtod(table[i][c].c_str(), &end);
        EXPECT_EQ(*end, '\0') << name << " row " << i << ": " << table[i][c];
      }
  }
  const auto recall = readCsv(dir / "recall_vs_k.csv");
  EXPECT_EQ(recall[3][0], "1000");
  EXPECT_EQ(recall[3][1], "100.00");
  for (const char* png : {"rank_vs_bits.png", "recall_vs_k.png", "blending.png"}) {
    Result<RgbImage> image = platform::readPng((dir / png).string());
    ASSERT_TRUE(image.isOk()) << image.message();
    EXPECT_EQ(image->width(), 900);
  }
  std::ifstream md(dir / "chapter4.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  for (const char* heading : {"## Thesis vs ours", "## Figure 4-6", "## Recall and time", "## Speed-up at equal accuracy",
                              "## Hausdorff-like distance vs L2", "## Blending"})
    EXPECT_NE(text.find(heading), std::string::npos) << heading;
}

}  // namespace
}  // namespace chromocap::eval::ch4
