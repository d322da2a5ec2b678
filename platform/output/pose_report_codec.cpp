#include "chromocap/platform/output/pose_report_codec.h"

#include "chromocap/platform/output/fixed_point.h"

#include <cstring>
#include <string>

namespace chromocap::platform::hid {

VendorPoseReport packPoseReport(const TrackedPose& pose, std::uint32_t sequence) {
  VendorPoseReport r;
  r.sequence = sequence;
  r.frame = static_cast<std::uint32_t>(pose.frame);
  r.timestampNs = pose.timestampNs;
  r.hand = static_cast<std::uint8_t>(pose.hand);
  if (!pose.found) return r;  // neutral: every pose field stays zero
  r.flags = kPoseFlagFound;
  r.confidence = fixed::confidenceToQ16(pose.confidence);
  for (int i = 0; i < kDofCount; ++i) {
    r.dofs[i] = i < 3 ? fixed::lengthToQ(pose.pose[i]) : fixed::angleToQ(pose.pose[i]);
  }
  for (int j = 0; j < kJointCount; ++j) {
    for (int k = 0; k < 3; ++k) r.joints[j][k] = fixed::lengthToQ(pose.joints3[j][k]);
  }
  return r;
}

TrackedPose unpackPoseReport(const VendorPoseReport& r, std::uint32_t* sequence) {
  TrackedPose p;
  if (sequence) *sequence = r.sequence;
  p.frame = r.frame;
  p.timestampNs = r.timestampNs;
  p.found = (r.flags & kPoseFlagFound) != 0;
  p.hand = r.hand == 1 ? HandSide::kRight : HandSide::kLeft;
  p.confidence = fixed::confidenceFromQ16(r.confidence);
  for (int i = 0; i < kDofCount; ++i) {
    p.pose[i] = i < 3 ? fixed::lengthFromQ(r.dofs[i]) : fixed::angleFromQ(r.dofs[i]);
  }
  for (int j = 0; j < kJointCount; ++j) {
    for (int k = 0; k < 3; ++k) p.joints3[j][k] = fixed::lengthFromQ(r.joints[j][k]);
  }
  for (auto& v : p.joints2) v.setZero();
  return p;
}

Result<VendorPoseReport> parsePoseReport(std::span<const std::uint8_t> bytes) {
  if (bytes.size() != sizeof(VendorPoseReport)) {
    return Result<VendorPoseReport>::error("pose report: expected " +
                                           std::to_string(sizeof(VendorPoseReport)) +
                                           " bytes, got " + std::to_string(bytes.size()));
  }
  VendorPoseReport r;
  std::memcpy(&r, bytes.data(), sizeof r);
  if (r.reportId != kPoseReportId) {
    return Result<VendorPoseReport>::error("pose report: report ID " +
                                           std::to_string(r.reportId) + ", expected " +
                                           std::to_string(kPoseReportId));
  }
  if (r.version != kPoseLayoutVersion) {
    return Result<VendorPoseReport>::error("pose report: layout version " +
                                           std::to_string(r.version) + " not supported");
  }
  if (r.hand > 1) {
    return Result<VendorPoseReport>::error("pose report: hand id " + std::to_string(r.hand) +
                                           " (0 left or 1 right)");
  }
  // The layout's promise (hid_reports.h): a lost glove's report has every pose field zero.
  // Unpacking one that does not would hand the host a pose marked "not found" (found by
  // fuzz/pose_report_fuzzer: such a report did not survive pack(unpack(r))).
  if ((r.flags & kPoseFlagFound) == 0) {
    bool zero = r.confidence == 0;
    for (std::int16_t v : r.dofs) zero = zero && v == 0;
    for (const auto& joint : r.joints)
      for (std::int16_t v : joint) zero = zero && v == 0;
    if (!zero)
      return Result<VendorPoseReport>::error(
          "pose report: the glove is not found but pose fields are set (a lost glove's report is all zero)");
  }
  return r;
}

TrackedPose quantisePose(const TrackedPose& pose) {
  TrackedPose q = unpackPoseReport(packPoseReport(pose, 0));
  q.frame = pose.frame;  // the report carries 32 bits; keep the caller's full number
  return q;
}

}  // namespace chromocap::platform::hid
