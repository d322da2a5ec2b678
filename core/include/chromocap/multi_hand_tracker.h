// Two gloves in one frame (issue 11): one Tracker per hand, each with its own database (the
// left glove's or the right glove's: another colouring on the mirrored model), crop, lookup,
// IK and temporal state, composed so that each keeps its own glove.
//
// Per frame:
//   1. The hands found in the last frame are tracked first, the nearer (last wrist depth) before
//      the other, then the lost ones (in hand order). Each sees the frame with the other hands
//      hidden (painted a neutral grey): every other hand's box (this frame's if it was already
//      tracked, else the union of its last and its predicted box: the last moved on by the
//      last frame's motion), grown by hideMarginPx, except where it overlaps this hand's own
//      last and predicted box grown by the same margin. Apart, a tracker cannot see the other
//      glove at all (its periodic whole-frame search and a lost hand's search find only what
//      is left).
//      The overlap: inside it only this hand's glove stays visible as far as the two pose
//      renders (depth-tested) tell: a pixel is kept within overlapSlackPx of this hand's
//      predicted pose render (the last pose moved on by the last wrist motion), unless the
//      other hand (this frame's pose if already tracked, else its predicted one) renders
//      within that slack too and is the nearer there. So the hand in front, tracked first,
//      sees its own glove whole and the other's rim hidden; the hand behind sees the front
//      glove hidden at this frame's pose. A hand lost while its box touched the other's
//      (hidden behind it, most often) is held as the hidden hand for lostHoldFrames frames,
//      its last box and pose moving on at their last velocity, so the tracker in front does
//      not take in the other glove's visible rim.
//      The challenge: a lost hand sees the frame unhidden every challengeInterval frames, so
//      a glove the other tracker took while this hand's own was out of view comes to step 2.
//   2. Unsure locks (dropUnsure): a hand behind the other, their boxes touching, or one just
//      found again after a loss, with a confidence below occludedConfidence, is reported not
//      found (the regained one also reset): the hand behind is held hidden (step 1) until its
//      glove is seen again, rather than tracked onto the front glove.
//      Identity by colouring: two hands whose boxes overlap by more than duplicateOverlap
//      (intersection over union) have locked onto one glove. It belongs to the hand
//      whose database matches it better (the higher confidence: the best Hausdorff-like
//      distance of its tiny image against that hand's colouring, §4.1.3); a tie (within
//      confidenceTie) goes to the hand that was tracking in the last frame, then to the lower
//      hand index. The other is reported not found and reset (track and white balance), so
//      its next frame searches the whole frame with the winner hidden.
//      A hand lost while the other is tracked is reset as well (its white balance may have
//      adapted on the other glove while they overlapped).
//   3. Identity check: after an ambiguous frame (the first frames, a frame in which a hand was
//      not found, or in which the two boxes, grown by hideMarginPx, touched: touching or
//      crossing hands), the first frame that finds both hands apart asks the colouring again.
//      A probe of each hand (a second Tracker on the same database, without white balance
//      adaptation, so looking at the wrong glove changes nothing) is run on the frame with only
//      one box visible, for both boxes; the hands swap gloves when the swapped pairs'
//      confidences sum higher (by more than confidenceTie), and a tie keeps them. A swap
//      restarts both trackers on their new boxes. Four probe tracks (six with a swap), once per
//      ambiguous episode.
// track() allocates nothing: the hidden-frame scratch is sized by create().
#pragma once

#include "chromocap/tracker.h"

#include <array>
#include <memory>
#include <span>

namespace chromocap {
namespace tracking {
class PoseRender;
}

inline constexpr int kMaxHands = 2;

struct MultiHandConfig {
  int hideMarginPx = 6;            // the other hand's box is hidden grown by this
  // Inside the overlap of the two boxes a pixel stays visible within this of this hand's
  // predicted pose render and away from the other's (0..32; see step 1).
  int overlapSlackPx = 8;
  float duplicateOverlap = 0.5f;   // boxes overlapping more (intersection over union): one glove
  float confidenceTie = 0.02f;     // confidences closer than this are a tie
  // A lost hand searches the frame without the other hand hidden every challengeInterval
  // frames (0: never): if the other tracker holds this hand's glove, both claim it and the
  // colouring decides (step 2). Without it a tracker that took the wrong glove while the right
  // one was out of view would keep it.
  int challengeInterval = 5;
  // A hand lost beside the other stays hidden from it at its last pose this many frames
  // (0: not at all; 0..300).
  int lostHoldFrames = 15;
  // Below this confidence a hand behind the other (their boxes touching) or one just found
  // again after a loss is reported not found (0: never; 0..1; see step 2).
  float occludedConfidence = 0.1f;

  Status validate() const;  // names the offending field
};

// One hand to track. All three must outlive the tracker; the database must have been rendered
// with this model's side and this garment's colouring (Tracker::create checks the colouring).
struct HandSetup {
  const DatabaseView* database = nullptr;
  const HandModel* model = nullptr;
  const Garment* garment = nullptr;
};

class MultiHandTracker {
 public:
  // One to kMaxHands hands, of different sides (the side is the hand id on every output).
  static Result<std::unique_ptr<MultiHandTracker>> create(const TrackerConfig& tracker,
                                                          const MultiHandConfig& config,
                                                          std::span<const HandSetup> hands,
                                                          const ColourModel& colours,
                                                          const CameraIntrinsics& camera,
                                                          const Clock* clock = nullptr);
  ~MultiHandTracker();

  // out[h] is hand h's pose (out.size() must be handCount(); hand id = its model's side).
  // A hand not in the frame is found = false, neutral.
  void track(const Frame& frame, std::span<TrackedPose> out);
  void reset();
  void setWhiteBalance(const Mat3f& w);

  int handCount() const { return count_; }
  Tracker& tracker(int hand) { return *trackers_[static_cast<std::size_t>(hand)]; }
  const Tracker& tracker(int hand) const { return *trackers_[static_cast<std::size_t>(hand)]; }
  // Whether hand h lost a duplicate resolution in the last frame (for tests and logs).
  bool yielded(int hand) const { return yielded_[static_cast<std::size_t>(hand)]; }
  // Identity checks run and how many of them swapped the hands (since create()).
  int identityChecks() const { return checks_; }
  int identitySwaps() const { return swaps_; }

 private:
  MultiHandTracker() = default;
  Frame hiddenFrame(const Frame& frame, int hand, std::span<const TrackedPose> current,
                    std::span<const bool> done);
  void resolveDuplicates(std::span<TrackedPose> out, const Frame& frame);
  Frame isolatedFrame(const Frame& frame, int hand, const GloveBox& keep);
  void hideOtherInOverlap(RgbImage& out, int hand, int other, const HandPose& otherPose,
                          const ImageRegion& overlap);
  void holdLostHands(std::span<const TrackedPose> out);
  void advanceHeld(int hand, int frames);
  void dropUnsure(std::span<TrackedPose> out, const Frame& frame);
  void checkIdentity(const Frame& frame, std::span<TrackedPose> out);
  GloveBox predictedBox(int hand) const;
  HandPose predictedPose(int hand) const;

  MultiHandConfig config_;
  int count_ = 0;
  std::array<std::unique_ptr<Tracker>, kMaxHands> trackers_;
  std::array<std::unique_ptr<Tracker>, kMaxHands> probes_;  // identity checks (two hands only)
  std::array<GloveBox, kMaxHands> last_{};       // last frame's box, empty when not found
  std::array<HandPose, kMaxHands> lastPose_{};   // last frame's pose (camera frame), if found
  std::array<GloveBox, kMaxHands> prev_{};       // the frame before's box and pose
  std::array<HandPose, kMaxHands> prevPose_{};
  std::array<GloveBox, kMaxHands> heldBox_{};    // a hand lost beside the other: its last box
  std::array<HandPose, kMaxHands> heldPose_{};   // ... and pose
  std::array<Vec3f, kMaxHands> heldStep_{};     // ... moved on by this per frame (wrist, mm)
  std::array<Vec2f, kMaxHands> heldBoxStep_{};  // ... and this (box, pixels)
  std::array<int, kMaxHands> held_{};            // frames it stays hidden at them
  std::array<std::unique_ptr<tracking::PoseRender>, kMaxHands> renders_;  // two hands only
  std::array<bool, kMaxHands> yielded_{};
  bool ambiguous_ = true;
  std::uint64_t frames_ = 0;
  int checks_ = 0, swaps_ = 0;
  std::array<RgbImage, kMaxHands> scratch_;      // the frame with the other hands hidden
  Image<std::uint8_t> ownNear_, otherNear_, dilateRows_;  // the overlap's dilated silhouettes
};

}  // namespace chromocap
