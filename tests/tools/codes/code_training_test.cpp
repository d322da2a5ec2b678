// §4.2 code learning on a database made by the real builder, queried with held-out images
// (entries of a second database built from another seed, so no query was a training pair):
// determinism, learned codes against random stumps, recall of the Hamming lookup, and the
// tracker's refusal to run the fast path on a database without codes.
#include "assets.h"
#include "code_eval.h"
#include "code_trainer.h"
#include "database_builder.h"

#include "chromocap/hamming_lookup.h"
#include "chromocap/lookup.h"
#include "chromocap/tracker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

namespace chromocap {
namespace {

struct BuiltDatabase {
  std::vector<std::byte> bytes;
  DatabaseView view() const {
    Result<DatabaseView> v = DatabaseView::open(bytes, "built-in-test.chromodb");
    EXPECT_TRUE(v.isOk()) << v.message();
    return std::move(v).value();
  }
};

BuiltDatabase build(std::size_t entries, std::uint64_t seed, int codeBits, int threads = 0) {
  Result<Garment> garment = eval::loadGarment(eval::defaultGarmentPath());
  EXPECT_TRUE(garment.isOk()) << garment.message();
  dbbuild::BuildOptions options;
  options.entries = entries;
  options.seed = seed;
  options.codeBits = codeBits;
  options.threads = threads;
  Result<DatabaseWriter> w = dbbuild::buildDatabase(HandModel::create(190.0f), *garment, options);
  EXPECT_TRUE(w.isOk()) << w.message();
  Result<std::vector<std::byte>> bytes = w->serialise();
  EXPECT_TRUE(bytes.isOk());
  return {std::move(bytes).value()};
}

class CodeTraining : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    db_ = new BuiltDatabase(build(1500, 11, 192));
    queries_ = new BuiltDatabase(build(100, 12, 0));
  }
  static void TearDownTestSuite() {
    delete db_;
    delete queries_;
  }
  static BuiltDatabase* db_;
  static BuiltDatabase* queries_;
};
BuiltDatabase* CodeTraining::db_ = nullptr;
BuiltDatabase* CodeTraining::queries_ = nullptr;

TEST_F(CodeTraining, SameSeedSameCodesWhateverTheThreads) {
  const DatabaseView view = queries_->view();  // small: quick to train on
  dbbuild::CodeTrainingOptions options;
  options.bits = 64;
  options.queries = 60;
  options.seed = 9;
  options.threads = 1;
  auto a = dbbuild::trainCodes(view, options);
  options.threads = 3;
  auto b = dbbuild::trainCodes(view, options);
  options.seed = 10;
  auto c = dbbuild::trainCodes(view, options);
  ASSERT_TRUE(a.isOk() && b.isOk() && c.isOk()) << a.message();
  ASSERT_EQ(a->stumps.size(), 64u);
  bool sameAsOtherSeed = true;
  for (std::size_t n = 0; n < 64; ++n) {
    EXPECT_EQ(a->stumps[n].feature, b->stumps[n].feature) << n;
    EXPECT_EQ(a->stumps[n].threshold, b->stumps[n].threshold) << n;
    sameAsOtherSeed = sameAsOtherSeed && a->stumps[n].feature == c->stumps[n].feature;
  }
  EXPECT_EQ(a->rows, b->rows);
  EXPECT_EQ(a->stride, 8u);
  EXPECT_EQ(a->rows.size(), view.size() * 8);
  EXPECT_FALSE(sameAsOtherSeed) << "the seed should matter";
}

TEST_F(CodeTraining, SameSeedSameFileBytes) {
  const BuiltDatabase a = build(120, 21, 48, 1), b = build(120, 21, 48, 2);
  EXPECT_TRUE(a.view().hasCodes());
  EXPECT_EQ(a.bytes, b.bytes);
}

TEST_F(CodeTraining, BuilderStoresTheCodesItLearned) {
  const DatabaseView view = db_->view();
  ASSERT_TRUE(view.hasCodes());
  EXPECT_EQ(view.codeBits(), 192u);
  EXPECT_EQ(view.codeStride(), 24u);
  // Each stored row is the code of the entry's own features under the stored stumps.
  const auto stumps = databaseStumps(view);
  auto field = std::make_unique<TinyDistanceField>();
  TinyImage tiny;
  for (std::size_t i = 0; i < view.size(); i += 97) {
    view.tinyImage(i, tiny);
    computeDistanceField(tiny, *field);
    std::array<std::uint64_t, 3> code{};
    computeCode(*field, stumps, code.data());
    const auto row = view.code(i);
    for (std::size_t b = 0; b < 24; ++b)
      ASSERT_EQ(std::to_integer<unsigned>(row[b]), (code[b / 8] >> (8 * (b % 8))) & 0xFFu) << i;
  }
}

// Figure 4-6's measure: where the true nearest neighbour lands in the Hamming ranking.
TEST_F(CodeTraining, LearnedCodesRankTrueNeighboursAboveRandomOnes) {
  const DatabaseView db = db_->view(), queries = queries_->view();
  const auto learned = databaseStumps(db);
  const auto random = dbbuild::randomStumps(db, 192, 1);
  BruteForceLookup brute(db);
  auto field = std::make_unique<TinyDistanceField>();
  TinyImage q;
  for (std::size_t bits : {32u, 192u}) {
    const std::span<const CodeStump> l(learned.data(), bits), r(random.data(), bits);
    const auto learnedRows = dbbuild::encodeEntries(db, l, 0);
    const auto randomRows = dbbuild::encodeEntries(db, r, 0);
    double learnedSum = 0, randomSum = 0;
    for (std::size_t i = 0; i < queries.size(); ++i) {
      queries.tinyImage(i, q);
      std::array<Neighbour, 1> nn{};
      ASSERT_EQ(brute.search(q, nn), 1u);
      computeDistanceField(q, *field);
      learnedSum += codes_eval::hammingRank(learnedRows, db.size(), l, *field, nn[0].index);
      randomSum += codes_eval::hammingRank(randomRows, db.size(), r, *field, nn[0].index);
    }
    const double n = static_cast<double>(queries.size());
    std::printf("%zu bits: mean rank of the true NN among %zu entries: learned %.1f, random %.1f\n",
                bits, db.size(), learnedSum / n, randomSum / n);
    // Measured here: 32 bits 9.2 vs 42.5 (4.6x), 192 bits 2.1 vs 3.8 (1.8x): random stumps on
    // distance fields are already decent at 192 bits, the learned bits matter most when short.
    EXPECT_LT(learnedSum, randomSum / (bits == 32 ? 3.5 : 1.4)) << bits << " bits";
  }
}

TEST_F(CodeTraining, HammingLookupFindsTheBruteForceNeighbour) {
  const DatabaseView db = db_->view(), queries = queries_->view();
  BruteForceLookup brute(db);
  auto lookup = HammingLookup::create(db, 100);  // K = 100 of 1500 entries (6.7%)
  ASSERT_TRUE(lookup.isOk()) << lookup.message();
  TinyImage q;
  int found = 0;
  std::size_t exact = 0;
  for (std::size_t i = 0; i < queries.size(); ++i) {
    queries.tinyImage(i, q);
    std::array<Neighbour, 1> a{}, b{};
    ASSERT_EQ(brute.search(q, a), 1u);
    ASSERT_EQ((*lookup)->search(q, b), 1u);
    found += a[0] == b[0];
    exact += (*lookup)->exactDistancesComputed();
  }
  std::printf("Hamming K=100 found the exact NN in %d of %zu queries, %.1f exact distances/query\n",
              found, queries.size(), static_cast<double>(exact) / static_cast<double>(queries.size()));
  EXPECT_GE(found, 97);  // measured 100 of 100
  // The one-sided lower bound spares most of the expensive half of the re-rank.
  EXPECT_LT(exact, queries.size() * 50);
}

TEST_F(CodeTraining, TrackerRefusesHammingWithoutCodesAndPicksItWithCodes) {
  const BuiltDatabase plain = build(30, 13, 0);
  const DatabaseView withCodes = db_->view(), without = plain.view();
  const HandModel model = HandModel::create(190.0f);
  const ColourModel colours;
  CameraIntrinsics camera;
  camera.width = 320;
  camera.height = 240;
  TrackerConfig config;
  config.lookup = LookupMethod::Hamming;
  auto refused = Tracker::create(config, without, model, colours, defaultGlove(), camera);
  ASSERT_FALSE(refused.isOk());
  EXPECT_NE(refused.message().find("built-in-test.chromodb"), std::string::npos) << refused.message();
  EXPECT_NE(refused.message().find("no §4.2 codes"), std::string::npos) << refused.message();

  config.lookup = LookupMethod::Auto;
  auto slow = Tracker::create(config, without, model, colours, defaultGlove(), camera);
  ASSERT_TRUE(slow.isOk()) << slow.message();
  EXPECT_EQ((*slow)->lookupMethod(), LookupMethod::BruteForce);
  auto fast = Tracker::create(config, withCodes, model, colours, defaultGlove(), camera);
  ASSERT_TRUE(fast.isOk()) << fast.message();
  EXPECT_EQ((*fast)->lookupMethod(), LookupMethod::Hamming);
  config.rerank = 0;
  EXPECT_FALSE(Tracker::create(config, withCodes, model, colours, defaultGlove(), camera).isOk());
}

}  // namespace
}  // namespace chromocap
