// The silhouette gate (core/src/tracker/silhouette_gate.h): a glove-coloured object that touches
// the hand is cut at the reach of the last pose's silhouette and every pixel of the hand is
// kept, so the crop's growth across small gaps no longer takes the object in; a prediction that
// explains too little of the frame stands aside.
#include "tracker/silhouette_gate.h"

#include "chromocap/mean_shift_crop.h"

#include <gtest/gtest.h>

#include "allocation_counter.h"
#include "painted_ids.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace chromocap::tracking {
namespace {

using testing::paintHand;

constexpr int kWidth = 640, kHeight = 480;

int countIds(const Image<std::uint8_t>& ids, const ImageRegion& r) {
  int n = 0;
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x) n += ids.at(x, y) != kBackground;
  return n;
}

struct Scene {
  Image<std::uint8_t> silhouette{kWidth, kHeight};  // the last pose's render
  Image<std::uint8_t> ids{kWidth, kHeight};          // this frame's classification
  ImageRegion whole = ImageRegion::whole(kWidth, kHeight);
  Scene() {
    paintHand(silhouette, 200, 150);
    paintHand(ids, 200, 150);
  }
  // A purple box against the palm's right side and below the wrist: one connected component
  // with the hand, 140 x 120 px.
  void addTouchingObject() {
    for (int y = 200; y < 320; ++y)
      for (int x = 256; x < 396; ++x) ids.at(x, y) = 7;
  }
};

TEST(SilhouetteGate, CutsAnObjectTouchingTheHandAndKeepsTheHand) {
  Scene s;
  s.addTouchingObject();
  const ImageRegion hand{200, 150, 256, 240};
  const int handPixels = countIds(s.ids, hand);
  SilhouetteGate gate(kWidth, kHeight, {});
  gate.predict(s.silhouette.view(), s.whole, 90);
  ASSERT_TRUE(gate.armed());
  EXPECT_EQ(gate.reach(), 18);  // 0.2 x the hand's 90 px
  EXPECT_EQ(gate.shiftX(), 0);

  // Without the gate the crop grows from the palm into the object, which touches it.
  MeanShiftParams crop;
  const Crop seed{228.0f, 215.0f, 30.0f};
  Crop before, after;
  ImageRegion boxBefore, boxAfter;
  ASSERT_TRUE(seededCrop(s.ids.view(), seed, crop, before, &boxBefore));
  EXPECT_GE(boxBefore.x1, 300);  // as far as seedReach lets it

  const GateResult g = gate.apply(s.ids.view(), s.whole);
  EXPECT_TRUE(g.applied);
  EXPECT_EQ(countIds(s.ids, hand), handPixels) << "a pixel of the hand was cut";
  // Of the object only a band of the reach (chamfer: at most 8% more) along the hand is left.
  const int reachPx = static_cast<int>(std::ceil(1.08 * gate.reach())) + 1;
  EXPECT_EQ(countIds(s.ids, {256 + reachPx, 200, 396, 320}), 0);
  EXPECT_EQ(countIds(s.ids, {200, 240 + reachPx, 396, 320}), 0);
  EXPECT_GT(g.cut, 140 * 120 / 2);
  EXPECT_EQ(g.kept, countIds(s.ids, s.whole));

  ASSERT_TRUE(seededCrop(s.ids.view(), seed, crop, after, &boxAfter));
  EXPECT_LE(boxAfter.x1, 256 + reachPx);
  EXPECT_LE(boxAfter.y1, 240 + reachPx);
  EXPECT_LT(after.halfSize, 0.75f * before.halfSize);
}

// The prediction is moved by the last frame's motion: a hand that keeps moving stays inside.
TEST(SilhouetteGate, FollowsTheLastMotion) {
  SilhouetteGate gate(kWidth, kHeight, {});
  Image<std::uint8_t> first(kWidth, kHeight), second(kWidth, kHeight), next(kWidth, kHeight);
  paintHand(first, 200, 150);
  paintHand(second, 230, 150);  // 30 px a frame: more than the 18 px reach alone
  paintHand(next, 260, 150);
  const ImageRegion whole = ImageRegion::whole(kWidth, kHeight);
  gate.predict(first.view(), whole, 90);
  gate.predict(second.view(), whole, 90);
  EXPECT_EQ(gate.shiftX(), 30);
  EXPECT_EQ(gate.shiftY(), 0);
  EXPECT_EQ(gate.reach(), 18 + 15);  // plus half the last motion
  const int pixels = countIds(next, whole);
  const GateResult g = gate.apply(next.view(), whole);
  EXPECT_TRUE(g.applied);
  EXPECT_EQ(g.cut, 0);
  EXPECT_EQ(countIds(next, whole), pixels);
}

// A hand far from the prediction (a jump the gate does not explain, or a wrong track): the gate
// stands aside and cuts nothing, so the crop finds the hand as without it.
TEST(SilhouetteGate, StandsAsideWhenThePredictionExplainsTooLittle) {
  Scene s;
  Image<std::uint8_t> far(kWidth, kHeight);
  paintHand(far, 420, 300);
  SilhouetteGate gate(kWidth, kHeight, {});
  gate.predict(s.silhouette.view(), s.whole, 90);
  const int pixels = countIds(far, s.whole);
  const GateResult g = gate.apply(far.view(), s.whole);
  EXPECT_FALSE(g.applied);
  EXPECT_EQ(g.kept, 0);
  EXPECT_EQ(g.cut, 0);
  EXPECT_EQ(countIds(far, s.whole), pixels);

  gate.forget();
  EXPECT_FALSE(gate.armed());
  s.addTouchingObject();
  const int all = countIds(s.ids, s.whole);
  EXPECT_FALSE(gate.apply(s.ids.view(), s.whole).applied);  // no prediction: nothing is cut
  EXPECT_EQ(countIds(s.ids, s.whole), all);
}

// An object that stays against the hand (a hand resting on a mousepad): within the reach it
// adds more glove pixels than a hand's image can gain between two frames, so the gate keeps the
// nearest pixels up to maxGrowth x the predicted area. Without the cap the whole band of the
// reach is admitted, and a pose that grows toward it admits the next band in the next frame.
TEST(SilhouetteGate, AdmitsNoMoreThanTheHandCanGrowInAFrame) {
  Scene s;
  // A box along the whole right side and under the wrist: 3x the band of the touching object.
  for (int y = 150; y < 330; ++y)
    for (int x = 256; x < 400; ++x) s.ids.at(x, y) = 7;
  for (int y = 240; y < 330; ++y)
    for (int x = 160; x < 256; ++x) s.ids.at(x, y) = 8;
  const ImageRegion hand{200, 150, 256, 240};
  const int handPixels = countIds(s.ids, hand);
  const int predicted = countIds(s.silhouette, s.whole);

  Image<std::uint8_t> uncapped = s.ids;
  SilhouetteGateParams loose;
  loose.maxGrowth = 100.0f;
  SilhouetteGate open(kWidth, kHeight, loose);
  open.predict(s.silhouette.view(), s.whole, 90);
  const GateResult u = open.apply(uncapped.view(), s.whole);
  ASSERT_TRUE(u.applied);
  EXPECT_FALSE(u.limited);
  EXPECT_GT(2 * u.kept, 3 * predicted) << "the test's object must reach well into the band";

  SilhouetteGateParams capped;  // the cap is off by default (silhouette_gate_params.h)
  capped.maxGrowth = 1.1f;
  SilhouetteGate gate(kWidth, kHeight, capped);
  gate.predict(s.silhouette.view(), s.whole, 90);
  const GateResult g = gate.apply(s.ids.view(), s.whole);
  ASSERT_TRUE(g.applied);
  EXPECT_TRUE(g.limited);
  EXPECT_LT(g.reach, gate.reach());
  EXPECT_GE(g.reach, 0);
  EXPECT_LE(g.kept, static_cast<int>(capped.maxGrowth * static_cast<float>(predicted)));
  EXPECT_EQ(g.kept, countIds(s.ids, s.whole));
  EXPECT_EQ(countIds(s.ids, hand), handPixels) << "a pixel of the hand was cut";
}

// On the desk the hand's own pixels are about the predicted area: the cap (turned on here)
// changes nothing.
TEST(SilhouetteGate, LeavesAHandThatMovedWithinTheReachWhole) {
  SilhouetteGateParams capped;
  capped.maxGrowth = 1.1f;
  SilhouetteGate gate(kWidth, kHeight, capped);
  Image<std::uint8_t> last(kWidth, kHeight), now(kWidth, kHeight);
  paintHand(last, 200, 150);
  paintHand(now, 210, 156);  // 12 px off: inside the 18 px reach
  const ImageRegion whole = ImageRegion::whole(kWidth, kHeight);
  gate.predict(last.view(), whole, 90);
  const int pixels = countIds(now, whole);
  const GateResult g = gate.apply(now.view(), whole);
  EXPECT_TRUE(g.applied);
  EXPECT_FALSE(g.limited);
  EXPECT_EQ(g.cut, 0);
  EXPECT_EQ(countIds(now, whole), pixels);
}

// Only the rendered region of the silhouette counts (PoseRender writes nothing outside it), and
// an empty render forgets.
TEST(SilhouetteGate, ReadsTheSilhouetteInsideTheRenderedRegionOnly) {
  Scene s;
  SilhouetteGate gate(kWidth, kHeight, {});
  gate.predict(s.silhouette.view(), {0, 0, 100, 100}, 90);
  EXPECT_FALSE(gate.armed());
  gate.predict(s.silhouette.view(), {200, 150, 228, 240}, 90);  // the left half of the hand
  ASSERT_TRUE(gate.armed());
  EXPECT_TRUE(gate.allows(228 + 10, 200));
  EXPECT_FALSE(gate.allows(228 + 30, 200));
}

// The gate's distances against the plain one-pixel-at-a-time 3-4 chamfer (both passes, every
// neighbour relaxed in scan order) over the same box: random blobs, hand sides and regions
// that cut the box at the frame's edge; allows() must agree at every pixel of the box and
// a ring around it.
TEST(SilhouetteGate, DistancesAreThoseOfTheScanOrderChamfer) {
  std::mt19937 rng(17);
  std::uniform_int_distribution<int> px(0, kWidth - 1), py(0, kHeight - 1), size(1, 40), side(10, 200);
  int checked = 0, allowed = 0;
  for (int trial = 0; trial < 12; ++trial) {
    Image<std::uint8_t> silhouette(kWidth, kHeight);
    ImageRegion bounds{kWidth, kHeight, 0, 0};
    const int cx = px(rng), cy = py(rng);
    for (int blob = 0; blob < 6; ++blob) {
      const int x0 = std::clamp(cx + size(rng) - 20, 0, kWidth - 1), y0 = std::clamp(cy + size(rng) - 20, 0, kHeight - 1);
      const int x1 = std::min(x0 + size(rng), kWidth), y1 = std::min(y0 + size(rng), kHeight);
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) silhouette.at(x, y) = 3;
      bounds = {std::min(bounds.x0, x0), std::min(bounds.y0, y0), std::max(bounds.x1, x1), std::max(bounds.y1, y1)};
    }
    const int hand = side(rng);
    SilhouetteGate gate(kWidth, kHeight, {});
    const ImageRegion whole = ImageRegion::whole(kWidth, kHeight);
    gate.predict(silhouette.view(), whole, hand);
    ASSERT_TRUE(gate.armed());
    const SilhouetteGateParams p;
    const int reach = std::max(p.minReach, static_cast<int>(std::lround(p.reachFraction * static_cast<float>(hand))));
    const ImageRegion box = ImageRegion{bounds.x0 - reach, bounds.y0 - reach, bounds.x1 + reach, bounds.y1 + reach}
                                .clippedTo(kWidth, kHeight);
    Image<int> d(kWidth, kHeight);
    for (int y = box.y0; y < box.y1; ++y)
      for (int x = box.x0; x < box.x1; ++x) d.at(x, y) = silhouette.at(x, y) != kBackground ? 0 : 60000;
    const auto relax = [&](int x, int y, int nx, int ny, int step) {
      if (box.contains(nx, ny)) d.at(x, y) = std::min(d.at(x, y), d.at(nx, ny) + step);
    };
    for (int y = box.y0; y < box.y1; ++y)
      for (int x = box.x0; x < box.x1; ++x) {
        relax(x, y, x - 1, y, 3), relax(x, y, x, y - 1, 3), relax(x, y, x - 1, y - 1, 4), relax(x, y, x + 1, y - 1, 4);
      }
    for (int y = box.y1 - 1; y >= box.y0; --y)
      for (int x = box.x1 - 1; x >= box.x0; --x) {
        relax(x, y, x + 1, y, 3), relax(x, y, x, y + 1, 3), relax(x, y, x + 1, y + 1, 4), relax(x, y, x - 1, y + 1, 4);
      }
    for (int y = box.y0 - 2; y < box.y1 + 2; ++y)
      for (int x = box.x0 - 2; x < box.x1 + 2; ++x) {
        const bool expected = box.contains(x, y) && d.at(x, y) <= 3 * reach;
        ASSERT_EQ(gate.allows(x, y), expected) << "trial " << trial << " at " << x << ", " << y;
        ++checked;
        allowed += expected;
      }
  }
  EXPECT_GT(allowed, 0);
  EXPECT_LT(allowed, checked);  // both answers occur
}

TEST(SilhouetteGate, PredictAndApplyAllocateNothing) {
  Scene s;
  s.addTouchingObject();
  SilhouetteGate gate(kWidth, kHeight, {});
  const long before = testing::allocationCount();
  gate.predict(s.silhouette.view(), s.whole, 90);
  const GateResult g = gate.apply(s.ids.view(), s.whole);
  EXPECT_EQ(testing::allocationCount(), before);
  EXPECT_TRUE(g.applied);
}

TEST(SilhouetteGate, SettingsAreValidated) {
  EXPECT_TRUE(validateSilhouetteGateParams({}).isOk());
  SilhouetteGateParams p;
  p.reachFraction = -0.1f;
  EXPECT_NE(validateSilhouetteGateParams(p).message().find("reach_fraction"), std::string::npos);
  p = {};
  p.minReach = 0;
  EXPECT_NE(validateSilhouetteGateParams(p).message().find("min_reach"), std::string::npos);
  p = {};
  p.minExplained = 1.5f;
  EXPECT_NE(validateSilhouetteGateParams(p).message().find("min_explained"), std::string::npos);
  p = {};
  p.maxGrowth = 0.9f;
  EXPECT_NE(validateSilhouetteGateParams(p).message().find("max_growth"), std::string::npos);
}

}  // namespace
}  // namespace chromocap::tracking
