// Writes one formatPoseJson() line per pose to stdout ("-") or a file (created/truncated).
// A file write does not wait on anyone; stdout into a pipe whose reader stalls can block,
// so a tracker that must never stall should give a file, not a pipe.
#pragma once

#include "chromocap/io.h"
#include "chromocap/platform/output/body_sink.h"
#include "chromocap/status.h"

#include <memory>
#include <string>

namespace chromocap::platform {

// A body (body_sink.h) is written as one formatBodyJson() line (body_json.h).
class JsonLinesSink : public PoseSink, public BodySink {
 public:
  static Result<std::unique_ptr<JsonLinesSink>> open(const std::string& path);
  ~JsonLinesSink() override;

  int publish(const TrackedPose& pose) override;
  int publishBody(const TrackedBody& body) override;
  std::string name() const override { return "json " + path_; }
  std::string lastError() const override { return lastError_; }

 private:
  int writeLine();
  JsonLinesSink(int fd, bool owned, std::string path)
      : fd_(fd), owned_(owned), path_(std::move(path)) {}
  int fd_;
  bool owned_;
  std::string path_, lastError_, line_;
};

}  // namespace chromocap::platform
