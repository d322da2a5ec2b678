// The vendor pose report carries the whole pose to within its fixed-point steps, reports a
// lost glove as neutral, and refuses malformed bytes from a host.
#include "chromocap/platform/output/fixed_point.h"
#include "chromocap/platform/output/pose_report_codec.h"
#include "test_poses.h"

#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <vector>

namespace chromocap {
namespace {

using namespace platform;

TEST(PoseReport, RoundTripsWithinOneQuantisationStep) {
  const TrackedPose in = test::samplePose();
  const hid::VendorPoseReport r = hid::packPoseReport(in, 77);
  EXPECT_EQ(r.reportId, hid::kPoseReportId);
  std::uint32_t seq = 0;
  const TrackedPose out = hid::unpackPoseReport(r, &seq);
  EXPECT_EQ(seq, 77u);
  EXPECT_EQ(out.frame, in.frame & 0xFFFFFFFFu);
  EXPECT_EQ(out.timestampNs, in.timestampNs);
  EXPECT_TRUE(out.found);
  EXPECT_NEAR(out.confidence, in.confidence, 1.0 / 65535);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(out.pose[i], in.pose[i], 0.05f) << i;
  for (int i = 3; i < kDofCount; ++i) EXPECT_NEAR(out.pose[i], in.pose[i], 0.5e-4f) << i;
  for (int j = 0; j < kJointCount; ++j) {
    EXPECT_LT((out.joints3[j] - in.joints3[j]).cwiseAbs().maxCoeff(), 0.051f) << j;
  }
}

TEST(PoseReport, FieldsSitAtTheDocumentedBytes) {
  const TrackedPose in = test::samplePose();
  const hid::VendorPoseReport r = hid::packPoseReport(in, 0x01020304);
  std::uint8_t b[sizeof r];
  std::memcpy(b, &r, sizeof r);
  EXPECT_EQ(b[0], 3);
  EXPECT_EQ(b[1], hid::kPoseLayoutVersion);
  EXPECT_EQ(b[2], 1);  // found
  EXPECT_EQ(b[3], 0);  // hand id: the left glove, as every single-hand report
  EXPECT_EQ(b[4], 0x04);  // sequence, little-endian
  EXPECT_EQ(b[7], 0x01);
  std::uint64_t ts = 0;
  std::memcpy(&ts, b + 12, 8);
  EXPECT_EQ(ts, in.timestampNs);
  std::int16_t tx = 0;
  std::memcpy(&tx, b + 24, 2);
  EXPECT_EQ(tx, 123);  // 12.3 mm in 0.1 mm
  std::int16_t lastJointZ = 0;
  std::memcpy(&lastJointZ, b + 200, 2);
  EXPECT_EQ(lastJointZ, fixed::lengthToQ(in.joints3[20].z()));
}

TEST(PoseReport, LostGloveIsNeutralNotStale) {
  TrackedPose lost = test::samplePose();
  lost.found = false;  // the tracker may leave old numbers in the fields
  const TrackedPose out = hid::unpackPoseReport(hid::packPoseReport(lost, 1));
  EXPECT_FALSE(out.found);
  EXPECT_EQ(out.confidence, 0.0f);
  EXPECT_EQ(out.pose.cwiseAbs().maxCoeff(), 0.0f);
  for (const auto& j : out.joints3) EXPECT_EQ(j.cwiseAbs().maxCoeff(), 0.0f);
  EXPECT_EQ(out.timestampNs, lost.timestampNs);  // time still moves on
}

TEST(PoseReport, OutOfRangeAndNanSaturateInsteadOfWrapping) {
  TrackedPose p = test::samplePose();
  p.pose[0] = 1e6f;
  p.pose[1] = -1e6f;
  p.pose[2] = std::numeric_limits<float>::quiet_NaN();
  const hid::VendorPoseReport r = hid::packPoseReport(p, 0);
  EXPECT_EQ(r.dofs[0], 32767);
  EXPECT_EQ(r.dofs[1], -32768);
  EXPECT_EQ(r.dofs[2], 0);
}

TEST(PoseReport, ParseRejectsWrongSizeIdAndVersion) {
  const hid::VendorPoseReport r = hid::packPoseReport(test::samplePose(), 5);
  std::vector<std::uint8_t> bytes(sizeof r);
  std::memcpy(bytes.data(), &r, sizeof r);
  EXPECT_TRUE(hid::parsePoseReport(bytes).isOk());
  auto shortBytes = bytes;
  shortBytes.pop_back();
  EXPECT_FALSE(hid::parsePoseReport(shortBytes).isOk());
  auto wrongId = bytes;
  wrongId[0] = 1;
  const auto e = hid::parsePoseReport(wrongId);
  ASSERT_FALSE(e.isOk());
  EXPECT_NE(e.message().find("report ID"), std::string::npos);
  auto wrongVersion = bytes;
  wrongVersion[1] = 99;
  EXPECT_FALSE(hid::parsePoseReport(wrongVersion).isOk());
}

TEST(PoseReport, TheHandIdSitsInByteThreeAndRoundTrips) {
  TrackedPose in = test::samplePose();
  in.hand = HandSide::kRight;
  const hid::VendorPoseReport r = hid::packPoseReport(in, 1);
  std::vector<std::uint8_t> bytes(sizeof r);
  std::memcpy(bytes.data(), &r, sizeof r);
  EXPECT_EQ(bytes[3], 1);
  Result<hid::VendorPoseReport> parsed = hid::parsePoseReport(bytes);
  ASSERT_TRUE(parsed.isOk()) << parsed.message();
  EXPECT_EQ(hid::unpackPoseReport(*parsed).hand, HandSide::kRight);
  in.found = false;  // a lost hand's report still names the hand
  EXPECT_EQ(hid::packPoseReport(in, 2).hand, 1);
  bytes[3] = 2;
  const auto e = hid::parsePoseReport(bytes);
  ASSERT_FALSE(e.isOk());
  EXPECT_NE(e.message().find("hand id 2"), std::string::npos) << e.message();
}

// Found by fuzz/pose_report_fuzzer (regression input fuzz/corpus/pose_report/
// regression-lost-with-pose): "not found" with pose fields set must not unpack to a pose.
TEST(PoseReport, ParseRejectsALostGloveReportThatCarriesAPose) {
  hid::VendorPoseReport r = hid::packPoseReport(test::samplePose(), 5);
  r.flags = 0;
  std::vector<std::uint8_t> bytes(sizeof r);
  std::memcpy(bytes.data(), &r, sizeof r);
  const auto e = hid::parsePoseReport(bytes);
  ASSERT_FALSE(e.isOk());
  EXPECT_NE(e.message().find("not found but pose fields are set"), std::string::npos) << e.message();
  TrackedPose lost;
  lost.found = false;
  const hid::VendorPoseReport neutral = hid::packPoseReport(lost, 6);
  std::memcpy(bytes.data(), &neutral, sizeof neutral);
  EXPECT_TRUE(hid::parsePoseReport(bytes).isOk());
}

}  // namespace
}  // namespace chromocap
