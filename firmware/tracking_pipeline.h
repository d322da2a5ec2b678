// The appliance's two threads (issue 10 point 4). The capture thread waits on the source,
// copies each frame into the latest-frame exchange (frame_exchange.h) and, when recording,
// appends it to the recording; the tracking thread takes the newest frame, tracks it, sends
// the pose to every sink and measures capture -> report latency. A slow tracker therefore
// drops frames (counted) instead of falling behind, and the pose reported is always for the
// newest frame the tracker could have had.
//
// The pipeline borrows everything it runs on. stop() joins both threads; start() may be called
// again afterwards, on the same or other parts (the configuration reload swaps the tracker or
// sinks while the source, and with it the USB gadget of the sinks that stay, is kept).
#pragma once

#include "frame_exchange.h"
#include "pipeline_stats.h"
#include "rotating_recorder.h"

#include "chromocap/io.h"
#include "chromocap/platform/mapped_file.h"
#include "chromocap/tracker.h"

#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace chromocap::firmware {

struct PipelineParts {
  FrameSource* source = nullptr;
  Tracker* tracker = nullptr;
  // Optional, called with each frame before tracking it: the tracker to use (the camera model
  // follows the source's negotiated format, so the first frame may rebuild it), or nullptr
  // with `error` set, which stops the pipeline with that failure.
  std::function<Tracker*(const Frame&, std::string& error)> trackerFor;
  std::vector<PoseSink*> sinks;
  RotatingRecorder* recorder = nullptr;  // optional
  const Clock* clock = nullptr;
  // True when the source's timestamps are CLOCK_MONOTONIC capture times (V4L2, libcamera):
  // latency is then measured from them. Otherwise (files, recordings, the simulator) from the
  // moment the capture thread received the frame.
  bool monotonicTimestamps = false;
  int frameLimit = 0;  // stop after tracking this many frames (0: until stopped)
  // Optional: the tracker's mapped database, checked before every frame (one fstat). When it
  // was truncated or written in place the frame is not tracked: every sink gets the neutral
  // pose instead, the frame is counted as refused and databaseFault() says why.
  const platform::MappedFile* database = nullptr;
};

class TrackingPipeline {
 public:
  TrackingPipeline() = default;
  ~TrackingPipeline() { stop(); }
  TrackingPipeline(const TrackingPipeline&) = delete;
  TrackingPipeline& operator=(const TrackingPipeline&) = delete;

  void start(const PipelineParts& parts);
  void stop();  // joins both threads; the counters are kept
  // The source ended, failed, or the frame limit was reached.
  bool finished() const { return finished_.load(); }
  // Non-empty when the source failed (not at a normal end of stream).
  std::string failure() const;

  // Counts since construction, and the window since the previous call.
  PipelineSnapshot snapshot();
  // Advance while each thread is alive and not stuck (the watchdog pings only while they do).
  std::uint64_t captureHeartbeat() const { return captureBeat_.load(); }
  std::uint64_t trackingHeartbeat() const { return trackingBeat_.load(); }
  // Non-empty (naming the file) once the database check failed since start().
  std::string databaseFault() const;

 private:
  void captureLoop();
  void trackingLoop();
  void publish(const TrackedPose& pose);

  PipelineParts parts_;
  LatestFrameExchange exchange_;
  std::thread capture_, tracking_;
  std::atomic<bool> stop_{false}, finished_{false};
  std::atomic<std::uint64_t> captureBeat_{0}, trackingBeat_{0};

  mutable std::mutex statsMutex_;
  PipelineCounters counters_;
  SampleWindow latency_;
  std::array<SampleWindow, kStageTimeFields.size()> stages_;  // kStageTimeFields' order
  std::uint64_t windowStartNs_ = 0, windowTracked_ = 0, windowDropped_ = 0;
  std::uint64_t lastSequence_ = 0;
  bool haveSequence_ = false;
  std::string failure_;
  std::string databaseFault_;
  bool recordErrorReported_ = false;
};

}  // namespace chromocap::firmware
