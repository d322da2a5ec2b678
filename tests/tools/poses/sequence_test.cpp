#include "sequence.h"

#include "chromocap/camera.h"
#include "chromocap/hand_model.h"
#include "chromocap/pose_math.h"
#include "pose_library.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <set>

namespace chromocap::poses {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

Sequence makeOrDie(std::string_view name, int frames, std::uint64_t seed) {
  Result<Sequence> s = Sequence::make(name, frames, seed);
  EXPECT_TRUE(s.isOk()) << s.message();
  return std::move(s).value();
}

// Frames long enough to cover the alphabet once (26 letters x 1.05 s).
constexpr int kFrames = 840;

TEST(Sequence, NamesAreThoseOfFigure6_7AndUnknownNamesAreRefused) {
  EXPECT_EQ(Sequence::names(),
            (std::vector<std::string>{"rigid", "open-close", "jiggle", "alphabet", "medley"}));
  const Result<Sequence> bad = Sequence::make("waltz", 10, 1);
  ASSERT_FALSE(bad.isOk());
  EXPECT_EQ(bad.message(),
            "unknown sequence 'waltz' (valid: rigid, open-close, jiggle, alphabet, medley)");
  EXPECT_FALSE(Sequence::make("rigid", 0, 1).isOk());
  EXPECT_FALSE(Sequence::make("rigid", 10, 1, 0.0f).isOk());
  const Sequence s = makeOrDie("jiggle", 90, 5);
  EXPECT_EQ(s.name(), "jiggle");
  EXPECT_EQ(s.frameCount(), 90);
  EXPECT_FLOAT_EQ(s.fps(), 30.0f);
}

TEST(Sequence, IsDeterministicFromTheSeed) {
  for (const std::string& name : Sequence::names()) {
    const Sequence a = makeOrDie(name, 120, 42);
    const Sequence b = makeOrDie(name, 120, 42);
    const Sequence c = makeOrDie(name, 120, 43);
    float differs = 0.0f;
    for (int i = 0; i < 120; ++i) {
      ASSERT_EQ(a.frame(i), b.frame(i)) << name << " frame " << i;
      differs = std::max(differs, (a.frame(i) - c.frame(i)).norm());
    }
    EXPECT_GT(differs, 1.0f) << name;
  }
}

// Every joint of every frame projects inside the default 640x480 view with a margin, for the
// typical hand and the largest the sequences are designed for; finger angles stay in limits.
TEST(Sequence, KeepsTheWholeHandInViewAndWithinLimits) {
  const CameraIntrinsics camera;
  const double margin = 4.0;
  const std::array<HandModel, 2> models = {HandModel::create(190.0f),
                                           HandModel::create(kMaxHandLengthMm)};
  for (const std::string& name : Sequence::names()) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      const Sequence s = makeOrDie(name, kFrames, seed);
      for (const HandModel& model : models) {
        Joints3 j;
        double worst = 1e9;
        for (int i = 0; i < s.frameCount(); ++i) {
          const HandPose q = s.frame(i);
          ASSERT_TRUE(model.withinLimits(q)) << name << " frame " << i;
          model.forwardKinematics(q, j);
          for (const Vec3f& p : j) {
            ASSERT_GT(p.z(), 300.0f);
            const Vec2d px = camera.project(p.cast<double>());
            worst = std::min({worst, px.x(), px.y(), camera.width - 1 - px.x(),
                              camera.height - 1 - px.y()});
          }
        }
        EXPECT_GE(worst, margin) << name << " seed " << seed << " hand " << model.handLengthMm();
      }
    }
  }
}

TEST(Sequence, MovesInsideTheDeskWorkspace) {
  const Workspace w;
  for (const std::string& name : Sequence::names()) {
    const Sequence s = makeOrDie(name, kFrames, 9);
    Eigen::AlignedBox3f visited;
    for (int i = 0; i < s.frameCount(); ++i) {
      const HandPose q = s.frame(i);
      const Vec3f centre = q.head<3>() + poseRotation(q) * Vec3f(0, 95, 0);
      EXPECT_TRUE((centre.array() >= (w.centre - 0.5f * w.size).array() - 1e-2f).all() &&
                  (centre.array() <= (w.centre + 0.5f * w.size).array() + 1e-2f).all())
          << name << " frame " << i;
      visited.extend(centre);
    }
    // Global motion is real, not a hand parked in the middle.
    EXPECT_GT(visited.sizes().maxCoeff(), 40.0f) << name;
  }
}

// Smooth: bounded joint speed and acceleration at 30 fps, and continuity between frames
// (sub-frame times for motion blur).
TEST(Sequence, IsSmoothInTime) {
  const HandModel model = HandModel::create();
  for (const std::string& name : Sequence::names()) {
    const Sequence s = makeOrDie(name, kFrames, 4);
    Joints3 prev, cur, next;
    float maxSpeed = 0.0f, maxAccel = 0.0f, maxAngle = 0.0f;
    model.forwardKinematics(s.frame(0), cur);
    model.forwardKinematics(s.frame(1), next);
    for (int i = 1; i + 1 < s.frameCount(); ++i) {
      prev = cur;
      cur = next;
      model.forwardKinematics(s.frame(i + 1), next);
      for (std::size_t k = 0; k < cur.size(); ++k) {
        maxSpeed = std::max(maxSpeed, (next[k] - cur[k]).norm());
        maxAccel = std::max(maxAccel, (next[k] - 2 * cur[k] + prev[k]).norm());
      }
      maxAngle = std::max(maxAngle, (s.frame(i + 1) - s.frame(i)).tail<20>().cwiseAbs().maxCoeff());
    }
    EXPECT_LT(maxSpeed, 20.0f) << name << " mm/frame";
    EXPECT_LT(maxAccel, 6.0f) << name << " mm/frame^2";
    EXPECT_LT(maxAngle, 0.15f) << name << " rad/frame";
    const HandPose a = s.at(1.0), b = s.at(1.0 + 1e-3);
    EXPECT_LT((a - b).norm(), 0.6f) << name;
    EXPECT_GT((a - b).norm(), 0.0f) << name;
  }
}

TEST(Sequence, RigidKeepsOneShapeAndTurnsAllTheWayRound) {
  const Sequence s = makeOrDie("rigid", 1800, 6);
  std::set<int> rollBins;
  bool palm = false, back = false;
  for (int i = 0; i < s.frameCount(); ++i) {
    const HandPose q = s.frame(i);
    ASSERT_LT((q.tail<20>() - findPose("open")->pose.tail<20>()).norm(), 1e-5f) << "frame " << i;
    const Vec3f fingers = poseRotation(q) * Vec3f::UnitY();
    rollBins.insert(static_cast<int>(std::floor((std::atan2(fingers.y(), fingers.x()) + kPi) /
                                                (kPi / 6))));
    const float dorsal = (poseRotation(q) * Vec3f::UnitZ()).z();
    palm = palm || dorsal > 0.7f;
    back = back || dorsal < -0.7f;
  }
  EXPECT_GE(rollBins.size(), 11u);
  EXPECT_TRUE(palm);
  EXPECT_TRUE(back);
}

TEST(Sequence, AlphabetSpellsAtoZAndOpenCloseAlternates) {
  const Sequence a = makeOrDie("alphabet", kFrames, 2);
  for (int k = 0; k < 26; ++k) {
    const char letter[2] = {static_cast<char>('a' + k), 0};
    const HandPose q = a.at(3 * k * 0.35);
    EXPECT_LT((q.tail<20>() - findPose(letter)->pose.tail<20>()).norm(), 1e-4f) << letter;
  }
  const Sequence oc = makeOrDie("open-close", kFrames, 2);
  for (int k = 0; k < 10; ++k) {
    const HandPose q = oc.at(3 * k * 0.35);
    EXPECT_LT((q.tail<20>() - findPose(k % 2 ? "fist" : "open")->pose.tail<20>()).norm(), 1e-4f)
        << k;
  }
}

TEST(Sequence, NonRigidSequencesFaceTheCamera) {
  // Palm or back toward the camera within about 60 degrees (medley: about 65).
  for (const char* name : {"open-close", "jiggle", "alphabet", "medley"}) {
    const float minCos = std::string_view(name) == "medley" ? 0.42f : 0.5f;
    bool palm = false, back = false;
    for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
      const Sequence s = makeOrDie(name, kFrames, seed);
      for (int i = 0; i < s.frameCount(); ++i) {
        const float dorsal = (poseRotation(s.frame(i)) * Vec3f::UnitZ()).z();
        ASSERT_GT(std::abs(dorsal), minCos) << name << " frame " << i;
        palm = palm || dorsal > 0.0f;
        back = back || dorsal < 0.0f;
      }
    }
    EXPECT_TRUE(palm) << name;
    if (std::string_view(name) != "alphabet") {
      EXPECT_TRUE(back) << name << ": no seed shows the back";
    }
  }
}

}  // namespace
}  // namespace chromocap::poses
