// §8.2.1 two cameras on one hand: two single-view trackers, a fused prior, one two-view solve
// (stereo_tracker.h).
#include "chromocap/stereo_tracker.h"

#include "chromocap/rasterizer.h"
#include "chromocap/stereo_rig.h"
#include "tracker/pose_render.h"

#include <cmath>
#include <cstdlib>
#include <string>

namespace chromocap {

struct StereoTracker::Rounds {
  std::array<tracking::PoseRender, kStereoViewCount> render;
  std::array<CorrespondenceBuilder, kStereoViewCount> builder;
  std::array<IkConstraintSet, kStereoViewCount> constraints{};
};

Status StereoTrackerConfig::validate() const {
  if (Status s = view.validate(); !s) return s;
  if (Status s = ik.validate(); !s) return Status::error("stereo." + s.message());
  if (Status s = validateIkCovariances(covariances); !s) return Status::error("stereo.ik_covariances: " + s.message());
  if (rounds < 1 || rounds > 5) return Status::error("stereo.rounds: " + std::to_string(rounds) + " is outside 1..5");
  if (maxOffsetNs < 0 || maxOffsetNs > 1'000'000'000)
    return Status::error("stereo.max_offset_ns: " + std::to_string(maxOffsetNs) + " is outside 0..1e9");
  return Status::ok();
}

RayClosestPoint closestPointOfRays(const Vec3d& o0, const Vec3d& d0, const Vec3d& o1, const Vec3d& d1) {
  // Minimise |o0 + s d0 - o1 - u d1|^2 over s, u.
  const Vec3d w = o0 - o1;
  const double a = d0.dot(d0), b = d0.dot(d1), c = d1.dot(d1), d = d0.dot(w), e = d1.dot(w);
  const double den = a * c - b * b;
  RayClosestPoint out;
  if (!(den > 1e-9 * a * c)) return out;  // parallel within ~0.002 degrees
  const double s = (b * e - c * d) / den, u = (a * e - b * d) / den;
  if (!(s > 0.0) || !(u > 0.0)) return out;
  const Vec3d p0 = o0 + s * d0, p1 = o1 + u * d1;
  out.valid = true;
  out.midpoint = 0.5 * (p0 + p1);
  out.gapMm = (p0 - p1).norm();
  return out;
}

Result<std::unique_ptr<StereoTracker>> StereoTracker::create(const StereoTrackerConfig& config,
                                                             const DatabaseView& database,
                                                             const HandModel& model,
                                                             const ColourModel& colours,
                                                             const Garment& garment,
                                                             const CameraIntrinsics& first,
                                                             const StereoCamera& second,
                                                             const Clock* clock) {
  if (Status s = config.validate(); !s) return s;
  std::array<std::unique_ptr<Tracker>, kStereoViewCount> views;
  const std::array<const CameraIntrinsics*, kStereoViewCount> cameras{&first, &second.camera};
  for (int v = 0; v < kStereoViewCount; ++v) {
    Result<std::unique_ptr<Tracker>> t =
        Tracker::create(config.view, database, model, colours, garment, *cameras[static_cast<std::size_t>(v)], clock);
    if (!t) return Status::error(std::string(v == 0 ? "camera 1: " : "camera 2: ") + t.message());
    views[static_cast<std::size_t>(v)] = std::move(t.value());
  }
  Result<StereoIkSolver> solver = StereoIkSolver::create(model, first, second, config.covariances, config.ik);
  if (!solver) return Status::error("stereo.ik: " + solver.message());
  Result<CorrespondenceBuilder> b0 = CorrespondenceBuilder::create(model.mesh(), first, config.view.correspondences);
  Result<CorrespondenceBuilder> b1 = CorrespondenceBuilder::create(model.mesh(), second.camera, config.view.correspondences);
  if (!b0 || !b1) return Status::error("stereo.correspondences: " + (b0 ? b1.message() : b0.message()));
  auto rounds = std::unique_ptr<Rounds>(new Rounds{
      {tracking::PoseRender(model, first), tracking::PoseRender(model, second.camera)},
      {std::move(b0.value()), std::move(b1.value())}});
  return std::unique_ptr<StereoTracker>(new StereoTracker(config, model, first, second, std::move(views),
                                                          std::move(solver.value()), std::move(rounds)));
}

StereoTracker::StereoTracker(const StereoTrackerConfig& config, const HandModel& model,
                             const CameraIntrinsics& first, const StereoCamera& second,
                             std::array<std::unique_ptr<Tracker>, kStereoViewCount> views,
                             StereoIkSolver solver, std::unique_ptr<Rounds> rounds)
    : config_(config), model_(model), first_(first), rig_(second), views_(std::move(views)),
      solver_(std::move(solver)), rounds_(std::move(rounds)) {}

StereoTracker::~StereoTracker() = default;

// One more round: q rendered in each used view (camera 2 at q (+) lag), correspondences against
// that view's patch map inside its refined region, a solve from q with the same prior.
HandPose StereoTracker::solveAgain(const HandPose& q, StereoIkProblem& problem) {
  Rounds& r = *rounds_;
  for (int v = 0; v < kStereoViewCount; ++v) {
    const auto k = static_cast<std::size_t>(v);
    if (!diagnostics_.used[k]) continue;
    IkConstraintSet& set = r.constraints[k];
    set.count = 0;
    const HandPose inView = v == 0 ? q : poseInSecondCamera(rig_, applyTangent(q, problem.lag));
    const ImageRegion& region = views_[k]->diagnostics().refined;
    if (r.render[k].render(inView, region) > 0)
      r.builder[k].build(r.render[k].predicted(), views_[k]->refinedPatches(), region, set);
    problem.views[k].constraints = set.view();
  }
  problem.start = q;
  diagnostics_.ik = solver_.solve(problem);
  return diagnostics_.ik.status == IkStatus::kOk ? diagnostics_.ik.pose : q;
}

void StereoTracker::reset() {
  for (auto& v : views_) v->reset();
  previous_.reset();
  lastFirst_.reset();
}

void StereoTracker::remember(const HandPose& q) { previous_ = q; }

// lag = (offset / dt) (q1_t (-) q1_t-1), camera 1's own single-view answers of this pair and the
// last: camera 1 alone is independent of the stereo answer, so the lag does not feed back on
// itself (the stereo answers' own motion did: at 30 ms, e_t = -b (e_t-1 - e_t-2) with b near 1
// has a root beyond -1 and the error grew without bound).
PoseTangent StereoTracker::lagFor(const TrackedPose& first, std::int64_t offsetNs) const {
  if (!config_.compensateOffset || offsetNs == 0 || !first.found || !lastFirst_) return PoseTangent::Zero();
  if (first.timestampNs <= lastFirstTimestampNs_) return PoseTangent::Zero();
  const double dt = static_cast<double>(first.timestampNs - lastFirstTimestampNs_);
  PoseTangent lag = poseDifference(first.pose, *lastFirst_) * (static_cast<double>(offsetNs) / dt);
  if (!lag.allFinite()) lag.setZero();
  return lag;
}

// The prior of stereo_tracker.h: the better lookup's pose, the wrist triangulated.
HandPose StereoTracker::fusePrior(const PoseTangent& lag) {
  StereoDiagnostics& d = diagnostics_;
  const bool both = d.used[0] && d.used[1];
  const HandPose first = viewPoses_[0].pose;
  // Camera 2's answer at camera 1's time.
  const HandPose second = applyTangent(poseInFirstCamera(rig_, viewPoses_[1].pose), -lag);
  if (!both) {
    d.priorView = d.used[0] ? 0 : 1;
    return model_.clampToLimits(d.used[0] ? first : second);
  }
  d.priorView = viewPoses_[1].confidence > viewPoses_[0].confidence ? 1 : 0;
  HandPose prior = d.priorView == 0 ? first : second;
  const Vec3d w0 = first.segment<3>(dof::kTx).cast<double>();
  const Vec3d w1 = second.segment<3>(dof::kTx).cast<double>();
  const Vec3d c1 = secondCameraCentre(rig_);
  const RayClosestPoint r = closestPointOfRays(Vec3d::Zero(), w0, c1, w1 - c1);
  d.triangulated = r.valid;
  d.rayGapMm = r.gapMm;
  if (r.valid) prior.segment<3>(dof::kTx) = r.midpoint.cast<float>();
  return model_.clampToLimits(prior);
}

TrackedPose StereoTracker::track(const Frame& first, const Frame& second, std::int64_t offsetNs) {
  diagnostics_ = {};
  diagnostics_.offsetNs = offsetNs;
  viewPoses_[0] = views_[0]->track(first);
  viewPoses_[1] = views_[1]->track(second);
  const PoseTangent lag = lagFor(viewPoses_[0], offsetNs);
  if (viewPoses_[0].found) {
    lastFirst_ = viewPoses_[0].pose;
    lastFirstTimestampNs_ = viewPoses_[0].timestampNs;
  } else {
    lastFirst_.reset();
  }
  const bool inTime = std::llabs(offsetNs) <= config_.maxOffsetNs;
  for (int v = 0; v < kStereoViewCount; ++v) {
    const auto k = static_cast<std::size_t>(v);
    diagnostics_.found[k] = viewPoses_[k].found;
    diagnostics_.used[k] = viewPoses_[k].found && (v == 0 || inTime);
  }
  TrackedPose out;
  out.frame = first.sequence;
  out.timestampNs = first.timestampNs;
  if (!diagnostics_.used[0] && !diagnostics_.used[1]) {
    previous_.reset();  // a loss starts the next pair clean, as Tracker does
    return out;
  }
  diagnostics_.lag = lag;
  diagnostics_.prior = fusePrior(lag);
  StereoIkProblem problem;
  problem.prior = diagnostics_.prior;
  if (config_.temporal) problem.previous = previous_;
  problem.lag = lag;
  for (int v = 0; v < kStereoViewCount; ++v) {
    const auto k = static_cast<std::size_t>(v);
    if (diagnostics_.used[k]) problem.views[k].constraints = views_[k]->diagnostics().constraints.view();
  }
  diagnostics_.ik = solver_.solve(problem);
  HandPose q = diagnostics_.ik.status == IkStatus::kOk ? diagnostics_.ik.pose : diagnostics_.prior;
  for (int round = 1; round < config_.rounds; ++round) q = solveAgain(q, problem);
  for (int v = 0; v < kStereoViewCount; ++v)
    diagnostics_.constraints[static_cast<std::size_t>(v)] =
        static_cast<int>(problem.views[static_cast<std::size_t>(v)].constraints.size());
  remember(q);

  const TrackedPose& shown = diagnostics_.used[0] ? viewPoses_[0] : viewPoses_[1];
  out.found = true;
  out.confidence = shown.confidence;
  out.box = diagnostics_.used[0] ? shown.box : GloveBox{};
  out.pose = q;
  model_.forwardKinematics(q, out.joints3);
  for (int j = 0; j < kJointCount; ++j) {
    const auto k = static_cast<std::size_t>(j);
    const Vec3d p = out.joints3[k].cast<double>();
    out.joints2[k] = p.z() > kNearPlaneMm ? Vec2f(first_.project(p).cast<float>()) : Vec2f::Zero();
  }
  return out;
}

}  // namespace chromocap
