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

GloveBox unite(const GloveBox& a, const GloveBox& b) {
  if (!present(a)) return b;
  if (!present(b)) return a;
  const float x0 = std::min(a.x, b.x), y0 = std::min(a.y, b.y);
  return {x0, y0, std::max(a.x + a.width, b.x + b.width) - x0, std::max(a.y + a.height, b.y + b.height) - y0};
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
  if (overlapSlackPx < 0 || overlapSlackPx > 32)
    return Status::error("MultiHandConfig.overlapSlackPx must be 0..32 (got " + std::to_string(overlapSlackPx) + ")");
  if (lostHoldFrames < 0 || lostHoldFrames > 300)
    return Status::error("MultiHandConfig.lostHoldFrames must be 0..300 (got " + std::to_string(lostHoldFrames) + ")");
  if (!(occludedConfidence >= 0.0f && occludedConfidence <= 1.0f))
    return Status::error("MultiHandConfig.occludedConfidence must be in [0, 1] (got " + std::to_string(occludedConfidence) + ")");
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
      t->ownNear_ = Image<std::uint8_t>(camera.width, camera.height);
      t->otherNear_ = Image<std::uint8_t>(camera.width, camera.height);
      t->dilateRows_ = Image<std::uint8_t>(camera.width, camera.height);
    }
  }
  return t;
}

MultiHandTracker::~MultiHandTracker() = default;

GloveBox MultiHandTracker::predictedBox(int hand) const {
  const auto k = static_cast<std::size_t>(hand);
  GloveBox b = last_[k];
  if (present(b) && present(prev_[k])) {
    b.x += b.x - prev_[k].x;
    b.y += b.y - prev_[k].y;
  }
  return b;
}

HandPose MultiHandTracker::predictedPose(int hand) const {
  const auto k = static_cast<std::size_t>(hand);
  HandPose q = lastPose_[k];
  if (present(last_[k]) && present(prev_[k]))
    q.head<3>() += lastPose_[k].head<3>() - prevPose_[k].head<3>();
  return q;
}

void MultiHandTracker::reset() {
  for (int h = 0; h < count_; ++h) trackers_[static_cast<std::size_t>(h)]->reset();
  last_.fill(GloveBox{});
  prev_.fill(GloveBox{});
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
    GloveBox box = done[k] ? current[k].box : unite(last_[k], predictedBox(g));
    HandPose pose = done[k] ? current[k].pose : predictedPose(g);
    if (!present(box) && held_[k] > 0) box = heldBox_[k], pose = heldPose_[k];
    if (!present(box)) continue;
    const auto i = static_cast<std::size_t>(hidden++);
    hide[i] = grownRegion(box, config_.hideMarginPx, w, hgt);
    hideHand[i] = g;
    hidePose[i] = pose;
  }
  if (hidden == 0) return frame;
  const ImageRegion keep =
      present(own) ? grownRegion(unite(own, predictedBox(hand)), config_.hideMarginPx, w, hgt) : ImageRegion{};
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

namespace {

// Marks in `out` (inside `r`) the pixels within `radius` (Chebyshev) of a rendered glove pixel
// (depth > 0 in `depth`, read inside `r` only): two separable running-window passes.
void dilateSilhouette(ImageView<const float> depth, const ImageRegion& r, int radius, Image<std::uint8_t>& rows,
                      Image<std::uint8_t>& out) {
  for (int y = r.y0; y < r.y1; ++y) {
    int count = 0;  // rendered pixels in [x - radius, x + radius] of this row
    for (int x = r.x0; x < std::min(r.x1, r.x0 + radius); ++x) count += depth.at(x, y) > 0.0f;
    for (int x = r.x0; x < r.x1; ++x) {
      if (x + radius < r.x1) count += depth.at(x + radius, y) > 0.0f;
      if (x - radius - 1 >= r.x0) count -= depth.at(x - radius - 1, y) > 0.0f;
      rows.at(x, y) = count > 0;
    }
  }
  for (int x = r.x0; x < r.x1; ++x) {
    int count = 0;
    for (int y = r.y0; y < std::min(r.y1, r.y0 + radius); ++y) count += rows.at(x, y);
    for (int y = r.y0; y < r.y1; ++y) {
      if (y + radius < r.y1) count += rows.at(x, y + radius);
      if (y - radius - 1 >= r.y0) count -= rows.at(x, y - radius - 1);
      out.at(x, y) = count > 0;
    }
  }
}

}  // namespace

// Inside the overlap of the two boxes only this hand's glove stays visible, as far as the two
// pose renders say where each glove is: a pixel is kept where this hand's predicted pose renders
// within overlapSlackPx of it, unless the other hand renders within that slack too and this
// hand's render is not the nearer one there. Pose errors of up to the slack are thereby given
// to the other hand: its glove's rim is hidden even where its pose falls a little short.
void MultiHandTracker::hideOtherInOverlap(RgbImage& out, int hand, int other, const HandPose& otherPose,
                                          const ImageRegion& overlap) {
  const int slack = config_.overlapSlackPx;
  const CameraIntrinsics& cam = trackers_[static_cast<std::size_t>(hand)]->camera();
  const ImageRegion wide =
      ImageRegion{overlap.x0 - slack, overlap.y0 - slack, overlap.x1 + slack, overlap.y1 + slack}.clippedTo(cam.width,
                                                                                                          cam.height);
  tracking::PoseRender& mine = *renders_[static_cast<std::size_t>(hand)];
  tracking::PoseRender& theirs = *renders_[static_cast<std::size_t>(other)];
  if (theirs.render(otherPose, wide) == 0) return;
  mine.render(predictedPose(hand), wide);
  const ImageView<const float> near = mine.predicted().depth;
  const ImageView<const float> far = theirs.predicted().depth;
  dilateSilhouette(near, wide, slack, dilateRows_, ownNear_);
  dilateSilhouette(far, wide, slack, dilateRows_, otherNear_);
  for (int y = overlap.y0; y < overlap.y1; ++y)
    for (int x = overlap.x0; x < overlap.x1; ++x) {
      const float own = near.at(x, y), d = far.at(x, y);
      const bool mineInFront = own > 0.0f && (d <= 0.0f || own <= d);
      const bool keep = otherNear_.at(x, y) ? mineInFront : ownNear_.at(x, y) != 0;
      if (!keep) std::memset(out.pixel(x, y), kHiddenGrey, 3);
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
      // Held from the next frame on, two frames after its last box: moved on by its last
      // image and wrist velocity (constant velocity, the temporal state it had).
      held_[k] = config_.lostHoldFrames;
      heldStep_[k] = Vec3f::Zero();
      heldBoxStep_[k] = Vec2f::Zero();
      if (present(prev_[k])) {
        heldStep_[k] = lastPose_[k].head<3>() - prevPose_[k].head<3>();
        heldBoxStep_[k] = Vec2f(last_[k].x - prev_[k].x, last_[k].y - prev_[k].y);
      }
      heldBox_[k] = last_[k], heldPose_[k] = lastPose_[k];
      advanceHeld(h, 2);
    } else if (held_[k] > 0) {
      --held_[k];
      advanceHeld(h, 1);
    }
  }
}

void MultiHandTracker::advanceHeld(int hand, int frames) {
  const auto k = static_cast<std::size_t>(hand);
  const float n = static_cast<float>(frames);
  heldBox_[k].x += n * heldBoxStep_[k].x();
  heldBox_[k].y += n * heldBoxStep_[k].y();
  heldPose_[k].head<3>() += n * heldStep_[k];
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

// Two ways a tracker locks onto what is not its glove while the hands overlap, both answered by
// reporting the hand not found (holdLostHands then keeps it hidden at its moving last pose):
//   - the hand behind the other (the farther wrist), their boxes touching, with a confidence
//     below occludedConfidence: its glove is mostly hidden, and what its tracker holds is a
//     sliver of it or the front glove's rim;
//   - a hand found again after a loss with a confidence below occludedConfidence: the front
//     glove's rim or a sliver of its own; it is reset as well (a white balance adapted on such
//     a lock keeps every later frame of its own glove unmatched).
void MultiHandTracker::dropUnsure(std::span<TrackedPose> out, const Frame& frame) {
  if (count_ < 2) return;
  for (int h = 0; h < 2; ++h) {
    const auto k = static_cast<std::size_t>(h);
    const auto o = static_cast<std::size_t>(1 - h);
    if (!out[k].found || !(out[k].confidence < config_.occludedConfidence)) continue;
    const bool regained = !present(last_[k]);
    const bool behind = out[o].found && out[k].pose[dof::kTz] > out[o].pose[dof::kTz] &&
                        boxesTouch(out[k].box, out[o].box, static_cast<float>(config_.hideMarginPx));
    if (!regained && !behind) continue;
    if (regained) trackers_[k]->reset();
    TrackedPose none;
    none.frame = frame.sequence;
    none.timestampNs = frame.timestampNs;
    none.hand = out[k].hand;
    out[k] = none;
  }
}

void MultiHandTracker::track(const Frame& frame, std::span<TrackedPose> out) {
  assert(out.size() == static_cast<std::size_t>(count_));
  std::array<bool, kMaxHands> done{};
  const int swapsBefore = swaps_;
  // The nearer hand first (its last wrist depth): it is the one in front where they overlap, so
  // the hand behind is then hidden from it at this frame's pose of the front hand.
  std::array<int, kMaxHands> order{0, 1};
  if (count_ == 2 && present(last_[0]) && present(last_[1]) && lastPose_[1][dof::kTz] < lastPose_[0][dof::kTz])
    order = {1, 0};
  for (int pass = 0; pass < 2; ++pass) {
    for (int i = 0; i < count_; ++i) {
      const int h = order[static_cast<std::size_t>(i)];
      const auto k = static_cast<std::size_t>(h);
      if (present(last_[k]) != (pass == 0)) continue;
      const Frame seen = hiddenFrame(frame, h, out, done);
      out[k] = trackers_[k]->track(seen);
      done[k] = true;
    }
  }
  resolveDuplicates(out, frame);
  dropUnsure(out, frame);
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
    // After a swap the last box is the other glove's: no velocity from it.
    prev_[static_cast<std::size_t>(h)] = swaps_ != swapsBefore ? GloveBox{} : last_[static_cast<std::size_t>(h)];
    prevPose_[static_cast<std::size_t>(h)] = lastPose_[static_cast<std::size_t>(h)];
    last_[static_cast<std::size_t>(h)] = out[static_cast<std::size_t>(h)].box;
    lastPose_[static_cast<std::size_t>(h)] = out[static_cast<std::size_t>(h)].pose;
  }
  ++frames_;
}

}  // namespace chromocap
