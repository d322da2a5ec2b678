// Tracker::track(): the stages of Figure 5-6 in order; each stage's code is in its own file
// (pipeline.h lists them).
#include "chromocap/tracker.h"

#include "chromocap/tiny_distance.h"
#include "chromocap/tiny_normalise.h"
#include "tracker/pipeline.h"
#include "tracker/place_in_camera.h"
#include "tracker/search_region.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace chromocap {

Result<std::unique_ptr<Tracker>> Tracker::create(const TrackerConfig& config,
                                                 const DatabaseView& database,
                                                 const HandModel& model,
                                                 const ColourModel& colours,
                                                 const Garment& garment,
                                                 const CameraIntrinsics& camera,
                                                 const Clock* clock) {
  if (Status s = config.validate(); !s) return s;
  if (database.size() == 0) return Status::error(database.sourceName() + ": database is empty");
  // A model of another length than the database's is tracked with the placement scaled by
  // their ratio (place_in_camera.h); past a factor of two (§6.1.1's sizes span 170..290 mm)
  // the database's proportions no longer stand for the hand.
  const float handScale = model.handLengthMm() / database.metadata().handLengthMm;
  if (!(handScale >= 0.5f && handScale <= 2.0f))
    return Status::error(database.sourceName() + ": built for a " +
                         std::to_string(database.metadata().handLengthMm) +
                         " mm hand but the hand model is " +
                         std::to_string(model.handLengthMm()) +
                         " mm (more than a factor of 2 apart)");
  if (camera.width <= 0 || camera.height <= 0)
    return Status::error("camera: width and height must be positive");
  if (Status s = validateColourModel(colours); !s) return Status::error("colour model: " + s.message());
  const TrackerStages& on = config.stages;
  Result<tracking::ClassifyStage> classify = tracking::ClassifyStage::create(
      colours, garment, camera.width, camera.height,
      {config.colourThreshold, config.denoise, on.whiteBalance, config.whiteBalance});
  if (!classify) return Status::error("tracker.white_balance: " + classify.message());
  auto p = std::unique_ptr<Pipeline>(new Pipeline{
      tracking::SearchRegion(camera.width, camera.height,
                             {config.regionMargin, config.regionMinHalfSize, config.fullSearchInterval}),
      std::nullopt, std::move(classify.value()), std::nullopt, nullptr, nullptr,
      tracking::BlendStage(config.ikCovariances, on.temporal ? config.temporalBlendGain : 0.0f), std::nullopt,
      std::nullopt, std::nullopt, std::nullopt, std::nullopt, 0});
  if (on.silhouetteGate) p->gate.emplace(camera.width, camera.height, config.silhouetteGate);
  if (on.silhouetteGate && config.silhouetteGate.attachFraction > 0.0f)
    p->detached.emplace(camera.width, camera.height);
  if (config.touchCut.candidates > 0) p->touchCut.emplace(camera.width, camera.height, config.touchCut);
  if (on.localise) {
    Result<tracking::LocateStage> l =
        tracking::LocateStage::create(config.locator, config.locatorMargin, camera.width, camera.height);
    if (!l) return l.status();
    p->locate.emplace(std::move(l.value()));
  }
  const bool wantHamming = config.lookup == LookupMethod::Hamming ||
                           (config.lookup == LookupMethod::Auto && database.hasCodes());
  if (wantHamming) {
    // Never fall back silently: brute force is ~100x slower on a large database (§4.2).
    Result<std::unique_ptr<HammingLookup>> h =
        HammingLookup::create(database, static_cast<std::size_t>(config.rerank));
    if (!h) return Status::error("tracker.lookup = hamming: " + h.message());
    p->hamming = std::move(h.value());
  } else {
    p->bruteForce = std::make_unique<BruteForceLookup>(database);
  }
  if (on.ik || on.whiteBalance || on.silhouetteGate) p->render.emplace(model, camera);
  if (on.ik) {
    PoseAssistedConfig refine = config.poseAssisted;
    if (!on.poseAssisted) {  // colour alone, patch labels only (refine_stage.h)
      refine.priorGain = 0.0f;
      refine.threshold = config.colourThreshold;
    }
    Result<tracking::RefineStage> r =
        tracking::RefineStage::create(colours, garment, camera.width, camera.height, refine);
    if (!r) return Status::error("tracker.pose_assisted: " + r.message());
    p->refine.emplace(std::move(r.value()));
    Result<tracking::IkStage> ik = tracking::IkStage::create(
        model, camera, config.correspondences, config.ik, config.ikCovariances, on.temporal,
        config.priorSpreadGain, config.silhouette);
    if (!ik) return ik.status();
    p->ik.emplace(std::move(ik.value()));
    if (config.rotationSearch.enabled())
      p->rotation.emplace(model, camera, garment, config.rotationSearch);
    if (config.hypotheses.enabled()) p->hypotheses.emplace(model, camera, garment, config.hypotheses);
  }
  if (config.staticCamera.enabled) {
    Result<tracking::BackgroundStage> b =
        tracking::BackgroundStage::create(config.staticCamera, camera.width, camera.height);
    if (!b) return b.status();
    p->background.emplace(std::move(b.value()));
    p->classify.useBackground(&*p->background);
    if (p->locate) p->locate->useBackground(&*p->background);
    if (p->refine) p->refine->useForeground(p->background->foreground());
  }
  return std::unique_ptr<Tracker>(new Tracker(config, database, model, camera, clock, std::move(p)));
}

Tracker::Tracker(const TrackerConfig& config, const DatabaseView& database,
                 const HandModel& model, const CameraIntrinsics& camera, const Clock* clock,
                 std::unique_ptr<Pipeline> pipeline)
    : config_(config),
      database_(database),
      model_(model),
      camera_(camera),
      clock_(clock),
      p_(std::move(pipeline)) {}

Tracker::~Tracker() = default;

void Tracker::setWhiteBalance(const Mat3f& w) { p_->classify.setWhiteBalance(w); }
const Mat3f& Tracker::whiteBalance() const { return p_->classify.whiteBalance(); }
ConstIdImageView Tracker::classified() const { return p_->classify.ids(); }
ConstIdImageView Tracker::refinedPatches() const {
  if (p_->answerKept) return p_->hypotheses->keptPatches();  // the answer was not the last fit
  return p_->refine ? p_->refine->patches() : ConstIdImageView{};
}
LookupMethod Tracker::lookupMethod() const {
  return p_->hamming ? LookupMethod::Hamming : LookupMethod::BruteForce;
}

void Tracker::reset() {
  p_->classify.restart();
  if (p_->background) p_->background->forget();  // a new session may see another scene
  forgetTrackState();
}

void Tracker::forgetTrack() { forgetTrackState(); }

void Tracker::forgetTrackState() {
  p_->region.lost();
  p_->expectedPixels = 0;
  if (p_->ik) p_->ik->forget();
  if (p_->gate) p_->gate->forget();
  lastConfidence_ = 0.0f;
  weakFrames_ = 0;
  gatedWeakFrames_ = 0;
  releaseTrial_ = false;
}

std::uint64_t Tracker::now() const { return clock_ ? clock_->nowNs() : 0; }

float Tracker::confidenceOf(std::uint32_t distance) const {
  return std::exp(-tinyDistanceToPixels(distance) / config_.confidenceScalePx);
}

TrackedPose Tracker::notFound(const Frame& frame, TrackStatus why) {
  diagnostics_.status = why;
  // A loss starts the next frame clean: whole-frame search, no temporal history.
  if (why != TrackStatus::kFrameSize) forgetTrackState();
  TrackedPose out;
  out.frame = frame.sequence;
  out.timestampNs = frame.timestampNs;
  out.hand = model_.side();
  return out;  // found = false, every other field zero: never a stale pose
}

// The crop inside the classified `region`: grown from the §5.1 window when there is one,
// mean shift without it. `crop` and `hand` are in frame pixels.
bool Tracker::cropAround(const ImageRegion& region, const LocatorResult& located, Crop& crop,
                         ImageRegion& hand) {
  const ConstIdImageView ids = subView(p_->classify.ids(), region);
  const Crop seed{located.centreX - static_cast<float>(region.x0),
                  located.centreY - static_cast<float>(region.y0), 0.5f * located.side};
  if (!(located.found ? seededCrop(ids, seed, config_.crop, crop, &hand)
                      : meanShiftCrop(ids, config_.crop, crop, &hand)))
    return false;
  crop.centreX += static_cast<float>(region.x0);
  crop.centreY += static_cast<float>(region.y0);
  hand = {hand.x0 + region.x0, hand.y0 + region.y0, hand.x1 + region.x0, hand.y1 + region.y0};
  return true;
}

// How well the database matches what one §5.1 mode holds: the best lookup distance of its
// crop (infinity when it holds no glove-sized crop, or none that matches better than `toBeat`),
// with a touching object cut when `cut`. No white-balance recovery: an object that is not the glove must not move W.
float Tracker::candidateDistance(const Frame& frame, const LocatorResult& located,
                                 const ImageRegion& region, bool cut, float toBeat) {
  bool searched = false;
  if (p_->classify.classify(frame.image, region, 0, 0, searched) < config_.minGlovePixels)
    return INFINITY;
  Crop crop;
  ImageRegion hand;
  int removed = 0;
  if (!cropHand(region, located, cut, crop, hand, removed)) return INFINITY;
  return lookUpDistance(crop, toBeat);
}

// §5.1 in `search`; a whole-frame search weighs its first modes by the lookup
// (TrackerConfig::locatorCandidates). Returns the region to classify (empty: nothing
// colourful); diagnostics_.located holds the chosen mode.
ImageRegion Tracker::locateHand(const Frame& frame, const ImageRegion& search) {
  if (!diagnostics_.fullFrame || config_.locatorCandidates < 2)
    return p_->locate->locate(frame.image, search, diagnostics_.located);
  const auto n = static_cast<std::size_t>(config_.locatorCandidates);
  const int found = p_->locate->locateModes(frame.image, search, std::span(p_->modes).first(n),
                                            std::span(p_->modeRegions).first(n));
  std::size_t best = 0;
  if (found > 1) {
    const bool cut = !(p_->gate && p_->gate->armed());  // as findGlove will crop the chosen one
    float bestDistance = INFINITY;
    for (std::size_t m = 0; m < static_cast<std::size_t>(found); ++m) {
      const float d = candidateDistance(frame, p_->modes[m], p_->modeRegions[m], cut, bestDistance);
      if (d < bestDistance) {
        bestDistance = d;
        best = m;
      }
    }
  }
  diagnostics_.located = p_->modes[best];
  diagnostics_.locatorMode = static_cast<int>(best);
  return found > 0 ? p_->modeRegions[best] : ImageRegion{};
}

// Classifies `region` (with §5.3.1's recovery when `recover`: a W that lost the glove is
// searched away even with nothing expected), removes what the last pose's prediction cannot
// explain (§5.3.3's d, the gate), and crops the hand from the `located` window, cutting a
// touching object when `cutUngated` and the gate stood aside. False: too few glove pixels
// left, or no crop grows. Adds the classify, gate and crop times to `times`.
bool Tracker::classifyGateCrop(const Frame& frame, const ImageRegion& region, const LocatorResult& located,
                               bool recover, bool cutUngated, CropStep& step, StageTimes& times) {
  const std::uint64_t t0 = now();
  step.glovePixels = p_->classify.classify(frame.image, region, recover ? p_->expectedPixels : 0,
                                           recover ? config_.minGlovePixels : 0, step.recoverySearched);
  std::uint64_t t1 = now();
  times.classify += t1 - t0;
  if (p_->gate) {
    const tracking::GateResult g = p_->gate->apply(p_->classify.editableIds(), region);
    step.gateApplied = g.applied;
    step.gateLimited = g.limited;
    step.gateCut = g.cut;
    if (g.applied && p_->detached) {  // what lies within the reach but apart from the hand
      const SilhouetteGateParams& gp = config_.silhouetteGate;
      const int attach = std::max(1, static_cast<int>(std::lround(gp.attachFraction *
                                                                  static_cast<float>(p_->gate->handSide()))));
      const ConstIdImageView fg = p_->background ? p_->background->foreground() : ConstIdImageView{};
      step.gateCut += p_->detached->apply(p_->classify.editableIds(), region, *p_->gate, attach,
                                          gp.minExplained, fg).cut;
      step.detachedMask = true;
    }
    step.glovePixels -= step.gateCut;
    const std::uint64_t t2 = now();
    times.gate += t2 - t1;
    t1 = t2;
  }
  const bool found = step.glovePixels >= config_.minGlovePixels &&
                     cropHand(region, located, cutUngated && !step.gateApplied, step.crop, step.hand,
                              step.touchCut);
  if (found) step.glovePixels -= step.touchCut;
  times.crop += now() - t1;
  return found;
}

// Region, localisation, classification and crop. A region that lost the glove is retried on
// the whole frame at once, so a fast hand costs no frame.
bool Tracker::findGlove(const Frame& frame, std::uint64_t start) {
  StageTimes& times = diagnostics_.times;
  const ImageRegion whole = ImageRegion::whole(camera_.width, camera_.height);
  ImageRegion search = config_.stages.region ? p_->region.next() : whole;
  std::uint64_t t = start;
  bool keptTrack = false;  // the periodic search's answer was set aside once (at most once)
  for (;;) {
    diagnostics_.fullFrame = search == whole;
    ImageRegion region = search;
    if (p_->locate) {
      const ImageRegion located = locateHand(frame, search);
      if (!keptTrack && keepTrack()) {
        keptTrack = true;
        search = p_->region.aroundLast();
        continue;
      }
      if (!located.empty()) region = located;  // nothing colourful: classify the search region
    }
    const std::uint64_t t1 = now();
    times.locate += t1 - t;
    diagnostics_.region = region;
    // A touching object is cut by the lookup only where no prediction cut (touch_cut.h).
    CropStep step;
    const bool found = classifyGateCrop(frame, region, diagnostics_.located, true,
                                        diagnostics_.fullFrame, step, times);
    t = now();
    diagnostics_.glovePixels = step.glovePixels;
    diagnostics_.recoverySearched = step.recoverySearched;
    diagnostics_.gateApplied = step.gateApplied;
    diagnostics_.gateLimited = step.gateLimited;
    diagnostics_.gateCut = step.gateCut;
    if (found) {
      diagnostics_.crop = step.crop;
      diagnostics_.hand = step.hand;
      diagnostics_.touchCut = step.touchCut;
      useRefineMask(step.detachedMask);
      return true;  // the background learns at the end of track(), if the frame is kept
    }
    if (diagnostics_.fullFrame) {
      learnBackground(frame, {});
      return false;
    }
    search = whole;
  }
}

// §5.3.3 re-classifies the hand box from the frame: on a gated frame it is kept off what the
// gate and the detached cut cleared (detached_cut.h), else off the static camera's background.
void Tracker::useRefineMask(bool gated) {
  if (!p_->refine) return;
  if (gated) p_->refine->useForeground(p_->detached->allowed());
  else p_->refine->useForeground(p_->background ? p_->background->foreground() : ConstIdImageView{});
}

// A static camera's model learns the frame outside the hand's box (background_stage.h).
void Tracker::learnBackground(const Frame& frame, const ImageRegion& hand) {
  if (!p_->background) return;
  const std::uint64_t t = now();
  p_->background->learn(frame.image, hand);
  diagnostics_.times.background += now() - t;
}

// A periodic whole-frame search found the most colourful window away from a hand that is
// tracked well: keep the track (TrackerConfig::keepTrackConfidence).
bool Tracker::keepTrack() const {
  const LocatorResult& l = diagnostics_.located;
  if (!p_->region.periodic() || !diagnostics_.fullFrame || !l.found) return false;
  if (lastConfidence_ < config_.keepTrackConfidence) return false;
  const ImageRegion tracked = p_->region.aroundLast();
  return !tracked.contains(static_cast<int>(l.centreX), static_cast<int>(l.centreY));
}

// §5.3.3-§5.3.4 step 4 for one prior h: rasterize it, re-classify with it, IK from it.
Tracker::Fit Tracker::fitPrior(const Frame& frame, const HandPose& h, int rounds, std::uint64_t& t) {
  StageTimes& times = diagnostics_.times;
  const ImageRegion& region = diagnostics_.refined;
  Fit fit;
  fit.pose = h;
  const int rendered = p_->render->render(h, region);
  const std::uint64_t t1 = now();
  times.predict += t1 - t;
  t = t1;
  // When h renders nothing in the region the refine stage does not run, and its buffer still
  // holds an earlier region.
  fit.refined = rendered > 0;
  if (!fit.refined) return fit;
  p_->refine->refine(frame.image, region, p_->classify.whiteBalanceQ12(), p_->render->patchIds(),
                     2.0f * diagnostics_.crop.halfSize);
  const std::uint64_t t2 = now();
  times.refine += t2 - t1;
  fit.open = true;
  continueFit(fit, h, rounds, true);
  t = now();
  times.ik += t - t2;
  return fit;
}

// The rounds of §5.3.4 step 4 after the first: the correspondences of a solve pair each
// observed centroid with the rendering it started from; rendered at the answer they pair
// better, and a solve from there (same prior, same observed patches) corrects what the last
// one left.
void Tracker::continueFit(Fit& fit, const HandPose& h, int rounds, bool rendered) {
  const ImageRegion& region = diagnostics_.refined;
  for (; fit.open && fit.rounds < rounds; rendered = false) {
    if (!rendered && p_->render->render(fit.pose, region) == 0) break;
    const IkResult& ik = p_->ik->solve(p_->render->predicted(), p_->refine->patches(), region, h,
                                       fit.rounds == 0 ? std::nullopt : std::optional<HandPose>(fit.pose));
    // The first round's result is the diagnostics' even when it failed; a later failure keeps
    // the last good round's.
    if (fit.rounds == 0 || ik.status == IkStatus::kOk) fit.ik = ik, fit.constraints = p_->ik->constraints();
    fit.open = ik.status == IkStatus::kOk;
    if (!fit.open) break;
    fit.pose = ik.pose;
    ++fit.rounds;
  }
}

// §5.3.3-§5.3.5 after the lookup, as Figure 5-6 draws them: the prior rasterized, the colours
// re-classified with it, the IK (tracker_hypotheses.cpp: from more than one prior with
// TrackerConfig::hypotheses), and from the final pose W for the next frame and the gate's
// prediction. Returns the final pose.
HandPose Tracker::refine(const Frame& frame, const HandPose& lookedUp) {
  StageTimes& times = diagnostics_.times;
  // Only the hand's box: a glove-coloured object elsewhere in the classified region would
  // otherwise be labelled with the nearest patch of its colour and pull the IK's centroids.
  diagnostics_.refined = tracking::handRegion(diagnostics_.hand, diagnostics_.region);
  const ImageRegion& region = diagnostics_.refined;
  std::uint64_t t = now();
  // The rotation that explains the classified colours best becomes the IK's prior, or, with
  // hypotheses.rotationSearch, one hypothesis beside the lookup's.
  const HandPose& searched = p_->rotation ? p_->rotation->search(lookedUp, p_->ik->previous(),
                                                                 p_->classify.ids(), region)
                                          : lookedUp;
  const HandPose& prior = p_->hypotheses && config_.hypotheses.rotationSearch ? lookedUp : searched;
  diagnostics_.hypothesis = 0;
  diagnostics_.hypothesesFitted = 0;
  p_->answerKept = false;
  HandPose q = prior;
  bool refined = false, answerRendered = false;
  int rendered = 0;
  if (p_->ik) {
    Fit answer = fitPrior(frame, prior, config_.ikRounds, t);
    if (p_->hypotheses) chooseHypothesis(frame, prior, searched, answer, answerRendered, rendered, t);
    q = answer.pose;
    refined = answer.refined;
    if (refined) {
      diagnostics_.ik = answer.ik;
      diagnostics_.constraints = answer.constraints;
      p_->ik->remember(q);
    }
  }
  // q's patch ids serve both §5.3.5 (W from them) and the gate (the next frame's prediction).
  if (config_.stages.whiteBalance || p_->gate) {
    if (!answerRendered) rendered = p_->render->render(q, region, tracking::RenderMaps::kPatchIds);
    if (config_.stages.whiteBalance) {
      p_->expectedPixels = rendered;
      const ConstIdImageView colours = !refined ? ConstIdImageView{}
                                       : p_->answerKept ? p_->hypotheses->keptColours()
                                                        : p_->refine->regionColours();
      p_->classify.updateWhiteBalance(frame.image, region, p_->render->patchIds(), colours);
    }
    const std::uint64_t t1 = now();
    times.whiteBalance = t1 - t;
    if (p_->gate) {
      const ImageRegion& hand = diagnostics_.hand;
      p_->gate->predict(p_->render->patchIds(), region, std::max(hand.width(), hand.height()));
      times.gate += now() - t1;
    }
  }
  return q;
}

TrackedPose Tracker::track(const Frame& frame) {
  const std::uint64_t t0 = now();
  diagnostics_.status = TrackStatus::kOk;
  diagnostics_.cropFound = false;
  diagnostics_.neighbourCount = 0;
  diagnostics_.glovePixels = 0;
  diagnostics_.gateCut = 0;
  diagnostics_.gateApplied = false;
  diagnostics_.gateLimited = false;
  diagnostics_.releaseTried = false;
  diagnostics_.gateReleased = false;
  diagnostics_.touchCut = 0;
  diagnostics_.located = {};
  diagnostics_.locatorMode = 0;
  diagnostics_.refined = {};
  diagnostics_.hand = {};
  diagnostics_.constraints.count = 0;
  diagnostics_.ik = {};
  diagnostics_.recoverySearched = false;
  StageTimes& times = diagnostics_.times;
  times = {};
  if (frame.image.width != camera_.width || frame.image.height != camera_.height)
    return notFound(frame, TrackStatus::kFrameSize);

  if (releaseTrial_) tryRelease(frame);
  diagnostics_.cropFound = findGlove(frame, t0);
  if (!diagnostics_.cropFound) return notFound(frame, TrackStatus::kNoGlove);
  const Crop& crop = diagnostics_.crop;
  const std::uint64_t t2 = now();

  normaliseToTiny(p_->classify.ids(), crop, diagnostics_.query);
  const std::uint64_t t3 = now();
  times.normalise = t3 - t2;

  const std::size_t k = p_->search(
      diagnostics_.query,
      std::span<Neighbour>(diagnostics_.neighbours.data(), static_cast<std::size_t>(config_.neighbours)));
  diagnostics_.neighbourCount = static_cast<int>(k);
  const std::uint64_t t4 = now();
  times.lookup = t4 - t3;
  if (k == 0) return notFound(frame, TrackStatus::kNoGlove);

  const std::size_t blended = config_.stages.blend ? k : 1;
  const std::span<const Neighbour> used(diagnostics_.neighbours.data(), blended);
  const BlendedEstimate estimate =
      p_->blend.blend(database_, used, crop, camera_, p_->ik ? p_->ik->previous() : std::nullopt);
  diagnostics_.prior = model_.clampToLimits(
      tracking::placeInCamera(estimate, crop, camera_, database_.metadata().referenceDepthMm,
                              model_.handLengthMm() / database_.metadata().handLengthMm));
  if (p_->ik) p_->ik->setPriorSpread(database_, used, p_->blend.weights(), estimate.pose, diagnostics_.prior);
  if (p_->rotation)
    p_->rotation->setNeighbours(database_, std::span<const Neighbour>(diagnostics_.neighbours.data(), k),
                                estimate.pose, diagnostics_.prior);
  times.blend = now() - t4;

  TrackedPose out;
  out.frame = frame.sequence;
  out.timestampNs = frame.timestampNs;
  out.hand = model_.side();
  out.found = true;
  out.pose = refine(frame, diagnostics_.prior);
  model_.forwardKinematics(out.pose, out.joints3);
  for (int j = 0; j < kJointCount; ++j)
    out.joints2[static_cast<std::size_t>(j)] =
        camera_.project(out.joints3[static_cast<std::size_t>(j)].cast<double>()).cast<float>();
  out.box = {crop.centreX - crop.halfSize, crop.centreY - crop.halfSize, 2.0f * crop.halfSize,
             2.0f * crop.halfSize};
  out.confidence = confidenceOf(diagnostics_.neighbours[0].distance);
  p_->region.found(crop);
  lastConfidence_ = out.confidence;
  weakFrames_ = out.confidence < config_.lostConfidence ? weakFrames_ + 1 : 0;
  const bool dropped = weakFrames_ >= config_.lostAfterFrames;
  if (dropped) {  // a lock on something that is not a hand
    p_->region.lost();
    if (p_->ik) p_->ik->forget();
    if (p_->gate) p_->gate->forget();
    weakFrames_ = 0;
  }
  releaseGateIfWrong(out.confidence);
  // A static camera learns outside the hand's box only on frames the track keeps: a frame that
  // ends in a loss, or a gated frame poor enough to count toward a release, may have its box on
  // an object and the hand outside it (background_stage.h).
  const bool weakGated = diagnostics_.gateApplied && out.confidence < config_.gateReleaseConfidence;
  if (!dropped && !weakGated) learnBackground(frame, diagnostics_.hand);
  times.total = now() - t0;
  return out;
}

}  // namespace chromocap
