// The three hand modes of the live seam (live_session.h): one glove, two gloves in one camera,
// one glove in two cameras. Each wraps the core tracker of its mode; none allocates per frame.
#include "live_session.h"

#include "profile_file.h"
#include "stereo_config.h"
#include "two_hand_session.h"

#include "chromocap/stereo_rig.h"

#include <initializer_list>

namespace chromocap::eval {

namespace {

// The modes built for one camera size refuse another (a profile gives the real camera's).
Status checkSize(const Frame& frame, const CameraIntrinsics& camera, const std::string& source) {
  if (frame.image.width == camera.width && frame.image.height == camera.height) return Status::ok();
  return Status::error(source + ": frame " + std::to_string(frame.sequence) + " is " + std::to_string(frame.image.width) +
                       "x" + std::to_string(frame.image.height) + ", but the camera model is " +
                       std::to_string(camera.width) + "x" + std::to_string(camera.height) +
                       " (a calibration profile of this camera gives its size)");
}

// The modes built for fixed camera sizes check the first frame of each view against its camera
// model, once: a source does not change its size within a session.
class FirstFrameCheck {
 public:
  Status operator()(std::span<const Frame> frames, std::span<const std::string> names,
                    std::initializer_list<const CameraIntrinsics*> cameras) {
    if (done_) return Status::ok();
    std::size_t v = 0;
    for (const CameraIntrinsics* camera : cameras) {
      if (Status st = checkSize(frames[v], *camera, names[v]); !st) return st;
      ++v;
    }
    done_ = true;
    return Status::ok();
  }

 private:
  bool done_ = false;
};

struct Glove {
  const HandModel* model;
  const Garment* garment;
};

// What the simulated sources render for a hand mode (LiveScene): its gloves in camera 1.
LiveScene handScene(LiveMode mode, const CameraIntrinsics& camera, std::initializer_list<Glove> gloves) {
  LiveScene sc;
  sc.mode = mode;
  std::size_t h = 0;
  for (const Glove& g : gloves) {
    sc.hands[h] = g.model;
    sc.handGarments[h++] = g.garment;
  }
  sc.camera = camera;
  return sc;
}

std::array<const platform::MappedFile*, 2> filesOf(const Session& s, const platform::DatabaseFile* second = nullptr) {
  return {&s.database.file(), second ? &second->file() : nullptr};
}

class OneHandLive final : public LiveSession {
 public:
  explicit OneHandLive(std::unique_ptr<Session> s) : s_(std::move(s)) {}
  LiveMode mode() const override { return LiveMode::kOneHand; }
  Status track(std::span<const Frame> frames, std::int64_t, std::span<const std::string> names,
               LivePoses& out) override {
    if (Status st = matchCameraToSource(*s_, frames[0], names[0]); !st) return st;
    out.hands = 1;
    out.hand[0] = s_->tracker->track(frames[0]);
    return Status::ok();
  }
  void reset() override { s_->tracker->reset(); }
  StageTimes stageTimes() const override { return s_->tracker->diagnostics().times; }
  std::array<const platform::MappedFile*, 2> databases() const override { return filesOf(*s_); }
  LiveScene scene() const override { return handScene(mode(), s_->tracker->camera(), {{&s_->model, &s_->garment}}); }

 private:
  std::unique_ptr<Session> s_;
};

class TwoHandLive final : public LiveSession {
 public:
  explicit TwoHandLive(std::unique_ptr<TwoHandSession> s) : s_(std::move(s)) {}
  LiveMode mode() const override { return LiveMode::kTwoHands; }
  Status track(std::span<const Frame> frames, std::int64_t, std::span<const std::string> names,
               LivePoses& out) override {
    if (Status st = check_(frames, names, {&s_->tracker->tracker(0).camera()}); !st) return st;
    out.hands = s_->tracker->handCount();
    s_->tracker->track(frames[0], std::span<TrackedPose>(out.hand.data(), static_cast<std::size_t>(out.hands)));
    return Status::ok();
  }
  void reset() override { s_->tracker->reset(); }
  StageTimes stageTimes() const override { return s_->tracker->tracker(0).diagnostics().times; }
  std::array<const platform::MappedFile*, 2> databases() const override {
    return filesOf(*s_->first, &s_->secondDatabase);
  }
  LiveScene scene() const override {
    return handScene(mode(), s_->tracker->tracker(0).camera(),
                     {{&s_->model(0), &s_->garment(0)}, {&s_->model(1), &s_->garment(1)}});
  }

 private:
  std::unique_ptr<TwoHandSession> s_;
  FirstFrameCheck check_;
};

class StereoHandLive final : public LiveSession {
 public:
  StereoHandLive(std::unique_ptr<Session> s, std::unique_ptr<StereoTracker> t) : s_(std::move(s)), t_(std::move(t)) {}
  LiveMode mode() const override { return LiveMode::kStereoHand; }
  // docs/STEREO.md: the pairing's offset goes into the two-view IK as camera 2's lag.
  Status track(std::span<const Frame> frames, std::int64_t offsetNs, std::span<const std::string> names,
               LivePoses& out) override {
    if (Status st = check_(frames, names, {&t_->camera(), &t_->rig().camera}); !st) return st;
    out.hands = 1;
    out.hand[0] = t_->track(frames[0], frames[1], offsetNs);
    return Status::ok();
  }
  void reset() override { t_->reset(); }
  StageTimes stageTimes() const override { return t_->view(0).diagnostics().times; }
  std::array<const platform::MappedFile*, 2> databases() const override { return filesOf(*s_); }
  LiveScene scene() const override {
    LiveScene sc = handScene(mode(), t_->camera(), {{&s_->model, &s_->garment}});
    sc.handRig = t_->rig();
    return sc;
  }

 private:
  std::unique_ptr<Session> s_;
  std::unique_ptr<StereoTracker> t_;
  FirstFrameCheck check_;
};

// The second camera's pose: the profile's stereo statement, else (simulated sources only) the
// simulator's convergent rig.
Result<StereoCamera> handRig(const LiveOptions& o, const CameraIntrinsics& camera) {
  const LiveKeys& k = o.keys;
  if (o.session.profile.empty()) {
    if (o.simulatedSources) return convergentStereoRig(camera);
    return Status::error(k.source2 + ": two cameras need their stereo extrinsics: give " + k.profile +
                         " with a 'stereo' statement (chromocap calibrate stereo, docs/STEREO.md)");
  }
  Result<CalibrationProfile> profile = loadProfile(o.session.profile);
  if (!profile) return Status::error(k.profile + ": " + profile.message());
  Result<StereoCamera> rig = stereoRigFromProfile(*profile, o.session.profile);
  if (!rig) return Status::error(k.profile + ": " + rig.message() + " (" + k.source2 + " needs the stereo extrinsics)");
  return rig;
}

}  // namespace

Result<std::unique_ptr<LiveSession>> openOneHand(const LiveOptions& options) {
  Result<std::unique_ptr<Session>> s = openSession(options.session);
  if (!s) return s.status();
  return std::unique_ptr<LiveSession>(std::make_unique<OneHandLive>(std::move(s.value())));
}

Result<std::unique_ptr<LiveSession>> openTwoHands(const LiveOptions& options) {
  TwoHandSessionOptions o;
  o.first = options.session;
  o.secondDatabase = options.database2;
  o.secondGarment = options.garment2;
  o.multi = options.multi;
  Result<std::unique_ptr<TwoHandSession>> s = openTwoHandSession(o);
  if (!s) return Status::error(options.keys.database2 + ": " + s.message());
  return std::unique_ptr<LiveSession>(std::make_unique<TwoHandLive>(std::move(s.value())));
}

Result<std::unique_ptr<LiveSession>> openStereoHand(const LiveOptions& options) {
  Result<std::unique_ptr<Session>> s = openSession(options.session);
  if (!s) return s.status();
  Session& session = **s;
  const CameraIntrinsics camera = session.tracker->camera();
  Result<StereoCamera> rig = handRig(options, camera);
  if (!rig) return rig.status();
  const StereoTrackerConfig config =
      stereoConfigFrom(session.tracker->config(), options.stereoRounds, options.compensateOffset);
  Result<std::unique_ptr<StereoTracker>> t =
      StereoTracker::create(config, session.database.view(), session.model, session.colours, session.garment, camera,
                            *rig, &session.clock);
  if (!t) return t.status();
  if (session.whiteBalance)
    for (int v = 0; v < kStereoViewCount; ++v) (*t)->view(v).setWhiteBalance(*session.whiteBalance);
  return std::unique_ptr<LiveSession>(std::make_unique<StereoHandLive>(std::move(s.value()), std::move(t.value())));
}

}  // namespace chromocap::eval
