// The default pose -> gamepad / mouse / keyboard mapping does what input_mapping.h promises,
// and is neutral whenever the glove is lost.
#include "chromocap/platform/output/input_mapping.h"
#include "test_poses.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

namespace chromocap {
namespace {

using namespace platform;
using test::curl;
using test::openHand;

bool pressed(const GamepadState& s, int b) { return (s.buttons >> b) & 1u; }

TEST(InputMapping, LostGloveGivesNeutralGamepadEvenWithStaleFields) {
  TrackedPose p = openHand(Vec3f(100, 100, 600));
  curl(p, 1, 1.0f);
  p.found = false;
  const GamepadState s = mapGamepad(p, {});
  for (auto a : s.axes) EXPECT_EQ(a, 0);
  EXPECT_EQ(s.buttons, 0);
  EXPECT_EQ(s.hat, hid::kHatCentred);
  EXPECT_EQ(mapKeyboard(p, {}).keys[0], 0);
}

TEST(InputMapping, WristPositionDrivesLeftStickAndSaturates) {
  MappingConfig c;
  GamepadState s = mapGamepad(openHand(c.centreMm), c);
  EXPECT_EQ(s.axes[0], 0);
  EXPECT_EQ(s.axes[1], 0);
  EXPECT_TRUE(pressed(s, button::kTracked));
  s = mapGamepad(openHand(c.centreMm + Vec3f(c.positionRangeMm / 2, -c.positionRangeMm, 0)), c);
  EXPECT_NEAR(s.axes[0], 16384, 2);  // half right
  EXPECT_EQ(s.axes[1], -32767);      // full up
  s = mapGamepad(openHand(c.centreMm + Vec3f(10 * c.positionRangeMm, 0, 0)), c);
  EXPECT_EQ(s.axes[0], 32767);       // clamped, not wrapped
}

TEST(InputMapping, OrientationDrivesRightStick) {
  MappingConfig c;
  TrackedPose p = openHand(c.centreMm);
  GamepadState s = mapGamepad(p, c);
  for (int i = 3; i < 6; ++i) EXPECT_NEAR(s.axes[i], 0, 2) << i;
  // Rest pose then a 45-degree twist about the hand's own Y (finger) axis: roll -> Ry.
  const Mat3f rest = Eigen::AngleAxisf(3.14159265f, Vec3f::UnitX()).toRotationMatrix();
  const Mat3f twisted = rest * Eigen::AngleAxisf(0.78539816f, Vec3f::UnitY()).toRotationMatrix();
  const Eigen::AngleAxisf aa(twisted);
  p.pose.segment<3>(3) = aa.axis() * aa.angle();
  s = mapGamepad(p, c);
  EXPECT_NEAR(s.axes[4], 16384, 40);
  EXPECT_NEAR(s.axes[3], 0, 40);
  EXPECT_NEAR(s.axes[5], 0, 40);
}

TEST(InputMapping, PinchFistAndOpenHandButtons) {
  MappingConfig c;
  TrackedPose open = openHand();
  GamepadState s = mapGamepad(open, c);
  EXPECT_TRUE(pressed(s, button::kY));
  EXPECT_FALSE(pressed(s, button::kA));
  EXPECT_FALSE(pressed(s, button::kB));

  TrackedPose pinch = openHand();
  pinch.joints3[4] = pinch.joints3[8] + Vec3f(0, 5, 0);  // thumb tip at index tip
  s = mapGamepad(pinch, c);
  EXPECT_TRUE(pressed(s, button::kA));
  EXPECT_FALSE(pressed(s, button::kX));
  EXPECT_EQ(mapKeyboard(pinch, c).keys[0], 0x2C);  // Space

  TrackedPose fist = openHand();
  for (int f = 1; f < 5; ++f) curl(fist, f, 1.0f);
  s = mapGamepad(fist, c);
  EXPECT_TRUE(pressed(s, button::kB));
  EXPECT_FALSE(pressed(s, button::kY));
  for (int f = 1; f < 5; ++f) EXPECT_TRUE(pressed(s, button::kFirstCurl + f));
  EXPECT_FALSE(pressed(s, button::kFirstCurl));  // thumb still straight
}

TEST(InputMapping, FingerGunTriggerAndHatDirection) {
  MappingConfig c;
  TrackedPose gun = openHand();
  for (int f = 2; f < 5; ++f) curl(gun, f, 1.0f);
  GamepadState s = mapGamepad(gun, c);
  EXPECT_TRUE(pressed(s, button::kLb));
  EXPECT_FALSE(pressed(s, button::kRb));
  EXPECT_EQ(s.hat, 0);  // index points up the image (-y): north
  gun.joints3[8] = gun.joints3[5] + Vec3f(30, 0, 0);  // pointing right
  EXPECT_EQ(mapGamepad(gun, c).hat, 2);
  curl(gun, 0, 0.5f);  // thumb folds down: the trigger
  s = mapGamepad(gun, c);
  EXPECT_TRUE(pressed(s, button::kRb));
  EXPECT_FALSE(pressed(s, button::kB));  // index extended: not a fist
}

TEST(InputMapping, MouseMovesRelativelyAndDoesNotJumpAfterLoss) {
  MappingConfig c;
  MouseMapper m(c);
  EXPECT_EQ(m.map(openHand(Vec3f(0, 0, 500))).dx, 0);  // first frame: no reference yet
  MouseState s = m.map(openHand(Vec3f(10, -5, 500)));
  EXPECT_EQ(s.dx, 20);
  EXPECT_EQ(s.dy, -10);
  s = m.map(openHand(Vec3f(10.2f, -5, 500)));  // 0.4 counts: carried, not lost
  EXPECT_EQ(s.dx, 0);
  s = m.map(openHand(Vec3f(10.4f, -5, 500)));
  EXPECT_EQ(s.dx, 0);
  s = m.map(openHand(Vec3f(10.6f, -5, 500)));
  EXPECT_EQ(s.dx, 1);
  TrackedPose lost = openHand();
  lost.found = false;
  s = m.map(lost);
  EXPECT_EQ(s.dx, 0);
  EXPECT_EQ(s.buttons, 0);
  EXPECT_EQ(m.map(openHand(Vec3f(300, 300, 500))).dx, 0);  // reacquired far away: no jump
}

TEST(InputMapping, FistClutchScrollsInsteadOfMoving) {
  MappingConfig c;
  MouseMapper m(c);
  TrackedPose fist = openHand(Vec3f(0, 0, 500));
  for (int f = 1; f < 5; ++f) curl(fist, f, 1.0f);
  m.map(fist);
  fist.pose[1] = -50.0f;  // hand moves up 50 mm
  const MouseState s = m.map(fist);
  EXPECT_EQ(s.dy, 0);
  EXPECT_EQ(s.wheel, 5);
}

TEST(InputMapping, MouseReportsCarryWhatDoesNotFit) {
  MouseState pending;
  pending.dx = 300;
  pending.dy = -10;
  hid::MouseReport r = mouseReportFrom(pending);
  EXPECT_EQ(r.dx, 127);
  EXPECT_EQ(r.dy, -10);
  consumeMouseReport(pending, r);
  EXPECT_EQ(pending.dx, 173);
  EXPECT_EQ(pending.dy, 0);
}

}  // namespace
}  // namespace chromocap
