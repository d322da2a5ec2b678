// e2e_vm_tool: the programs the end-to-end VM test (tests/vm/e2e/end_to_end.sh) runs inside
// the guest around chromocapd. Each subcommand checks what it can and exits non-zero with a
// message on the first failure (it is not a unit test; the guest script is the test).
#pragma once

#include "chromocap/tracked_pose.h"

#include <string>
#include <vector>

namespace chromocap::e2e {

[[noreturn]] void fail(const std::string& what);
void check(bool ok, const std::string& what);

// JSON lines as written by the json: sink and chromocap-host (pose_json.h), in file order.
std::vector<TrackedPose> readPoseLines(const std::string& path);
// The raw lines of a file, for byte-exact comparisons.
std::vector<std::string> readLines(const std::string& path);

// vivid_loop.cpp
int setLoop(const std::string& captureNode, bool on);
int play(const std::string& outputNode, const std::string& framesDir, int holdMs, const std::string& readyFile);
int grab(const std::string& captureNode, const std::string& framesDir, int count, bool expectLooped);

// evdev_record.cpp
int recordGamepad(const std::string& name, const std::string& outPath);

// output_checks.cpp
int checkHostReads(const std::string& trackerPath, const std::string& hostPath, const std::string& clientLog,
                   int expectedReads);
int checkEvdev(const std::string& trackerPath, const std::string& evdevPath, int minTracked);
// Raw gamepad reports read from a hidraw node (the arm64 appliance test, tests/vm/arm64).
int checkHidrawGamepad(const std::string& trackerPath, const std::string& rawPath, int minReports);
int checkTracking(const std::string& trackerPath, const std::string& truthPath, double minFoundFraction,
                  double maxWristErrorPx);

}  // namespace chromocap::e2e
