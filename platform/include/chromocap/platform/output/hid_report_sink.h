// Writes the gamepad, mouse, vendor pose and (optional) keyboard reports of each pose to the
// gadget's /dev/hidgN nodes (hid_reports.h for the layouts, input_mapping.h for the mapping).
//
// Never blocks the tracker: every node is opened O_NONBLOCK. The kernel's f_hid keeps one
// report in flight per function; while the host has not read it, a write fails with EAGAIN
// and we drop *this* report (counted) — the next publish() then sends the newest pose, so a
// host that resumes reading gets current data, not a backlog. Mouse motion of a dropped
// report is carried into the next one instead of being lost. Any other error (ESHUTDOWN: no
// host attached yet) is counted too and sending is retried on every publish().
#pragma once

#include "chromocap/io.h"
#include "chromocap/platform/output/input_mapping.h"
#include "chromocap/status.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>

namespace chromocap::platform {

struct HidChannelStats {
  std::uint64_t sent = 0;
  std::uint64_t dropped = 0;  // EAGAIN: the host had not read the previous report
  std::uint64_t errors = 0;   // anything else (no host, device gone)
};

// One /dev/hidgN node, opened non-blocking.
class HidReportWriter {
 public:
  static Result<HidReportWriter> open(const std::string& path);
  HidReportWriter(HidReportWriter&&) noexcept;
  HidReportWriter& operator=(HidReportWriter&&) noexcept;
  ~HidReportWriter();

  // 0 when sent, kErrAgain when dropped, another negative errno on error.
  int write(std::span<const std::uint8_t> report);
  const HidChannelStats& stats() const { return stats_; }
  const std::string& path() const { return path_; }

 private:
  HidReportWriter(int fd, std::string path) : fd_(fd), path_(std::move(path)) {}
  int fd_ = -1;
  std::string path_;
  HidChannelStats stats_;
};

// Which nodes to write; absent ones are skipped.
struct HidChannels {
  std::optional<HidReportWriter> gamepad, mouse, pose, keyboard;
};

class HidGadget;  // hid_gadget.h: owns the configfs gadget (null for a bare hidraw: sink)

class HidReportSink : public PoseSink {
 public:
  HidReportSink(std::string name, HidChannels channels, MappingConfig mapping,
                std::unique_ptr<HidGadget> gadget = nullptr);
  ~HidReportSink() override;

  // 0 when every report went out, kErrAgain when one was dropped, else the first error.
  int publish(const TrackedPose& pose) override;
  std::string name() const override { return name_; }
  std::string lastError() const override { return lastError_; }

  struct Stats {
    HidChannelStats gamepad, mouse, pose, keyboard;
    std::uint32_t poseSequence = 0;  // the next vendor report's sequence number
  };
  Stats stats() const;

 private:
  int send(std::optional<HidReportWriter>& w, std::span<const std::uint8_t> bytes);
  int sendMouse(const TrackedPose& pose);

  std::string name_, lastError_;
  HidChannels channels_;
  MappingConfig mapping_;
  MouseMapper mouseMapper_;
  MouseState pendingMouse_;
  std::uint32_t sequence_ = 0;
  std::unique_ptr<HidGadget> gadget_;  // destroyed after the nodes are closed
};

}  // namespace chromocap::platform
