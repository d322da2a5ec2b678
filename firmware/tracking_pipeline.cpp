#include "tracking_pipeline.h"

#include "chromocap/platform/capture/frame_pairing.h"

#include <algorithm>
#include <cstdio>

namespace chromocap::firmware {

namespace {
constexpr int kWaitMs = 100;  // bounds how long any thread can go without a heartbeat
}

void TrackingPipeline::start(const PipelineParts& parts) {
  stop();
  parts_ = parts;
  stop_ = false;
  finished_ = false;
  for (auto& e : exchange_) e.reopen();
  for (int c = 0; c < cameras(); ++c) names_[static_cast<std::size_t>(c)] = parts_.sources[static_cast<std::size_t>(c)]->name();
  {
    std::lock_guard lock(statsMutex_);
    windowStartNs_ = parts_.clock->nowNs();
    windowTracked_ = counters_.tracked;
    windowDropped_ = counters_.dropped;
    counters_.cameras = cameras();
    haveSequence_ = {};
    failure_.clear();
    databaseFault_.clear();
  }
  for (int c = 0; c < cameras(); ++c) capture_[static_cast<std::size_t>(c)] = std::thread([this, c] { captureLoop(c); });
  tracking_ = std::thread([this] { trackingLoop(); });
}

void TrackingPipeline::stop() {
  stop_ = true;
  for (auto& e : exchange_) e.close();
  for (auto& t : capture_)
    if (t.joinable()) t.join();
  if (tracking_.joinable()) tracking_.join();
}

std::uint64_t TrackingPipeline::captureHeartbeat() const {
  const std::uint64_t first = captureBeat_[0].load();
  return parts_.sources[1] ? std::min(first, captureBeat_[1].load()) : first;
}

std::string TrackingPipeline::failure() const {
  std::lock_guard lock(statsMutex_);
  return failure_;
}

std::string TrackingPipeline::databaseFault() const {
  std::lock_guard lock(statsMutex_);
  return databaseFault_;
}

void TrackingPipeline::publish(const eval::LivePoses& poses) {
  for (eval::LiveSink* sink : parts_.sinks) {
    const int rc = sink->publish(poses);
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

void TrackingPipeline::publishNeutral() {
  for (eval::LiveSink* sink : parts_.sinks) {
    const int rc = sink->publishNeutral();
    if (rc < 0 && rc != kErrAgain)
      std::fprintf(stderr, "chromocapd: %s: %s\n", sink->name().c_str(), sink->lastError().c_str());
  }
}

void TrackingPipeline::captureLoop(int camera) {
  const auto c = static_cast<std::size_t>(camera);
  FrameSource* source = parts_.sources[c];
  Frame frame;
  while (!stop_) {
    ++captureBeat_[c];
    const int rc = source->next(frame, kWaitMs);
    if (rc == kErrAgain) continue;
    if (rc == kErrNoDevice) {
      // A vanished camera: the reconnecting source reopens it; the outputs show 'no glove'
      // meanwhile rather than the last pose (the tracking thread is idle without frames).
      publishNeutral();
      continue;
    }
    if (rc < 0) {
      std::lock_guard lock(statsMutex_);
      if (rc != kErrEndOfStream && failure_.empty()) failure_ = source->name() + ": " + source->lastError();
      break;
    }
    const std::uint64_t now = parts_.clock->nowNs();
    // A monotonic timestamp from the future or older than a second is not one we can trust.
    const bool trusted = parts_.monotonicTimestamps && frame.timestampNs <= now &&
                         now - frame.timestampNs < 1'000'000'000ull;
    exchange_[c].publish(frame, trusted ? frame.timestampNs : now);
    {
      std::lock_guard lock(statsMutex_);
      CameraCounters& k = counters_.camera[c];
      ++k.captured;
      ++counters_.captured;
      if (haveSequence_[c] && frame.sequence > lastSequence_[c] + 1) {
        k.sourceGaps += frame.sequence - lastSequence_[c] - 1;
        counters_.sourceGaps += frame.sequence - lastSequence_[c] - 1;
      }
      lastSequence_[c] = frame.sequence;
      haveSequence_[c] = true;
    }
    // After the hand-over, so recording (deflate) delays only the next capture, which the
    // driver's queue absorbs, never the frame being tracked.
    RotatingRecorder* recorder = parts_.recorders[c];
    if (recorder && !recorder->failed()) {
      if (Status s = recorder->append(frame); !s && !recordErrorReported_[c]) {
        recordErrorReported_[c] = true;
        std::fprintf(stderr, "chromocapd: recording stopped (tracking goes on): %s\n", s.message().c_str());
      }
    }
  }
  // One camera ending ends the session: a pair needs both.
  finished_ = true;
  for (auto& e : exchange_) e.close();
}

// Takes the newest frame of each camera still missing one; with two, keeps them only when
// their timestamps pair (TimestampPairer), else lets the older go. True with a frame (pair).
bool TrackingPipeline::pair(std::array<const CapturedFrame*, kMaxCameras>& frames) {
  for (int c = 0; c < cameras(); ++c) {
    auto& f = frames[static_cast<std::size_t>(c)];
    if (!f) f = exchange_[static_cast<std::size_t>(c)].take(kWaitMs);
    if (!f) return false;
  }
  if (cameras() == 1) return true;
  const platform::TimestampPairer pairer(parts_.maxPairOffsetNs);
  switch (pairer.decide(frames[0]->timestampNs, frames[1]->timestampNs)) {
    case platform::TimestampPairer::Decision::Pair: return true;
    case platform::TimestampPairer::Decision::DropA: frames[0] = nullptr; break;
    case platform::TimestampPairer::Decision::DropB: frames[1] = nullptr; break;
  }
  std::lock_guard lock(statsMutex_);
  ++counters_.camera[frames[0] ? 1 : 0].unpaired;
  return false;
}

void TrackingPipeline::track(const std::array<const CapturedFrame*, kMaxCameras>& frames) {
  const int n = cameras();
  std::array<Frame, kMaxCameras> views{};
  for (int c = 0; c < n; ++c) views[static_cast<std::size_t>(c)] = frames[static_cast<std::size_t>(c)]->view();
  const std::int64_t offsetNs = n == 2 ? static_cast<std::int64_t>(views[1].timestampNs) -
                                             static_cast<std::int64_t>(views[0].timestampNs)
                                       : 0;
  for (const platform::MappedFile* db : parts_.databases) {
    if (!db) continue;
    // One fstat while the file is as opened; the error text is built only when it is not.
    if (Status s = db->check(); !s) {
      publishNeutral();
      std::lock_guard lock(statsMutex_);
      ++counters_.refused;
      if (databaseFault_.empty()) {
        databaseFault_ = s.message();
        std::fprintf(stderr, "chromocapd: database %s; not tracking on it, sending 'no glove'\n", databaseFault_.c_str());
      }
      return;
    }
  }
  eval::LivePoses& poses = poses_;
  poses.frame = views[0].sequence;
  poses.timestampNs = views[0].timestampNs;
  poses.offsetNs = offsetNs;
  Status st = parts_.session->track(std::span<const Frame>(views.data(), static_cast<std::size_t>(n)), offsetNs,
                                    std::span<const std::string>(names_.data(), static_cast<std::size_t>(n)), poses);
  if (!st) {  // e.g. a frame of another size than the camera model: stops with the reason
    publishNeutral();
    std::lock_guard lock(statsMutex_);
    failure_ = st.message();
    finished_ = true;
    stop_ = true;
    return;
  }
  publish(poses);
  const std::uint64_t done = parts_.clock->nowNs();
  const StageTimes t = parts_.session->stageTimes();
  std::lock_guard lock(statsMutex_);
  ++counters_.tracked;
  counters_.lost += poses.isBody ? !poses.body.found : (poses.hands > 0 && !poses.hand[0].found);
  counters_.lostSecond += poses.hands > 1 && !poses.hand[1].found;
  const std::uint64_t captured = frames[0]->captureNs;
  latency_.add(done > captured ? done - captured : 0);
  if (n == 2) pairOffset_.add(static_cast<std::uint64_t>(offsetNs < 0 ? -offsetNs : offsetNs));
  for (std::size_t i = 0; i < kStageTimeFields.size(); ++i) stages_[i].add(t.*kStageTimeFields[i].field);
}

void TrackingPipeline::trackingLoop() {
  std::array<const CapturedFrame*, kMaxCameras> frames{};
  while (!stop_) {
    ++trackingBeat_;
    if (!pair(frames)) {
      if (finished_ && std::none_of(frames.begin(), frames.end(), [](auto* f) { return f != nullptr; })) break;
      if (finished_ && cameras() == 2) break;  // the other camera ended: no partner will come
      continue;
    }
    track(frames);
    frames = {};
    if (stop_) break;
    if (parts_.frameLimit > 0) {
      std::lock_guard lock(statsMutex_);
      if (counters_.tracked >= static_cast<std::uint64_t>(parts_.frameLimit)) {
        finished_ = true;
        stop_ = true;
      }
    }
  }
}

PipelineSnapshot TrackingPipeline::snapshot() {
  PipelineSnapshot s;
  const std::uint64_t now = parts_.clock ? parts_.clock->nowNs() : 0;
  std::lock_guard lock(statsMutex_);
  counters_.dropped = 0;
  for (int c = 0; c < kMaxCameras; ++c) {
    counters_.camera[static_cast<std::size_t>(c)].dropped = exchange_[static_cast<std::size_t>(c)].dropped();
    counters_.dropped += counters_.camera[static_cast<std::size_t>(c)].dropped;
  }
  s.total = counters_;
  s.seconds = static_cast<double>(now - windowStartNs_) * 1e-9;
  const std::uint64_t tracked = counters_.tracked - windowTracked_;
  s.fps = s.seconds > 0 ? static_cast<double>(tracked) / s.seconds : 0;
  s.droppedInWindow = counters_.dropped - windowDropped_;
  s.samples = latency_.size();
  s.latencyP50 = latency_.percentile(0.50);
  s.latencyP99 = latency_.percentile(0.99);
  s.latencyMax = latency_.percentile(1.0);
  s.pairOffsetP50 = pairOffset_.percentile(0.5);
  for (std::size_t i = 0; i < kStageTimeFields.size(); ++i)
    s.medianStages.*kStageTimeFields[i].field = stages_[i].percentile(0.5);
  latency_.clear();
  pairOffset_.clear();
  for (auto& w : stages_) w.clear();
  windowStartNs_ = now;
  windowTracked_ = counters_.tracked;
  windowDropped_ = counters_.dropped;
  return s;
}

}  // namespace chromocap::firmware
