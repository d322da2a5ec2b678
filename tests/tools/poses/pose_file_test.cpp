// The user's pose files (tools/poses/pose_file.h) and the sequences made from them.
#include "pose_file.h"
#include "sequence.h"

#include "chromocap/hand_model.h"
#include "chromocap/pose_math.h"

#include <gtest/gtest.h>

#include <numbers>
#include <string>

namespace chromocap::poses {
namespace {

std::string header(bool global) {
  std::string h = "chromocap-poses 1\nfps 25\ncolumns";
  for (const std::string& n : fingerDofNames()) h += " " + n;
  if (global) h += " tx ty tz rx ry rz";
  return h + "\n";
}

std::string row(float finger, bool global) {
  std::string r;
  for (int i = 0; i < 20; ++i) r += (i ? " " : "") + std::to_string(finger + (i % 4 == 1 ? 0.0f : 1.0f));
  if (global) r += " 10 -20 650 0 0 180";
  return r + "\n";
}

TEST(PoseFile, ReadsDegreesAndGlobalColumnsAndRoundTrips) {
  const std::string text = header(true) + row(10, true) + "# a comment\n\n" + row(20, true);
  Result<PoseFile> f = parsePoseFile(text, "mine.poses");
  ASSERT_TRUE(f) << f.message();
  EXPECT_EQ(f->fps, 25.0f);
  EXPECT_TRUE(f->hasGlobal);
  ASSERT_EQ(f->poses.size(), 2u);
  const float deg = std::numbers::pi_v<float> / 180.0f;
  EXPECT_NEAR(f->poses[0][dof::finger(1, 0)], 11.0f * deg, 1e-6f);
  EXPECT_NEAR(f->poses[1][dof::kTz], 650.0f, 1e-4f);
  EXPECT_NEAR(f->poses[1][dof::kRz], std::numbers::pi_v<float>, 1e-5f);
  Result<PoseFile> again = parsePoseFile(formatPoseFile(*f), "again");
  ASSERT_TRUE(again) << again.message();
  for (std::size_t i = 0; i < 2; ++i) EXPECT_LT((again->poses[i] - f->poses[i]).norm(), 1e-5f);
}

TEST(PoseFile, ClampsToTheJointLimitsAndCountsIt) {
  std::string text = header(false);
  for (int i = 0; i < 20; ++i) text += (i ? " " : "") + std::string("500");
  Result<PoseFile> f = parsePoseFile(text + "\n", "wild.poses");
  ASSERT_TRUE(f) << f.message();
  EXPECT_EQ(f->clampedValues, 20);
  EXPECT_TRUE(HandModel::create().withinLimits(f->poses[0]));
}

TEST(PoseFile, ErrorsNameTheFileLineAndField) {
  auto message = [](const std::string& text) { return parsePoseFile(text, "bad.poses").message(); };
  EXPECT_NE(message("").find("bad.poses"), std::string::npos);
  EXPECT_NE(message("chromocap-poses 2\n").find("bad.poses:1: unsupported version"), std::string::npos);
  EXPECT_NE(message("chromocap-poses 1\n1 2 3\n").find("bad.poses:2: expected the 'columns' line"), std::string::npos);
  std::string swapped = header(false);
  swapped.replace(swapped.find("thumb_cmc_flex"), 14, "thumb_cmc_flux");
  EXPECT_NE(message(swapped).find("'thumb_cmc_flux', expected 'thumb_cmc_flex'"), std::string::npos);
  EXPECT_NE(message(header(false) + "1 2 3\n").find("bad.poses:4: expected 20 numbers, got 3"), std::string::npos);
  std::string nan = row(5, false);
  nan.replace(0, nan.find(' '), "nan");
  EXPECT_NE(message(header(false) + nan).find("bad.poses:4: thumb_cmc_flex"), std::string::npos);
  std::string behind = row(5, true);
  behind.replace(behind.find(" 650 "), 5, " -10 ");
  EXPECT_NE(message(header(true) + behind).find("tz"), std::string::npos);
  EXPECT_NE(message(header(false)).find("no poses"), std::string::npos);
}

// Finger-only files get the generated global motion; files with global columns are followed
// exactly, frame by frame at their fps.
TEST(PoseFile, SequencesFollowTheFile) {
  Result<PoseFile> fingers = parsePoseFile(header(false) + row(10, false) + row(30, false), "f");
  ASSERT_TRUE(fingers);
  const Sequence s = Sequence::fromPoses("f", *fingers, 3);
  EXPECT_EQ(s.frameCount(), 2);
  EXPECT_EQ(s.fps(), 25.0f);
  EXPECT_NEAR(s.frame(1)[dof::finger(2, 2)], fingers->poses[1][dof::finger(2, 2)], 1e-6f);
  EXPECT_GT(s.frame(0)[dof::kTz], 100.0f);  // placed in front of the camera
  const HandPose half = s.at(0.5 / 25.0);
  EXPECT_NEAR(half[dof::finger(2, 2)],
              0.5f * (fingers->poses[0][dof::finger(2, 2)] + fingers->poses[1][dof::finger(2, 2)]), 1e-5f);

  Result<PoseFile> global = parsePoseFile(header(true) + row(10, true), "g");
  ASSERT_TRUE(global);
  const Sequence g = Sequence::fromPoses("g", *global, 3);
  const HandPose q = g.frame(0), want = global->poses[0];
  EXPECT_LT((q.head<3>() - want.head<3>()).norm(), 1e-4f);
  EXPECT_LT((q.tail<20>() - want.tail<20>()).norm(), 1e-6f);
  EXPECT_LT(poseRotation(q).angularDistance(poseRotation(want)), 1e-5f);  // pi and -pi alike
}

}  // namespace
}  // namespace chromocap::poses
