#include "pose_library.h"

#include "chromocap/hand_model.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace chromocap::poses {
namespace {

TEST(PoseLibrary, HasTheAlphabetDigitsAndGesturesWithUniqueNames) {
  std::set<std::string> names;
  for (const NamedPose& p : poseLibrary()) {
    EXPECT_TRUE(names.insert(p.name).second) << "duplicate " << p.name;
  }
  for (char c = 'a'; c <= 'z'; ++c) EXPECT_TRUE(names.count(std::string(1, c))) << c;
  for (char c = '0'; c <= '9'; ++c) EXPECT_TRUE(names.count(std::string(1, c))) << c;
  for (const char* g : {"fist", "open", "flat", "spread", "point", "pinch", "ok", "thumbs-up",
                        "grasp-cylinder", "grasp-sphere", "grasp-lateral", "relaxed", "claw"}) {
    EXPECT_TRUE(names.count(g)) << g;
  }
  EXPECT_EQ(findPose("nope"), nullptr);
  ASSERT_NE(findPose("fist"), nullptr);
  EXPECT_EQ(findPose("fist")->name, "fist");
}

TEST(PoseLibrary, PosesAreFingerOnlyAndWithinTheJointLimits) {
  const HandModel m = HandModel::create();
  for (const NamedPose& p : poseLibrary()) {
    EXPECT_EQ(p.pose.head<6>().norm(), 0.0f) << p.name;
    EXPECT_TRUE(m.withinLimits(p.pose, 0.0f)) << p.name;
  }
}

// The shapes are what their names say: a spot check of the geometry.
TEST(PoseLibrary, ShapesMatchTheirNames) {
  const HandModel m = HandModel::create();
  const auto joints = [&](const char* name) {
    Joints3 j;
    m.forwardKinematics(findPose(name)->pose, j);
    return j;
  };
  const auto tip = [](int f) { return static_cast<std::size_t>(1 + 4 * f + 3); };
  // Pinch and OK close the thumb on the index tip.
  for (const char* n : {"pinch", "ok", "f", "9"}) {
    const Joints3 j = joints(n);
    EXPECT_LT((j[tip(0)] - j[tip(1)]).norm(), 15.0f) << n;
  }
  // A fist has every fingertip near the palm; the open hand has them far out.
  const Joints3 fist = joints("fist");
  const Joints3 open = joints("open");
  for (int f = 1; f < kFingerCount; ++f) {
    EXPECT_LT(fist[tip(f)].y(), 130.0f) << f;
    EXPECT_GT(open[tip(f)].y(), 150.0f) << f;
  }
  // Point and 1 extend only the index; V extends index and middle, spread apart.
  for (const char* n : {"point", "1"}) {
    const Joints3 j = joints(n);
    EXPECT_GT(j[tip(1)].y(), 170.0f) << n;
    EXPECT_LT(j[tip(2)].y(), 130.0f) << n;
  }
  const Joints3 v = joints("v");
  EXPECT_GT((v[tip(1)] - v[tip(2)]).norm(), 35.0f);
  // Y and call-me extend thumb and little finger.
  const Joints3 y = joints("y");
  EXPECT_LT(y[tip(4)].x(), -45.0f);
  EXPECT_GT(y[tip(0)].x(), 60.0f);
}

}  // namespace
}  // namespace chromocap::poses
