// The host client's decoder of HID vendor pose reports (platform/output/pose_report_codec.cpp):
// bytes from a USB device are outside data. A report that parses must unpack, and packing
// what it unpacked must give a report that unpacks to the same pose (the quantisation is a
// projection: applying it twice changes nothing).
#include "chromocap/platform/output/pose_report_codec.h"
#include "fuzz_check.h"

#include <cmath>
#include <cstdint>

using namespace chromocap::platform::hid;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto report = parsePoseReport({data, size});
  if (!report) return 0;
  std::uint32_t sequence = 0;
  const chromocap::TrackedPose pose = unpackPoseReport(*report, &sequence);
  std::uint32_t again = 0;
  const chromocap::TrackedPose twice = unpackPoseReport(packPoseReport(pose, sequence), &again);
  FUZZ_CHECK(again == sequence);
  FUZZ_CHECK(twice.found == pose.found);
  for (int k = 0; k < pose.pose.size(); ++k)
    FUZZ_CHECK(twice.pose[k] == pose.pose[k] || (std::isnan(twice.pose[k]) && std::isnan(pose.pose[k])));
  return 0;
}
