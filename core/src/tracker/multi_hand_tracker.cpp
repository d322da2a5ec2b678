#include "chromocap/multi_hand_tracker.h"

#include "tracker/pose_render.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>
#include <string>

namespace chromocap {
namespace {

constexpr std::uint8_t kHiddenGrey = 128;  // unsaturated: no glove colour classifies it (§5.3.1)

bool present(const GloveBox& b) { return b.width > 0.0f && b.height > 0.0f; }

ImageRegion grownRegion(const GloveBox& b, int margin, int width, int height) {
  return ImageRegion{static_cast<int>(std::floor(b.x)) - margin, static_cast<int>(std::floor(b.y)) - margin,
                     static_cast<int>(std::ceil(b.x + b.width)) + margin,
                     static_cast<int>(std::ceil(b.y + b.height)) + margin}
      .clippedTo(width, height);
}

float intersectionOverUnion(const GloveBox& a, const GloveBox& b) {
  const float w = std::min(a.x + a.width, b.x + b.width) - std::max(a.x, b.x);
  const float h = std::min(a.y + a.height, b.y + b.height) - std::max(a.y, b.y);
  if (w <= 0.0f || h <= 0.0f) return 0.0f;
  const float inter = w * h;
  return inter / (a.width * a.height + b.width * b.height - inter);
}

ImageRegion intersection(const ImageRegion& a, const ImageRegion& b) {
  return {std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1), std::min(a.y1, b.y1)};
}

bool boxesTouch(const GloveBox& a, const GloveBox& b, float margin) {
  return a.x - margin < b.x + b.width + margin && b.x - margin < a.x + a.width + margin &&
         a.y - margin < b.y + b.height + margin && b.y - margin < a.y + a.height + margin;
}

}  // namespace

Status MultiHandConfig::validate() const {
  if (hideMarginPx < 0 || hideMarginPx > 64)
    return Status::error("MultiHandConfig.hideMarginPx must be 0..64 (got " + std::to_string(hideMarginPx) + ")");
  if (!(duplicateOverlap > 0.0f && duplicateOverlap <= 1.0f))
    return Status::error("MultiHandConfig.duplicateOverlap must be in (0, 1] (got " + std::to_string(duplicateOverlap) + ")");
  if (lostHoldFrames < 0 || lostHoldFrames > 300)
    return Status::error("MultiHandConfig.lostHoldFrames must be 0..300 (got " + std::to_string(lostHoldFrames) + ")");
  if (challengeInterval < 0)
    return Status::error("MultiHandConfig.challengeInterval must be >= 0 (got " + std::to_string(challengeInterval) + ")");
  if (!(confidenceTie >= 0.0f && confidenceTie < 1.0f))
    return Status::error("MultiHandConfig.confidenceTie must be in [0, 1) (got " + std::to_string(confidenceTie) + ")");
  return Status::ok();
}

Result<std::unique_ptr<MultiHandTracker>> MultiHandTracker::create(const TrackerConfig& tracker,
                                                                   const MultiHandConfig& config,
                                                                   std::span<const HandSetup> hands,
                                                                   const ColourModel& colours,
                                                                   const CameraIntrinsics& camera,
                                                                   const Clock* clock) {
  if (hands.empty() || hands.size() > static_cast<std::size_t>(kMaxHands))
    return Status::error("MultiHandTracker: 1.." + std::to_string(kMaxHands) + " hands (got " +
                         std::to_string(hands.size()) + ")");
  if (Status s = config.validate(); !s) return s;
  auto t = std::unique_ptr<MultiHandTracker>(new MultiHandTracker());
  t->config_ = config;
  t->count_ = static_cast<int>(hands.size());
  for (std::size_t h = 0; h < hands.size(); ++h) {
    const HandSetup& s = hands[h];
    const std::string name = "hand " + std::to_string(h);
    if (!s.database || !s.model || !s.garment) return Status::error(name + ": database, model and garment are required");
    const HandSide side = s.model->side();
    if (s.database->metadata().handSide != side)
      return Status::error(name + ": the database was rendered for the " +
                           toString(s.database->metadata().handSide) + " hand, the model is the " +
                           toString(side) + " hand");
    for (std::size_t g = 0; g < h; ++g)
      if (hands[g].model->side() == side)
        return Status::error(name + ": hands " + std::to_string(g) + " and " + std::to_string(h) + " are both " +
                             toString(side) + " hands");
    // With two hands the silhouette gate is off: when the hands cross, a hand's predicted
    // silhouette lies on the other glove, and the gate then holds the track there (measured:
    // the right hand of the 4k crossing went 27.5 -> 131 mm with it, never recovering). The
    // overlap between the two is handled by hiding the other glove's rendered pixels instead.
    TrackerConfig handConfig = tracker;
    if (hands.size() > 1) handConfig.stages.silhouetteGate = false;
    Result<std::unique_ptr<Tracker>> one = Tracker::create(handConfig, *s.database, *s.model, colours, *s.garment, camera, clock);
    if (!one) return Status::error(name + " (" + toString(side) + "): " + one.message());
    t->trackers_[h] = std::move(one.value());
    if (hands.size() > 1) {
      TrackerConfig probeConfig = tracker;
      probeConfig.stages.whiteBalance = false;
      Result<std::unique_ptr<Tracker>> probe = Tracker::create(probeConfig, *s.database, *s.model, colours, *s.garment, camera);
      if (!probe) return Status::error(name + " (" + toString(side) + "), identity probe: " + probe.message());
      t->probes_[h] = std::move(probe.value());
      t->scratch_[h] = RgbImage(camera.width, camera.height);
      t->renders_[h] = std::make_unique<tracking::PoseRender>(*s.model, camera);
    }
  }
  return t;
}

MultiHandTracker::~MultiHandTracker() = default;

void MultiHandTracker::reset() {
  for (int h = 0; h < count_; ++h) trackers_[static_cast<std::size_t>(h)]->reset();
  last_.fill(GloveBox{});
  held_.fill(0);
  yielded_.fill(false);
  ambiguous_ = true;
  frames_ = 0;
}

Frame MultiHandTracker::isolatedFrame(const Frame& frame, int hand, const GloveBox& keep) {
  const CameraIntrinsics& cam = trackers_[static_cast<std::size_t>(hand)]->camera();
  const int w = cam.width, hgt = cam.height;
  RgbImage& out = scratch_[static_cast<std::size_t>(hand)];
  std::memset(out.data(), kHiddenGrey, static_cast<std::size_t>(3 * w * hgt));
  const ImageRegion r = grownRegion(keep, config_.hideMarginPx, w, hgt);
  for (int y = r.y0; y < r.y1; ++y)
    std::memcpy(out.pixel(r.x0, y), frame.image.pixel(r.x0, y), static_cast<std::size_t>(3 * r.width()));
  return Frame{out.view(), frame.sequence, frame.timestampNs};
}

// The identity check of the header (step 3), on the probes: trackers of the same databases
// without white balance adaptation, so a probe of the wrong glove changes nothing the real
// trackers keep.
void MultiHandTracker::checkIdentity(const Frame& frame, std::span<TrackedPose> out) {
  ++checks_;
  const std::array<GloveBox, 2> box{out[0].box, out[1].box};
  std::array<std::array<float, 2>, 2> c{};  // c[hand][box]
  for (int h = 0; h < 2; ++h)
    for (int b = 0; b < 2; ++b) {
      Tracker& probe = *probes_[static_cast<std::size_t>(h)];
      probe.forgetTrack();
      const TrackedPose p = probe.track(isolatedFrame(frame, h, box[static_cast<std::size_t>(b)]));
      c[static_cast<std::size_t>(h)][static_cast<std::size_t>(b)] = p.found ? p.confidence : 0.0f;
    }
  if (!(c[0][1] + c[1][0] > c[0][0] + c[1][1] + config_.confidenceTie)) return;  // a tie keeps them
  ++swaps_;
  for (int h = 0; h < 2; ++h) {
    const auto k = static_cast<std::size_t>(h);
    trackers_[k]->reset();
    out[k] = trackers_[k]->track(isolatedFrame(frame, h, box[1 - k]));
  }
}

void MultiHandTracker::setWhiteBalance(const Mat3f& w) {
  for (int h = 0; h < count_; ++h) {
    trackers_[static_cast<std::size_t>(h)]->setWhiteBalance(w);
    if (probes_[static_cast<std::size_t>(h)]) probes_[static_cast<std::size_t>(h)]->setWhiteBalance(w);
  }
}

Frame MultiHandTracker::hiddenFrame(const Frame& frame, int hand, std::span<const TrackedPose> current,
                                    std::span<const bool> done) {
  const CameraIntrinsics& cam = trackers_[static_cast<std::size_t>(hand)]->camera();
  const int w = cam.width, hgt = cam.height;
  if (count_ < 2 || frame.image.width != w || frame.image.height != hgt) return frame;
  const GloveBox own = last_[static_cast<std::size_t>(hand)];
  if (!present(own) && config_.challengeInterval > 0 &&
      frames_ % static_cast<std::uint64_t>(config_.challengeInterval) == 0)
    return frame;  // the challenge: a lost hand sees every glove
  std::array<ImageRegion, kMaxHands> hide{};
  std::array<int, kMaxHands> hideHand{};
  std::array<HandPose, kMaxHands> hidePose{};
  int hidden = 0;
  for (int g = 0; g < count_; ++g) {
    if (g == hand) continue;
    const auto k = static_cast<std::size_t>(g);
    GloveBox box = done[k] ? current[k].box : last_[k];
    HandPose pose = done[k] ? current[k].pose : lastPose_[k];
    if (!present(box) && held_[k] > 0) box = heldBox_[k], pose = heldPose_[k];
    if (!present(box)) continue;
    const auto i = static_cast<std::size_t>(hidden++);
    hide[i] = grownRegion(box, config_.hideMarginPx, w, hgt);
    hideHand[i] = g;
    hidePose[i] = pose;
  }
  if (hidden == 0) return frame;
  const ImageRegion keep = present(own) ? grownRegion(own, config_.hideMarginPx, w, hgt) : ImageRegion{};
  RgbImage& out = scratch_[static_cast<std::size_t>(hand)];
  for (int y = 0; y < hgt; ++y) std::memcpy(out.pixel(0, y), frame.image.row(y), static_cast<std::size_t>(3 * w));
  for (int i = 0; i < hidden; ++i) {
    const ImageRegion& r = hide[static_cast<std::size_t>(i)];
    for (int y = r.y0; y < r.y1; ++y)
      for (int x = r.x0; x < r.x1; ++x)
        if (!keep.contains(x, y)) std::memset(out.pixel(x, y), kHiddenGrey, 3);
    const ImageRegion overlap = intersection(r, keep);
    if (!overlap.empty())
      hideOtherInOverlap(out, hand, hideHand[static_cast<std::size_t>(i)], hidePose[static_cast<std::size_t>(i)], overlap);
  }
  return Frame{out.view(), frame.sequence, frame.timestampNs};
}

// Inside the overlap of the two boxes: the other hand's pose-rendered pixels are hidden where it
// is nearer the camera than this hand's last pose, or where this pose does not reach.
void MultiHandTracker::hideOtherInOverlap(RgbImage& out, int hand, int other, const HandPose& otherPose,
                                          const ImageRegion& overlap) {
  tracking::PoseRender& mine = *renders_[static_cast<std::size_t>(hand)];
  tracking::PoseRender& theirs = *renders_[static_cast<std::size_t>(other)];
  if (theirs.render(otherPose, overlap) == 0) return;
  mine.render(lastPose_[static_cast<std::size_t>(hand)], overlap);
  const ImageView<const float> near = mine.predicted().depth;
  const ImageView<const float> far = theirs.predicted().depth;
  for (int y = overlap.y0; y < overlap.y1; ++y)
    for (int x = overlap.x0; x < overlap.x1; ++x) {
      const float d = far.at(x, y);
      if (d <= 0.0f) continue;
      const float own = near.at(x, y);
      if (own <= 0.0f || d < own) std::memset(out.pixel(x, y), kHiddenGrey, 3);
    }
}

// A hand lost while its box touched the other's is held as hidden at its last box and pose (not
// one that yielded a duplicate: its last box was the other's glove).
void MultiHandTracker::holdLostHands(std::span<const TrackedPose> out) {
  for (int h = 0; h < count_; ++h) {
    const auto k = static_cast<std::size_t>(h);
    const auto o = static_cast<std::size_t>(1 - h);
    if (out[k].found) {
      held_[k] = 0;
    } else if (present(last_[k]) && !yielded_[k] && out[o].found &&
               boxesTouch(last_[k], out[o].box, static_cast<float>(config_.hideMarginPx))) {
      held_[k] = config_.lostHoldFrames, heldBox_[k] = last_[k], heldPose_[k] = lastPose_[k];
    } else if (held_[k] > 0) {
      --held_[k];
    }
  }
}

void MultiHandTracker::resolveDuplicates(std::span<TrackedPose> out, const Frame& frame) {
  yielded_.fill(false);
  if (count_ < 2 || !out[0].found || !out[1].found) return;
  if (intersectionOverUnion(out[0].box, out[1].box) <= config_.duplicateOverlap) return;
  int loser = 1;
  if (std::abs(out[0].confidence - out[1].confidence) > config_.confidenceTie) {
    loser = out[0].confidence < out[1].confidence ? 0 : 1;
  } else if (present(last_[0]) != present(last_[1])) {
    loser = present(last_[0]) ? 1 : 0;  // the hand that was tracking keeps the glove
  }
  const auto k = static_cast<std::size_t>(loser);
  yielded_[k] = true;
  trackers_[k]->reset();  // also the white balance it may have adapted on the other glove
  TrackedPose none;
  none.frame = frame.sequence;
  none.timestampNs = frame.timestampNs;
  none.hand = out[k].hand;
  out[k] = none;
}

void MultiHandTracker::track(const Frame& frame, std::span<TrackedPose> out) {
  assert(out.size() == static_cast<std::size_t>(count_));
  std::array<bool, kMaxHands> done{};
  for (int pass = 0; pass < 2; ++pass) {
    for (int h = 0; h < count_; ++h) {
      const auto k = static_cast<std::size_t>(h);
      if (present(last_[k]) != (pass == 0)) continue;
      const Frame seen = hiddenFrame(frame, h, out, done);
      out[k] = trackers_[k]->track(seen);
      done[k] = true;
    }
  }
  resolveDuplicates(out, frame);
  if (count_ == 2) {
    // A hand lost beside the other may have adapted its W on the other glove: back to set-up.
    for (int h = 0; h < 2; ++h) {
      const auto k = static_cast<std::size_t>(h);
      if (!out[k].found && present(last_[k]) && !yielded_[k]) trackers_[k]->reset();
    }
    const bool both = out[0].found && out[1].found;
    const bool apart = both && !boxesTouch(out[0].box, out[1].box, static_cast<float>(config_.hideMarginPx));
    holdLostHands(out);
    if (ambiguous_ && apart) {
      checkIdentity(frame, out);
      ambiguous_ = !(out[0].found && out[1].found);
    } else if (!apart) {
      ambiguous_ = true;
    }
  }
  for (int h = 0; h < count_; ++h) {
    last_[static_cast<std::size_t>(h)] = out[static_cast<std::size_t>(h)].box;
    lastPose_[static_cast<std::size_t>(h)] = out[static_cast<std::size_t>(h)].pose;
  }
  ++frames_;
}

}  // namespace chromocap
