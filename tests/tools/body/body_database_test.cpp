#include "body_database.h"

#include "chromocap/database.h"
#include "chromocap/hamming_lookup.h"
#include "chromocap/pose_math.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace chromocap::dbbuild {
namespace {

Garment loadGarmentFile(const char* name) {
  std::ifstream in(std::string(std::getenv("CHROMOCAP_SOURCE_DIR")) + "/deploy/garments/" + name);
  std::stringstream s;
  s << in.rdbuf();
  Result<Garment> g = parseGarment(s.str(), name);
  EXPECT_TRUE(g.isOk()) << g.message();
  return *g;
}

TEST(BodyDatabase, NaturalPosesStayWithinTheLimitsAndSamplingSpreadsThem) {
  Result<BodyModel> m = BodyModel::create();
  ASSERT_TRUE(m.isOk());
  const std::vector<BodyPose> pool = naturalBodyPoses(600, 3);
  for (const BodyPose& q : pool) EXPECT_TRUE(q.isApprox(m->clampToLimits(q))) << q.transpose();
  const std::vector<std::size_t> spread = lowDispersionBodySample(*m, pool, 50);
  ASSERT_EQ(spread.size(), 50u);
  // Farthest-point selection: the chosen set's smallest pairwise joint distance beats that of
  // the first 50 poses drawn.
  const auto minDistance = [&](const std::vector<std::size_t>& idx) {
    double best = 1e30;
    for (std::size_t a = 0; a < idx.size(); ++a)
      for (std::size_t b = a + 1; b < idx.size(); ++b) {
        BodyJoints3 ja, jb;
        m->forwardKinematics(pool[idx[a]], ja);
        m->forwardKinematics(pool[idx[b]], jb);
        double s = 0;
        for (int j = 0; j < kBodyJointCount; ++j) s += (ja[static_cast<std::size_t>(j)] - jb[static_cast<std::size_t>(j)]).squaredNorm();
        best = std::min(best, s);
      }
    return best;
  };
  std::vector<std::size_t> first(50);
  for (std::size_t i = 0; i < 50; ++i) first[i] = i;
  EXPECT_GT(minDistance(spread), 2.0 * minDistance(first));
}

TEST(BodyDatabase, BuildWriteOpenRoundTripsEntriesAndLooksThemUp) {
  Result<BodyModel> m = BodyModel::create();
  ASSERT_TRUE(m.isOk());
  const Garment shirt = loadGarmentFile("shirt20.garment");
  BodyBuildOptions o;
  o.entries = 240;
  o.threads = 2;
  o.codeBits = 64;
  Result<DatabaseWriter> w = buildBodyDatabase(*m, shirt, o);
  ASSERT_TRUE(w.isOk()) << w.message();
  Result<std::vector<std::byte>> bytes = w->serialise();
  ASSERT_TRUE(bytes.isOk());
  Result<DatabaseView> db = DatabaseView::open(*bytes, "body.chromodb");
  ASSERT_TRUE(db.isOk()) << db.message();
  ASSERT_EQ(db->size(), 240u);
  EXPECT_TRUE(checkBodyDatabase(*db, shirt).isOk());
  EXPECT_FALSE(checkBodyDatabase(*db, defaultGlove()).isOk());
  EXPECT_TRUE(db->hasCodes());

  // Entry 37 re-rendered from its stored pose gives its stored tiny image, and the lookup of
  // that tiny image finds the entry itself at distance 0.
  BodyEntryRenderer renderer(*m, shirt, o.camera, o.referenceDepthMm);
  const BodyPose stored = db->pose(37);
  Result<DatabaseEntry> again = renderer.render(stored);
  ASSERT_TRUE(again.isOk());
  TinyImage tiny;
  db->tinyImage(37, tiny);
  int differ = 0;
  for (int i = 0; i < kTinyPixels; ++i) differ += tiny.ids[static_cast<std::size_t>(i)] != again->tiny.ids[static_cast<std::size_t>(i)];
  EXPECT_LE(differ, 8);  // the stored pose is fixed point (1e-4 rad, Q14): a few border pixels
  Result<std::unique_ptr<HammingLookup>> lookup = HammingLookup::create(*db, 240);
  ASSERT_TRUE(lookup.isOk());
  std::array<Neighbour, 3> nn{};
  ASSERT_GE((*lookup)->search(tiny, nn), 1u);
  EXPECT_EQ(nn[0].distance, 0u);
  EXPECT_TRUE(db->pose(nn[0].index).segment<13>(6).isApprox(stored.segment<13>(6), 1e-3f));
  for (int k = body_dof::kUsed; k < kDofCount; ++k) EXPECT_EQ(stored[k], 0.0f);
}

TEST(BodyDatabase, TheShapeItWasBuiltWithComesBackFromTheFile) {
  Result<BodyModel> m = BodyModel::create(BodyShape{640.0f, 420.0f});
  ASSERT_TRUE(m.isOk());
  BodyBuildOptions o;
  o.entries = 24;
  o.threads = 2;
  o.codeBits = 64;
  Result<DatabaseWriter> w = buildBodyDatabase(*m, loadGarmentFile("shirt20.garment"), o);
  ASSERT_TRUE(w.isOk()) << w.message();
  Result<std::vector<std::byte>> bytes = w->serialise();
  ASSERT_TRUE(bytes.isOk());
  Result<DatabaseView> db = DatabaseView::open(*bytes, "tall.chromodb");
  ASSERT_TRUE(db.isOk()) << db.message();
  Result<BodyShape> shape = bodyShapeOf(*db);
  ASSERT_TRUE(shape.isOk()) << shape.message();
  EXPECT_FLOAT_EQ(shape->armLengthMm, 640.0f);
  EXPECT_FLOAT_EQ(shape->shoulderWidthMm, 420.0f);
}

TEST(BodyDatabase, AHandGarmentIsRefusedNamingIt) {
  Result<BodyModel> m = BodyModel::create();
  ASSERT_TRUE(m.isOk());
  BodyBuildOptions o;
  o.entries = 10;
  Result<DatabaseWriter> w = buildBodyDatabase(*m, defaultGlove(), o);
  ASSERT_FALSE(w.isOk());
  EXPECT_NE(w.message().find("glove20"), std::string::npos) << w.message();
}

}  // namespace
}  // namespace chromocap::dbbuild
