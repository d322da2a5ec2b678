// Converts between TrackedPose and the HID vendor pose report (hid_reports.h). The gadget
// packs; the host client and the tests unpack. A lost glove packs as found = 0 with every
// pose field zero (never the last seen pose).
#pragma once

#include "chromocap/platform/output/hid_reports.h"
#include "chromocap/status.h"
#include "chromocap/tracked_pose.h"

#include <cstdint>
#include <span>

namespace chromocap::platform::hid {

VendorPoseReport packPoseReport(const TrackedPose& pose, std::uint32_t sequence);

// The pose a receiver reconstructs (joints2 are not carried and come back zero). The sequence
// number is returned through `sequence` when non-null.
TrackedPose unpackPoseReport(const VendorPoseReport& report, std::uint32_t* sequence = nullptr);

// Validates raw bytes from a host (size, report ID, layout version) before unpacking them:
// this is data from outside, so a mismatch is an error message, not an assert.
Result<VendorPoseReport> parsePoseReport(std::span<const std::uint8_t> bytes);

// The pose after a pack/unpack round trip: what a receiver will see for `pose`.
TrackedPose quantisePose(const TrackedPose& pose);

}  // namespace chromocap::platform::hid
