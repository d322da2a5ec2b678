#include "tracking_pipeline.h"

#include <algorithm>
#include <cstdio>

namespace chromocap::firmware {

namespace {
constexpr int kWaitMs = 100;  // bounds how long either thread can go without a heartbeat
}

void TrackingPipeline::start(const PipelineParts& parts) {
  stop();
  parts_ = parts;
  stop_ = false;
  finished_ = false;
  exchange_.reopen();
  {
    std::lock_guard lock(statsMutex_);
    windowStartNs_ = parts_.clock->nowNs();
    windowTracked_ = counters_.tracked;
    windowDropped_ = counters_.dropped;
    haveSequence_ = false;
    failure_.clear();
    databaseFault_.clear();
  }
  capture_ = std::thread([this] { captureLoop(); });
  tracking_ = std::thread([this] { trackingLoop(); });
}

void TrackingPipeline::stop() {
  stop_ = true;
  exchange_.close();
  if (capture_.joinable()) capture_.join();
  if (tracking_.joinable()) tracking_.join();
}

std::string TrackingPipeline::failure() const {
  std::lock_guard lock(statsMutex_);
  return failure_;
}

std::string TrackingPipeline::databaseFault() const {
  std::lock_guard lock(statsMutex_);
  return databaseFault_;
}

void TrackingPipeline::publish(const TrackedPose& pose) {
  for (PoseSink* sink : parts_.sinks) {
    const int rc = sink->publish(pose);
    // kErrAgain: the sink dropped this pose by design (e.g. a USB host not polling one of the
    // HID interfaces) and counted it; only real errors are worth a line.
    if (rc == kErrAgain) {
      std::lock_guard lock(statsMutex_);
      ++counters_.sinkDropped;
    } else if (rc < 0) {
      std::fprintf(stderr, "chromocapd: %s: %s\n", sink->name().c_str(), sink->lastError().c_str());
    }
  }
}

void TrackingPipeline::captureLoop() {
  Frame frame;
  while (!stop_) {
    ++captureBeat_;
    const int rc = parts_.source->next(frame, kWaitMs);
    if (rc == kErrAgain) continue;
    if (rc == kErrNoDevice) {
      // A vanished camera: the reconnecting source reopens it; the outputs show 'no glove'
      // meanwhile rather than the last pose (the tracking thread is idle without frames).
      publish(TrackedPose{});
      continue;
    }
    if (rc < 0) {
      std::lock_guard lock(statsMutex_);
      if (rc != kErrEndOfStream) failure_ = parts_.source->name() + ": " + parts_.source->lastError();
      break;
    }
    const std::uint64_t now = parts_.clock->nowNs();
    // A monotonic timestamp from the future or older than a second is not one we can trust.
    const bool trusted = parts_.monotonicTimestamps && frame.timestampNs <= now &&
                         now - frame.timestampNs < 1'000'000'000ull;
    exchange_.publish(frame, trusted ? frame.timestampNs : now);
    {
      std::lock_guard lock(statsMutex_);
      ++counters_.captured;
      if (haveSequence_ && frame.sequence > lastSequence_ + 1) counters_.sourceGaps += frame.sequence - lastSequence_ - 1;
      lastSequence_ = frame.sequence;
      haveSequence_ = true;
    }
    // After the hand-over, so recording (deflate) delays only the next capture, which the
    // driver's queue absorbs, never the frame being tracked.
    if (parts_.recorder && !parts_.recorder->failed()) {
      if (Status s = parts_.recorder->append(frame); !s && !recordErrorReported_) {
        recordErrorReported_ = true;
        std::fprintf(stderr, "chromocapd: recording stopped (tracking goes on): %s\n", s.message().c_str());
      }
    }
  }
  finished_ = true;
  exchange_.close();
}

void TrackingPipeline::trackingLoop() {
  while (!stop_) {
    ++trackingBeat_;
    const CapturedFrame* captured = exchange_.take(kWaitMs);
    if (!captured) {
      if (finished_) break;
      continue;
    }
    Tracker* tracker = parts_.tracker;
    if (parts_.trackerFor) {
      std::string error;
      tracker = parts_.trackerFor(captured->view(), error);
      if (tracker == nullptr) {
        publish(TrackedPose{});
        std::lock_guard lock(statsMutex_);
        failure_ = error;
        finished_ = true;
        stop_ = true;
        break;
      }
    }
    if (parts_.database) {
      // One fstat while the file is as opened; the error text is built only when it is not.
      if (Status s = parts_.database->check(); !s) {
        publish(TrackedPose{});
        std::lock_guard lock(statsMutex_);
        ++counters_.refused;
        if (databaseFault_.empty()) {
          databaseFault_ = s.message();
          std::fprintf(stderr, "chromocapd: database %s; not tracking on it, sending 'no glove'\n",
                       databaseFault_.c_str());
        }
        continue;
      }
    }
    const TrackedPose pose = tracker->track(captured->view());
    publish(pose);
    const std::uint64_t done = parts_.clock->nowNs();
    const StageTimes& t = tracker->diagnostics().times;
    {
      std::lock_guard lock(statsMutex_);
      ++counters_.tracked;
      counters_.lost += !pose.found;
      latency_.add(done > captured->captureNs ? done - captured->captureNs : 0);
      for (std::size_t i = 0; i < kStageTimeFields.size(); ++i) stages_[i].add(t.*kStageTimeFields[i].field);
    }
    if (parts_.frameLimit > 0 && counters_.tracked >= static_cast<std::uint64_t>(parts_.frameLimit)) {
      finished_ = true;
      stop_ = true;
    }
  }
}

PipelineSnapshot TrackingPipeline::snapshot() {
  PipelineSnapshot s;
  const std::uint64_t now = parts_.clock ? parts_.clock->nowNs() : 0;
  std::lock_guard lock(statsMutex_);
  counters_.dropped = exchange_.dropped();
  s.total = counters_;
  s.seconds = static_cast<double>(now - windowStartNs_) * 1e-9;
  const std::uint64_t tracked = counters_.tracked - windowTracked_;
  s.fps = s.seconds > 0 ? static_cast<double>(tracked) / s.seconds : 0;
  s.droppedInWindow = counters_.dropped - windowDropped_;
  s.samples = latency_.size();
  s.latencyP50 = latency_.percentile(0.50);
  s.latencyP99 = latency_.percentile(0.99);
  s.latencyMax = latency_.percentile(1.0);
  for (std::size_t i = 0; i < kStageTimeFields.size(); ++i)
    s.medianStages.*kStageTimeFields[i].field = stages_[i].percentile(0.5);
  latency_.clear();
  for (auto& w : stages_) w.clear();
  windowStartNs_ = now;
  windowTracked_ = counters_.tracked;
  windowDropped_ = counters_.dropped;
  return s;
}

}  // namespace chromocap::firmware
