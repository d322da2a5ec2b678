// The appliance's threads (issue 10 point 4). A capture thread per camera waits on its source,
// copies each frame into that camera's latest-frame exchange (frame_exchange.h) and, for camera
// when recording, appends it to that camera's recording; the tracking thread takes the newest frame of
// each camera, tracks it (the live session, eval::LiveSession: one glove, two gloves, one glove
// in two cameras, the body), sends the poses to every sink and measures capture -> report
// latency. A slow tracker therefore drops frames (counted per camera) instead of falling
// behind, and the poses reported are always for the newest frames the tracker could have had.
//
// Two cameras (issue 11): the newest frame of each is paired by the sources' timestamps with
// TimestampPairer (platform/capture/frame_pairing.h): within maxPairOffsetNs (30 ms, §6.1.2's
// free-running webcams) they are tracked as a pair, their offset passed to the session;
// otherwise the older frame can never find a closer partner and is dropped (counted as
// unpaired) for its camera's next one.
//
// The pipeline borrows everything it runs on. stop() joins both threads; start() may be called
// again afterwards, on the same or other parts (the configuration reload swaps the tracker or
// sinks while the source, and with it the USB gadget of the sinks that stay, is kept).
#pragma once

#include "frame_exchange.h"
#include "pipeline_stats.h"
#include "rotating_recorder.h"

#include "live_outputs.h"
#include "live_session.h"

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

inline constexpr int kMaxCameras = 2;

struct PipelineParts {
  // Camera 1, and camera 2 when the session tracks two views (session->views() of them).
  std::array<FrameSource*, kMaxCameras> sources{};
  eval::LiveSession* session = nullptr;
  std::vector<eval::LiveSink*> sinks;
  // Optional, per camera: every frame that camera captured (camera 2's only with two views).
  std::array<RotatingRecorder*, kMaxCameras> recorders{};
  const Clock* clock = nullptr;
  // True when the sources' timestamps are CLOCK_MONOTONIC capture times (V4L2, libcamera):
  // latency is then measured from them. Otherwise (files, recordings, the simulator) from the
  // moment the capture thread received the frame.
  bool monotonicTimestamps = false;
  int frameLimit = 0;  // stop after tracking this many frames or pairs (0: until stopped)
  // Optional: the session's mapped databases, checked before every frame (one fstat each).
  // When one was truncated or written in place the frame is not tracked: every sink gets the
  // neutral pose instead, the frame is counted as refused and databaseFault() says why.
  std::array<const platform::MappedFile*, 2> databases{};
  std::uint64_t maxPairOffsetNs = 30'000'000;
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
  // With two cameras the capture heartbeat advances only while both threads do.
  std::uint64_t captureHeartbeat() const;
  std::uint64_t trackingHeartbeat() const { return trackingBeat_.load(); }
  // Non-empty (naming the file) once the database check failed since start().
  std::string databaseFault() const;

 private:
  void captureLoop(int camera);
  void trackingLoop();
  bool pair(std::array<const CapturedFrame*, kMaxCameras>& frames);
  void track(const std::array<const CapturedFrame*, kMaxCameras>& frames);
  void publish(const eval::LivePoses& poses);
  void publishNeutral();
  int cameras() const { return parts_.sources[1] ? 2 : 1; }

  PipelineParts parts_;
  std::array<LatestFrameExchange, kMaxCameras> exchange_;
  std::array<std::thread, kMaxCameras> capture_;
  std::thread tracking_;
  std::atomic<bool> stop_{false}, finished_{false};
  std::array<std::atomic<std::uint64_t>, kMaxCameras> captureBeat_{};
  std::atomic<std::uint64_t> trackingBeat_{0};
  eval::LivePoses poses_;  // the tracking thread's, reused every frame
  std::array<std::string, kMaxCameras> names_;  // the sources' names, for the session's errors

  mutable std::mutex statsMutex_;
  PipelineCounters counters_;
  SampleWindow latency_;
  std::array<SampleWindow, kStageTimeFields.size()> stages_;  // kStageTimeFields' order
  std::uint64_t windowStartNs_ = 0, windowTracked_ = 0, windowDropped_ = 0;
  std::array<std::uint64_t, kMaxCameras> lastSequence_{};
  std::array<bool, kMaxCameras> haveSequence_{};
  SampleWindow pairOffset_;  // |camera 2 - camera 1| of the tracked pairs
  std::string failure_;
  std::string databaseFault_;
  std::array<bool, kMaxCameras> recordErrorReported_{};  // each written by its capture thread only
};

}  // namespace chromocap::firmware
