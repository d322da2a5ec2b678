#include "sim/body_simulator.h"

#include "chromocap/body_layout.h"
#include "chromocap/garment.h"
#include "sim/body_sequences.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace chromocap::sim {
namespace {

Garment shirt() {
  std::ifstream in(std::string(std::getenv("CHROMOCAP_SOURCE_DIR")) + "/deploy/garments/shirt20.garment");
  std::stringstream s;
  s << in.rdbuf();
  Result<Garment> g = parseGarment(s.str(), "shirt20.garment");
  EXPECT_TRUE(g.isOk()) << g.message();
  return *g;
}

BodyModel body() {
  Result<BodyModel> m = BodyModel::create();
  EXPECT_TRUE(m.isOk());
  return std::move(*m);
}

TEST(BodySimulator, GroundTruthIdMapsAndJointsAgreeWithTheImages) {
  const BodyModel model = body();
  const Garment g = shirt();
  BodySimulationConfig config;
  config.noiseSigma = 0.0f;
  config.shotNoise = 0.0f;
  BodySimulator sim(model, g, config);
  Result<BodySequence> seq = BodySequence::make("reach");
  ASSERT_TRUE(seq.isOk());
  const BodyFrame f = sim.render(*seq, 30);
  for (int v = 0; v < kBodyViews; ++v) {
    const BodyViewTruth& t = f.views[static_cast<std::size_t>(v)];
    int shirt = 0, agree = 0;
    for (int y = 0; y < t.patchIds.height(); ++y)
      for (int x = 0; x < t.patchIds.width(); ++x) {
        const std::uint8_t p = t.patchIds.at(x, y);
        if (p == 0) continue;
        ++shirt;
        EXPECT_EQ(t.colourIds.at(x, y), g.patchColour[p - 1u]);
        // The pixel's dominant channel is its printed colour's (a lit, saturated patch).
        const std::uint8_t* px = f.images[static_cast<std::size_t>(v)].view().pixel(x, y);
        const auto& a = g.albedo[g.patchColour[p - 1u] - 1u];
        const int big = static_cast<int>(std::max_element(a.begin(), a.end()) - a.begin());
        agree += px[big] >= *std::max_element(px, px + 3);
      }
    EXPECT_GT(shirt, 8000) << "view " << v;
    EXPECT_GT(agree, shirt * 9 / 10) << "view " << v;
    // Each 2-D joint is the stage joint seen by that camera, inside the frame.
    for (const Vec2f& j : t.joints2) {
      EXPECT_GT(j.x(), 0.0f);
      EXPECT_LT(j.x(), 640.0f);
      EXPECT_GT(j.y(), 0.0f);
      EXPECT_LT(j.y(), 480.0f);
    }
  }
  // The two cameras see the body from different sides.
  EXPECT_GT((f.views[0].joints2[4] - f.views[1].joints2[4]).norm(), 5.0f);
}

TEST(BodySimulator, AnArmAcrossTheChestHidesTheChestPatches) {
  const BodyModel model = body();
  BodySimulator sim(model, shirt(), {});
  BodyPose q = BodyModel::neutralPose();
  const BodyFrame open = sim.renderPoses({q, q}, 0, 0.0);
  q[body_dof::arm(0, body_dof::kShoulderFlex)] = 1.05f;   // 60 degrees forward
  q[body_dof::arm(0, body_dof::kShoulderTwist)] = 1.22f;  // 70: the forearm turns inward
  q[body_dof::arm(0, body_dof::kElbow)] = 1.75f;          // 100
  const BodyFrame crossed = sim.renderPoses({q, q}, 0, 0.0);
  const auto count = [](const BodyFrame& f, std::uint8_t patch) {
    int n = 0;
    for (std::uint8_t p : std::span(f.views[0].patchIds.data(), 640u * 480u)) n += p == patch;
    return n;
  };
  const int chest = count(open, body_patch::kChestFrontRight) + count(open, body_patch::kChestFrontLeft);
  const int hidden = count(crossed, body_patch::kChestFrontRight) + count(crossed, body_patch::kChestFrontLeft);
  EXPECT_LT(hidden, chest * 8 / 10) << chest << " -> " << hidden;
  EXPECT_GT(count(crossed, body_patch::arm(0, 2)), 100);  // the forearm is what covers it
}

TEST(BodySimulator, TheLampWarmsTheShirtAndTheDelayedViewLags) {
  const BodyModel model = body();
  BodySimulationConfig config;
  config.lamp = true;
  config.view1DelaySeconds = 0.03;
  BodySimulator sim(model, shirt(), config);
  const Vec3f n(0, 0, -1);
  const Vec3f dark = sim.irradiance(n, 0.0), lit = sim.irradiance(n, config.lampPeriodSeconds / 2);
  EXPECT_GT(lit.x() - dark.x(), lit.z() - dark.z());  // tungsten: more red than blue
  Result<BodySequence> seq = BodySequence::make("jumping-jacks");
  ASSERT_TRUE(seq.isOk());
  const BodyFrame f = sim.render(*seq, 10);
  EXPECT_TRUE(f.pose.isApprox(seq->at(10 / 30.0)));
  // View 1 rendered the pose 30 ms later: its right wrist moved from where the truth puts it.
  BodySimulationConfig synced = config;
  synced.view1DelaySeconds = 0.0;
  BodySimulator simSynced(model, shirt(), synced);
  const BodyFrame g = simSynced.render(*seq, 10);
  int differ = 0;
  for (int i = 0; i < 640 * 480; ++i) differ += f.views[1].patchIds.data()[i] != g.views[1].patchIds.data()[i];
  EXPECT_GT(differ, 200);
  EXPECT_FALSE(BodySequence::make("walk").isOk());
}

}  // namespace
}  // namespace chromocap::sim
