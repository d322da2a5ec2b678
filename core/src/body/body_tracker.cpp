#include "chromocap/body_tracker.h"

#include "body/body_ik.h"
#include "body/body_view.h"
#include "chromocap/hamming_lookup.h"
#include "chromocap/pose_math.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace chromocap {

Status BodyTrackerConfig::validate() const {
  if (ikIterations < 1 || ikIterations > 50) return Status::error("BodyTrackerConfig.ikIterations must be 1..50");
  if (!(regionMargin >= 0.0f && regionMargin <= 4.0f)) return Status::error("BodyTrackerConfig.regionMargin must be 0..4");
  if (minPatchPixels < 1) return Status::error("BodyTrackerConfig.minPatchPixels must be >= 1");
  if (rerank < 1 || rerank > 2048) return Status::error("BodyTrackerConfig.rerank must be 1..2048");
  if (!(constraintSigmaPx > 0.0f)) return Status::error("BodyTrackerConfig.constraintSigmaPx must be > 0");
  if (!(priorAngleRad > 0.0f)) return Status::error("BodyTrackerConfig.priorAngleRad must be > 0");
  if (!(retryRmsPx > 0.0f)) return Status::error("BodyTrackerConfig.retryRmsPx must be > 0");
  if (!(view1Lead >= -2.0f && view1Lead <= 2.0f)) return Status::error("BodyTrackerConfig.view1Lead must be -2..2");
  return Status::ok();
}

const char* toString(BodyStage stage) {
  switch (stage) {
    case BodyStage::kClassify: return "classify";
    case BodyStage::kLookup: return "lookup";
    case BodyStage::kConstraints: return "constraints";
    case BodyStage::kIk: return "ik";
    case BodyStage::kFinish: return "finish";
  }
  return "unknown";
}

namespace body {

// Adds the time since the last lap to a stage (nothing without a clock).
class StageTimer {
 public:
  StageTimer(const Clock* clock, std::array<std::uint64_t, kBodyStageCount>& ns)
      : clock_(clock), ns_(ns), last_(clock ? clock->nowNs() : 0) {}
  void lap(BodyStage stage) {
    if (!clock_) return;
    const std::uint64_t now = clock_->nowNs();
    ns_[static_cast<std::size_t>(stage)] += now - last_;
    last_ = now;
  }

 private:
  const Clock* clock_;
  std::array<std::uint64_t, kBodyStageCount>& ns_;
  std::uint64_t last_;
};

}  // namespace body

struct BodyTracker::Impl {
  Impl(const BodyModel& m, const StereoRig& r, const body::BodyIkWeights& w, const BodyTrackerConfig& c)
      : model(m), rig(r), config(c), ik(m, r, w, c.ikIterations),
        rasterizer(std::max(r.cameras[0].width, r.cameras[1].width),
                   std::max(r.cameras[0].height, r.cameras[1].height),
                   static_cast<int>(m.mesh().vertices.size())) {}

  const BodyModel& model;
  StereoRig rig;
  BodyTrackerConfig config;
  body::BodyIk ik;
  Rasterizer rasterizer;
  std::array<PosedMesh, kBodyViews> posed;  // one per view: a view's maps and mesh stay its own
  std::vector<body::BodyView> views;
  std::array<body::BodyConstraint, body::kMaxBodyConstraints> constraints{}, retryConstraints{};
  std::optional<BodyPose> previous;
  const Clock* clock = nullptr;
};

Result<std::unique_ptr<BodyTracker>> BodyTracker::create(const BodyModel& model, const Garment& garment,
                                                         const ColourModel& colours, const Mat3f& initialWhiteBalance,
                                                         const DatabaseView& database, const StereoRig& rig,
                                                         const BodyTrackerConfig& config, const Clock* clock) {
  if (Status s = config.validate(); !s) return s;
  if (garment.kind != GarmentKind::kBody)
    return Status::error("garment '" + garment.name + "' is not a body garment (its file needs 'kind body')");
  if (Status s = validateColourModel(colours); !s) return s;
  body::BodyIkWeights weights;
  weights.constraintSigmaPx = config.constraintSigmaPx;
  weights.priorAngleRad = config.priorAngleRad;
  auto impl = std::make_unique<Impl>(model, rig, weights, config);
  impl->clock = clock;
  for (PosedMesh& p : impl->posed) model.pose(BodyModel::neutralPose(), p);
  impl->views.reserve(kBodyViews);
  body::ViewSettings settings{config.whiteBalance, config.regionMargin, config.minPatchPixels};
  for (int v = 0; v < kBodyViews; ++v) {
    Result<WhiteBalanceTracker> wb = WhiteBalanceTracker::create(colours, garment, initialWhiteBalance);
    if (!wb) return wb.status();
    Result<std::unique_ptr<HammingLookup>> lookup =
        HammingLookup::create(database, static_cast<std::size_t>(config.rerank));
    if (!lookup) return lookup.status();
    impl->views.emplace_back(v, model, garment, colours, std::move(*wb), std::move(*lookup), database, rig,
                             settings, impl->rasterizer, impl->posed[static_cast<std::size_t>(v)]);
  }
  return std::unique_ptr<BodyTracker>(new BodyTracker(std::move(impl)));
}

BodyTracker::BodyTracker(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
BodyTracker::~BodyTracker() = default;

void BodyTracker::reset() {
  impl_->previous.reset();
  for (body::BodyView& v : impl_->views) v.reset();
}

void BodyTracker::setView1Lead(float lead) {
  if (!std::isfinite(lead)) return;
  impl_->config.view1Lead = std::clamp(lead, -2.0f, 2.0f);
}

float BodyTracker::view1Lead() const { return impl_->config.view1Lead; }

const Mat3f& BodyTracker::whiteBalance(int view) const {
  return impl_->views[static_cast<std::size_t>(view)].whiteBalance();
}

body::BodyIkResult BodyTracker::solveFrom(body::BodyIkProblem& problem, body::BodyConstraint* constraints,
                                          std::array<int, kBodyViews>& counts, const BodyTrackResult& result,
                                          body::StageTimer& timer) {
  Impl& s = *impl_;
  int n = 0;
  for (int v = 0; v < kBodyViews; ++v) {
    const auto k = static_cast<std::size_t>(v);
    if (!result.views[k].found) continue;
    counts[k] = s.views[k].addConstraints(problem.start, constraints + n, body::kMaxBodyConstraints - n);
    n += counts[k];
  }
  problem.constraints = constraints;
  problem.constraintCount = n;
  timer.lap(BodyStage::kConstraints);
  const body::BodyIkResult solved = s.ik.solve(problem);
  timer.lap(BodyStage::kIk);
  return solved;
}

BodyTrackResult BodyTracker::track(const std::array<RgbImageView, kBodyViews>& frames) {
  Impl& s = *impl_;
  BodyTrackResult result;
  std::array<BodyPose, kBodyViews> estimates;
  std::array<float, kBodyViews> weights{};
  int seen = 0;
  body::StageTimer timer(s.clock, result.stageNs);
  for (int v = 0; v < kBodyViews; ++v) {
    const auto k = static_cast<std::size_t>(v);
    s.views[k].classify(frames[k]);
    timer.lap(BodyStage::kClassify);
    const std::optional<BodyPose> e = s.views[k].estimate();
    timer.lap(BodyStage::kLookup);
    result.views[k].region = s.views[k].region();
    if (!e) continue;
    estimates[static_cast<std::size_t>(seen)] = *e;
    weights[static_cast<std::size_t>(seen)] = 1.0f;
    ++seen;
    result.views[k].found = true;
    result.views[k].crop = s.views[k].crop();
  }
  if (seen == 0) {
    reset();
    return result;
  }
  // §6.3: the views' blended lookups, fused, are the pose prior.
  const BodyPose prior = blendPoses({estimates.data(), static_cast<std::size_t>(seen)},
                                    {weights.data(), static_cast<std::size_t>(seen)});
  result.prior = prior;
  // Hypothesis A: from the previous frame's pose (the lookup's on the first frame).
  body::BodyIkProblem problem;
  if (s.config.posePrior) problem.prior = prior;
  problem.previous = s.previous;
  problem.viewLead = {0.0f, s.config.view1Lead};
  problem.start = s.previous ? *s.previous : prior;
  std::array<int, kBodyViews> counts{};
  body::BodyIkResult solved = solveFrom(problem, s.constraints.data(), counts, result, timer);
  // Hypothesis B (§6.3, the prior's part in fast motion): when A fits the views poorly, start
  // again from the lookup's estimate (placed where the previous frame was) and keep the
  // lower energy. Without the prior the tracker has nothing to start again from.
  if (s.config.posePrior && s.previous && solved.finalRmsPx > s.config.retryRmsPx) {
    body::BodyIkProblem retry = problem;
    retry.start = prior;
    retry.start.head<3>() = s.previous->head<3>();
    std::array<int, kBodyViews> retryCounts{};
    const body::BodyIkResult b = solveFrom(retry, s.retryConstraints.data(), retryCounts, result, timer);
    if (b.finalCost < solved.finalCost) solved = b, counts = retryCounts;
  }
  for (int v = 0; v < kBodyViews; ++v) result.views[static_cast<std::size_t>(v)].constraints = counts[static_cast<std::size_t>(v)];
  result.found = true;
  result.pose = solved.pose;
  result.ikRmsPx = solved.finalRmsPx;
  s.model.forwardKinematics(solved.pose, result.joints3);
  for (int v = 0; v < kBodyViews; ++v) {
    const auto k = static_cast<std::size_t>(v);
    for (int j = 0; j < kBodyJointCount; ++j) {
      const auto jk = static_cast<std::size_t>(j);
      const Vec3f c = s.rig.stageToCamera[k] * result.joints3[jk];
      result.views[k].joints2[jk] = s.rig.cameras[k].project(c.cast<double>()).cast<float>();
    }
    if (result.views[k].found) s.views[k].finish(frames[k], solved.pose);
  }
  s.previous = solved.pose;
  timer.lap(BodyStage::kFinish);
  return result;
}

}  // namespace chromocap
