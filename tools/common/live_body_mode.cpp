// The body mode of the live seam (live_session.h; thesis ch. 6): the shirt in two cameras.
#include "live_session.h"

#include "assets.h"
#include "body_database.h"
#include "profile_file.h"
#include "running_median.h"
#include "sim/body_simulator.h"

#include <algorithm>
#include <cstdio>

namespace chromocap::eval {

namespace {

std::string defaultShirt() { return dataDirectory() + "/garments/shirt20.garment"; }

// The stage frame of a calibrated rig is camera 1's: X_2 = R X_1 + t (profile.h).
StereoRig bodyRigFromProfile(const CalibrationProfile& p) {
  StereoRig rig;
  rig.cameras[0] = p.camera;
  rig.cameras[1] = p.stereo->camera;
  rig.stageToCamera[1].linear() = p.stereo->rotation.cast<float>();
  rig.stageToCamera[1].translation() = p.stereo->translation.cast<float>();
  return rig;
}

struct BodyParts {
  BodyModel model;
  Garment garment;
  platform::DatabaseFile database;
  ColourModel colours;
  Mat3f whiteBalance = Mat3f::Identity();
  StereoRig rig;
};

class BodyLive final : public LiveSession {
 public:
  BodyLive(std::unique_ptr<BodyParts> parts, const LiveOptions& o)
      : p_(std::move(parts)), config_(o.body), period_(o.framePeriodSeconds) {}
  LiveMode mode() const override { return LiveMode::kBody; }

  // §6.1.2's unsynchronised webcams: the pairing's offset enters the IK as view 1's lead in
  // frame periods (BodyTrackerConfig::view1Lead). Two free-running cameras drift apart, so the
  // lead follows the running median of the last kLeadWindow pairs' offsets (the median: one
  // frame delivered late by its driver does not move it); the tracker is built on the first
  // pair and its lead set before every later one (docs/BODY.md).
  Status track(std::span<const Frame> frames, std::int64_t offsetNs, std::span<const std::string> names,
               LivePoses& out) override {
    if (!tracker_) {
      for (int v = 0; v < kBodyViews; ++v) {
        const CameraIntrinsics& c = p_->rig.cameras[static_cast<std::size_t>(v)];
        const Frame& f = frames[static_cast<std::size_t>(v)];
        if (f.image.width != c.width || f.image.height != c.height)
          return Status::error(names[static_cast<std::size_t>(v)] + ": frame " + std::to_string(f.sequence) + " is " +
                               std::to_string(f.image.width) + "x" + std::to_string(f.image.height) +
                               ", but camera " + std::to_string(v + 1) + " of the rig is " + std::to_string(c.width) +
                               "x" + std::to_string(c.height));
      }
      offsets_.add(offsetNs);
      BodyTrackerConfig config = config_;
      config.view1Lead = lead();
      Result<std::unique_ptr<BodyTracker>> t = BodyTracker::create(p_->model, p_->garment, p_->colours, p_->whiteBalance,
                                                                   p_->database.view(), p_->rig, config);
      if (!t) return t.status();
      tracker_ = std::move(t.value());
    } else {
      offsets_.add(offsetNs);
      tracker_->setView1Lead(lead());
    }
    out.hands = 0;
    out.isBody = true;
    out.body = tracker_->track({frames[0].image, frames[1].image});
    out.bodyView1Lead = tracker_->view1Lead();
    return Status::ok();
  }
  void reset() override {
    if (tracker_) tracker_->reset();
  }
  StageTimes stageTimes() const override { return {}; }
  std::array<const platform::MappedFile*, 2> databases() const override { return {&p_->database.file(), nullptr}; }
  LiveScene scene() const override {
    LiveScene sc;
    sc.mode = mode();
    sc.body = &p_->model;
    sc.bodyGarment = &p_->garment;
    sc.bodyRig = p_->rig;
    sc.camera = p_->rig.cameras[0];
    return sc;
  }

 private:
  std::unique_ptr<BodyParts> p_;
  BodyTrackerConfig config_;
  double period_;
  std::unique_ptr<BodyTracker> tracker_;
  static constexpr std::size_t kLeadWindow = 15;  // half a second at 30 fps
  RunningMedian<kLeadWindow> offsets_;

  float lead() const { return std::clamp(static_cast<float>(offsets_.median() * 1e-9 / period_), -2.0f, 2.0f); }
};

}  // namespace

Result<std::unique_ptr<LiveSession>> openBody(const LiveOptions& o) {
  const LiveKeys& k = o.keys;
  if (Status s = o.body.validate(); !s) return s;
  if (o.session.database.empty()) return Status::error(k.database + ": a body database is required (chromocap body db build)");
  const std::string garmentPath = o.session.garment.empty() ? defaultShirt() : o.session.garment;
  Result<Garment> garment = loadGarment(garmentPath);
  if (!garment) return Status::error(k.garment + ": " + garment.message());
  Result<platform::DatabaseFile> db = platform::openDatabase(o.session.database, Verify::Full);
  if (!db) return Status::error(k.database + ": " + db.message());
  if (Status s = dbbuild::checkBodyDatabase(db->view(), *garment); !s)
    return Status::error(k.database + ": " + o.session.database + ": " + s.message());
  // The model the database was rendered with: its lookups assume that arm length and width.
  Result<BodyShape> shape = dbbuild::bodyShapeOf(db->view());
  if (!shape) return Status::error(k.database + ": " + shape.message());
  Result<BodyModel> model = BodyModel::create(*shape);
  if (!model) return model.status();

  std::optional<CalibrationProfile> profile;
  if (!o.session.profile.empty()) {
    Result<CalibrationProfile> p = loadProfile(o.session.profile);
    if (!p) return Status::error(k.profile + ": " + p.message());
    profile = p.value();
  }
  StereoRig rig;
  if (profile && profile->stereo) {
    rig = bodyRigFromProfile(*profile);
  } else if (o.simulatedSources) {
    rig = sim::standardStereoRig();
  } else {
    return Status::error(k.source2 + ": the body's two cameras need their stereo extrinsics: give " + k.profile +
                         (profile ? " (" + o.session.profile + " has no 'stereo' statement)" : std::string()) +
                         " with a 'stereo' statement (chromocap calibrate stereo, docs/STEREO.md)");
  }
  Result<ColourModel> colours = Status::error("");
  if (!o.session.colours.empty()) {
    colours = loadColourModel(o.session.colours);
  } else if (profile) {
    Result<std::optional<ColourModel>> c = profileColours(*profile, o.session.profile);
    if (!c) return Status::error(k.profile + ": " + c.message());
    colours = c->has_value() ? Result<ColourModel>(**c) : fitBodyColourModelFromSimulation(*model, *garment);
  } else {
    colours = fitBodyColourModelFromSimulation(*model, *garment);
  }
  if (!colours) return colours.status();
  auto parts = std::unique_ptr<BodyParts>(new BodyParts{std::move(model.value()), std::move(garment.value()),
                                                        std::move(db.value()), colours.value(), Mat3f::Identity(), rig});
  if (profile && profile->whiteBalance) parts->whiteBalance = *profile->whiteBalance;
  return std::unique_ptr<LiveSession>(std::make_unique<BodyLive>(std::move(parts), o));
}

}  // namespace chromocap::eval
