// formatPoseJson() writes one line of valid JSON that reads back to the same floats.
#include "chromocap/platform/output/pose_json.h"
#include "test_poses.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <limits>

namespace chromocap {
namespace {

TEST(PoseJson, OneLineThatReadsBackExactly) {
  const TrackedPose p = test::samplePose();
  const std::string line = platform::formatPoseJson(p);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  const auto j = nlohmann::json::parse(line);
  EXPECT_EQ(j.at("frame").get<std::uint64_t>(), p.frame);
  EXPECT_EQ(j.at("timestampNs").get<std::uint64_t>(), p.timestampNs);
  EXPECT_EQ(j.at("found").get<bool>(), true);
  EXPECT_EQ(j.at("confidence").get<float>(), p.confidence);
  ASSERT_EQ(j.at("dofs").size(), static_cast<std::size_t>(kDofCount));
  for (int i = 0; i < kDofCount; ++i) EXPECT_EQ(j["dofs"][i].get<float>(), p.pose[i]) << i;
  ASSERT_EQ(j.at("joints3").size(), static_cast<std::size_t>(kJointCount));
  ASSERT_EQ(j.at("joints2").size(), static_cast<std::size_t>(kJointCount));
  for (int k = 0; k < kJointCount; ++k) {
    for (int a = 0; a < 3; ++a) EXPECT_EQ(j["joints3"][k][a].get<float>(), p.joints3[k][a]);
    for (int a = 0; a < 2; ++a) EXPECT_EQ(j["joints2"][k][a].get<float>(), p.joints2[k][a]);
  }
}

TEST(PoseJson, NonFiniteBecomesNullSoTheLineStaysValid) {
  TrackedPose p = test::samplePose();
  p.pose[7] = std::numeric_limits<float>::quiet_NaN();
  p.joints3[3].x() = std::numeric_limits<float>::infinity();
  p.found = false;
  const auto j = nlohmann::json::parse(platform::formatPoseJson(p));
  EXPECT_TRUE(j["dofs"][7].is_null());
  EXPECT_TRUE(j["joints3"][3][0].is_null());
  EXPECT_EQ(j["found"].get<bool>(), false);
}

TEST(PoseJson, CarriesTheHandIdZeroForTheLeftGlove) {
  TrackedPose p = test::samplePose();
  EXPECT_EQ(nlohmann::json::parse(platform::formatPoseJson(p)).at("hand").get<int>(), 0);
  p.hand = HandSide::kRight;
  EXPECT_EQ(nlohmann::json::parse(platform::formatPoseJson(p)).at("hand").get<int>(), 1);
  p.found = false;  // a hand not found still says which hand
  EXPECT_EQ(nlohmann::json::parse(platform::formatPoseJson(p)).at("hand").get<int>(), 1);
}

}  // namespace
}  // namespace chromocap
