#include "live_sim_sources.h"

#include "sim/body_sequences.h"
#include "sim/body_simulator.h"
#include "sim/stereo_simulator.h"
#include "sim/two_hand_simulator.h"
#include "sim_source.h"
#include "two_hand_sequence.h"

#include <chrono>
#include <condition_variable>
#include <functional>
#include <thread>
#include <limits>
#include <mutex>

namespace chromocap::eval {

namespace {

using Views = std::array<RgbImage, 2>;
using Render = std::function<void(int index, Views& out)>;

// Renders frame n of every view when the first camera asks for it; a camera that fell behind
// the other by a frame skips to the newest (a gap in its sequence numbers, as a real drop).
class SharedSimulation {
 public:
  SharedSimulation(Render render, int frameCount, double fps, bool loop, double offsetMs, std::string name,
                   double paceFps)
      : render_(std::move(render)), frameCount_(frameCount), fps_(fps), loop_(loop),
        offsetNs_(static_cast<std::uint64_t>(offsetMs * 1e6)), name_(std::move(name)), paceFps_(paceFps) {}

  int next(int view, Frame& out, RgbImage& own, std::string& error, int timeoutMs) {
    std::unique_lock lock(mutex_);
    std::uint64_t n = next_[static_cast<std::size_t>(view)];
    if (paceFps_ > 0) {
      if (view == 0) {  // camera 1 releases frame n at n / paceFps after the first
        if (n == 0) start_ = std::chrono::steady_clock::now();
        const auto due = start_ + std::chrono::nanoseconds(static_cast<std::int64_t>(static_cast<double>(n) * 1e9 / paceFps_));
        lock.unlock();
        std::this_thread::sleep_until(due);
        lock.lock();
      } else if (!rendered_ready(n)) {  // camera 2 follows camera 1's renders, as a synchronised rig
        if (!rendered_cv_.wait_for(lock, std::chrono::milliseconds(timeoutMs), [&] { return rendered_ready(n); }))
          return kErrAgain;
      }
    }
    if (rendered_ != kNone && n < rendered_) n = rendered_;
    if (!loop_ && n >= static_cast<std::uint64_t>(frameCount_)) {
      error = name_ + ": end of sequence";
      return kErrEndOfStream;
    }
    if (rendered_ == kNone || n > rendered_) {
      render_(static_cast<int>(n % static_cast<std::uint64_t>(frameCount_)), images_);
      rendered_ = n;
      rendered_cv_.notify_all();
    }
    own = images_[static_cast<std::size_t>(view)];
    next_[static_cast<std::size_t>(view)] = n + 1;
    out.image = own.view();
    out.sequence = n;
    out.timestampNs = static_cast<std::uint64_t>(static_cast<double>(n) * 1e9 / fps_) + (view == 1 ? offsetNs_ : 0);
    return 0;
  }
  const std::string& name() const { return name_; }

 private:
  bool rendered_ready(std::uint64_t n) const { return rendered_ != kNone && rendered_ >= n; }

  static constexpr std::uint64_t kNone = std::numeric_limits<std::uint64_t>::max();
  std::mutex mutex_;
  Render render_;
  int frameCount_;
  double fps_;
  bool loop_;
  std::uint64_t offsetNs_;
  std::string name_;
  double paceFps_;
  std::chrono::steady_clock::time_point start_;
  std::condition_variable rendered_cv_;
  std::uint64_t rendered_ = kNone;
  std::array<std::uint64_t, 2> next_{};
  Views images_;
};

class SimulatedCamera final : public FrameSource {
 public:
  SimulatedCamera(std::shared_ptr<SharedSimulation> shared, int view) : shared_(std::move(shared)), view_(view) {}
  int next(Frame& out, int timeoutMs) override { return shared_->next(view_, out, own_, error_, timeoutMs); }
  std::string name() const override { return shared_->name() + (view_ == 1 ? " (camera 2)" : ""); }
  std::string lastError() const override { return error_; }

 private:
  std::shared_ptr<SharedSimulation> shared_;
  int view_;
  RgbImage own_;
  std::string error_;
};

using Sources = std::array<std::unique_ptr<FrameSource>, 2>;

Sources fromShared(std::shared_ptr<SharedSimulation> shared, int views) {
  Sources out;
  out[0] = std::make_unique<SimulatedCamera>(shared, 0);
  if (views == 2) out[1] = std::make_unique<SimulatedCamera>(shared, 1);
  return out;
}

Result<poses::Sequence> handSequence(const SimSourceOptions& o) {
  if (o.handSequence) return *o.handSequence;
  return poses::Sequence::make(o.sequence, o.frames, o.seed);
}

}  // namespace

Result<Sources> openSimulatedSources(const LiveScene& scene, const SimSourceOptions& o) {
  if (Status s = sim::validateStereoOffset(o.offsetMs); !s) return s;
  sim::SimulationConfig config = o.config;
  config.camera = scene.camera;
  switch (scene.mode) {
    case LiveMode::kOneHand: {
      Result<poses::Sequence> seq = handSequence(o);
      if (!seq) return seq.status();
      Sources out;
      out[0] = std::make_unique<SimulatedFrameSource>(*scene.hands[0], *scene.handGarments[0], config,
                                                      std::move(seq.value()), o.loop);
      return out;
    }
    case LiveMode::kTwoHands: {
      Result<poses::TwoHandSequence> seq = poses::TwoHandSequence::make(o.sequence, o.frames, o.seed);
      if (!seq) return seq.status();
      auto simulator = std::make_shared<sim::TwoHandSimulator>(
          std::array<sim::SimulatedHand, 2>{sim::SimulatedHand{scene.hands[0], *scene.handGarments[0]},
                                            sim::SimulatedHand{scene.hands[1], *scene.handGarments[1]}},
          config);
      auto sequence = std::make_shared<poses::TwoHandSequence>(std::move(seq.value()));
      Render render = [simulator, sequence](int i, Views& v) { v[0] = simulator->render(*sequence, i).image; };
      return fromShared(std::make_shared<SharedSimulation>(render, sequence->frameCount(), sequence->fps(), o.loop, 0.0,
                                                           "sim:" + sequence->name(), o.paceFps),
                        1);
    }
    case LiveMode::kStereoHand: {
      Result<poses::Sequence> seq = handSequence(o);
      if (!seq) return seq.status();
      auto simulator = std::make_shared<sim::StereoFrameSimulator>(*scene.hands[0], *scene.handGarments[0], config,
                                                                   scene.handRig, o.offsetMs * 1e-3);
      auto sequence = std::make_shared<poses::Sequence>(std::move(seq.value()));
      Render render = [simulator, sequence](int i, Views& v) {
        sim::StereoSimulatedFrame f = simulator->render(*sequence, i);
        v[0] = std::move(f.first.image);
        v[1] = std::move(f.second.image);
      };
      return fromShared(std::make_shared<SharedSimulation>(render, sequence->frameCount(), sequence->fps(), o.loop,
                                                           o.offsetMs, "sim:" + sequence->name(), o.paceFps),
                        2);
    }
    case LiveMode::kBody: {
      Result<sim::BodySequence> seq = sim::BodySequence::make(o.sequence, o.bodyFrames, o.seed);
      if (!seq) return seq.status();
      sim::BodySimulationConfig body;
      body.rig = scene.bodyRig;
      body.lamp = o.lamp;
      body.view1DelaySeconds = o.offsetMs * 1e-3;
      body.seed = o.seed;
      auto simulator = std::make_shared<sim::BodySimulator>(*scene.body, *scene.bodyGarment, body);
      auto sequence = std::make_shared<sim::BodySequence>(std::move(seq.value()));
      Render render = [simulator, sequence](int i, Views& v) {
        sim::BodyFrame f = simulator->render(*sequence, i);
        v[0] = std::move(f.images[0]);
        v[1] = std::move(f.images[1]);
      };
      return fromShared(std::make_shared<SharedSimulation>(render, sequence->frameCount(), sequence->fps(), o.loop,
                                                           o.offsetMs, "sim:" + sequence->name(), o.paceFps),
                        2);
    }
  }
  return Status::error("unknown live mode");
}

}  // namespace chromocap::eval
