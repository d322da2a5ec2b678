// The body tracker end to end on simulated two-camera sequences (§6.3): accurate with the
// pose prior and white balance, and better than without them; frames allocate nothing.
#include "body_evaluation.h"
#include "colour_calibration.h"

#include "allocation_counter.h"
#include "body_database.h"
#include "chromocap/body_tracker.h"
#include "sim/body_sequences.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>

namespace chromocap {
namespace {

struct Fixture {
  BodyModel model = *BodyModel::create();
  Garment shirt;
  std::vector<std::byte> bytes;
  ColourModel colours;
  std::optional<DatabaseView> view;

  Fixture() { view.emplace(open()); }
  const DatabaseView& db() const { return *view; }

  DatabaseView open() {
    std::ifstream in(std::string(std::getenv("CHROMOCAP_SOURCE_DIR")) + "/deploy/garments/shirt20.garment");
    std::stringstream s;
    s << in.rdbuf();
    shirt = *parseGarment(s.str(), "shirt20.garment");
    dbbuild::BodyBuildOptions o;
    o.entries = 2000;
    o.threads = 2;
    Result<DatabaseWriter> w = dbbuild::buildBodyDatabase(model, shirt, o);
    EXPECT_TRUE(w.isOk()) << w.message();
    bytes = *w->serialise();
    colours = *eval::fitColourModelFromSimulation(model, shirt);
    return *DatabaseView::open(bytes, "body test database");
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

TEST(BodyTracking, ThePriorAndWhiteBalanceBeatNeitherUnderTheLamp) {
  Fixture& f = fixture();
  bodyeval::EvaluationOptions o;
  o.frames = 90;  // occlusion (reach) and fast arms (jumping jacks)
  Result<std::vector<bodyeval::SequenceScore>> scores =
      bodyeval::evaluate(f.model, f.shirt, f.colours, f.db(), bodyeval::priorComparison(), o);
  ASSERT_TRUE(scores.isOk()) << scores.message();
  const double ours = bodyeval::overallRms(*scores, 0), neither = bodyeval::overallRms(*scores, 1);
  for (const auto& s : *scores)
    for (const auto& c : s.configs) {
      EXPECT_EQ(c.found, c.frames) << s.sequence << " " << c.config;
      std::printf("%s %s: %.1f mm (lookup %.1f mm), %.2f ms\n", s.sequence.c_str(), c.config.c_str(), c.rmsJointMm,
                  c.rmsPriorMm, c.medianMs);
    }
  EXPECT_LT(ours, 30.0);  // issue 11: <= 3 cm (25 mm here, 2,000 entries, under the lamp)
  EXPECT_LT(ours, 0.9 * neither) << "ours " << ours << " mm, neither " << neither << " mm";
}

TEST(BodyTracking, TrackingAFrameAllocatesNothing) {
  Fixture& f = fixture();
  sim::BodySimulationConfig config;
  Result<std::unique_ptr<BodyTracker>> tracker =
      BodyTracker::create(f.model, f.shirt, f.colours, Mat3f::Identity(), f.db(), config.rig);
  ASSERT_TRUE(tracker.isOk()) << tracker.message();
  sim::BodySimulator sim(f.model, f.shirt, config);
  Result<sim::BodySequence> seq = sim::BodySequence::make("jumping-jacks");
  ASSERT_TRUE(seq.isOk());
  std::vector<sim::BodyFrame> frames;
  for (int i = 0; i < 6; ++i) frames.push_back(sim.render(*seq, i * 3));
  (*tracker)->track({frames[0].images[0].view(), frames[0].images[1].view()});
  const long before = testing::allocationCount();
  for (std::size_t i = 1; i < frames.size(); ++i) {
    const BodyTrackResult r = (*tracker)->track({frames[i].images[0].view(), frames[i].images[1].view()});
    EXPECT_TRUE(r.found);
  }
  EXPECT_EQ(testing::allocationCount(), before);
}

TEST(BodyTracking, AHandGarmentOrBadConfigIsRefused) {
  Fixture& f = fixture();
  const StereoRig rig = sim::standardStereoRig();
  Result<std::unique_ptr<BodyTracker>> hand =
      BodyTracker::create(f.model, defaultGlove(), f.colours, Mat3f::Identity(), f.db(), rig);
  ASSERT_FALSE(hand.isOk());
  EXPECT_NE(hand.message().find("not a body garment"), std::string::npos);
  BodyTrackerConfig bad;
  bad.ikIterations = 0;
  Result<std::unique_ptr<BodyTracker>> b = BodyTracker::create(f.model, f.shirt, f.colours, Mat3f::Identity(), f.db(), rig, bad);
  ASSERT_FALSE(b.isOk());
  EXPECT_NE(b.message().find("ikIterations"), std::string::npos);
}

}  // namespace
}  // namespace chromocap
