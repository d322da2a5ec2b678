// The tracker's two ways out of a crop that holds more than the hand (issue 8, Figure 5-3):
// the touching-object cut on an ungated frame (touch_cut.h) and the release of a gate that
// holds a wrong track. Both are judged by the tracker's own measure, the §4.2 lookup distance
// of the crop: the database holds hands only, so the crop it matches better is more nearly
// the hand alone.
#include "chromocap/tiny_distance.h"
#include "chromocap/tiny_normalise.h"
#include "chromocap/tracker.h"
#include "tracker/pipeline.h"

#include <cmath>

namespace chromocap {

// The best lookup distance of `crop` over the current ids: exact when it is below `toBeat`,
// infinity otherwise (nothing matches, or nothing matches better than toBeat; a caller that
// only keeps a distance lower than toBeat decides the same either way, and the bounded search
// is several times faster on a poorly matching crop: Pipeline::nearestBelow). Writes
// diagnostics_.query and the first neighbour; track() looks up again afterwards.
float Tracker::lookUpDistance(const Crop& crop, float toBeat) {
  normaliseToTiny(p_->classify.ids(), crop, diagnostics_.query);
  // Distances are integers: d < toBeat exactly when d < ceil(toBeat).
  const std::uint32_t below = toBeat >= static_cast<float>(kNoDistanceBound)
                                  ? kNoDistanceBound
                                  : static_cast<std::uint32_t>(std::ceil(toBeat));
  const std::size_t k = p_->nearestBelow(diagnostics_.query, diagnostics_.neighbours[0], below);
  return k == 0 ? INFINITY : static_cast<float>(diagnostics_.neighbours[0].distance);
}

// The crop stage: grown from the §5.1 window (cropAround), the ids outside the hand's box
// cleared (the database's renders hold nothing but the hand, so neither may the query), and,
// when `cut`, a touching object removed (cutTouching). `removed`: its glove pixels.
bool Tracker::cropHand(const ImageRegion& region, const LocatorResult& located, bool cut, Crop& crop,
                       ImageRegion& hand, int& removed) {
  removed = 0;
  if (!cropAround(region, located, crop, hand)) return false;
  p_->classify.keepOnly(hand);
  if (cut && p_->touchCut) removed = cutTouching(region, located, crop, hand);
  return true;
}

// Greedy, at most touchCut.rounds removals: each round labels the crop's same-colour
// components, tries removing each proposed one (crop again from the same window, look up), and
// keeps the removal that lowers the lookup distance most, if by more than the margin. The
// object leaves the crop with its component; a patch of the hand leaves a hole the database
// does not hold. A fixed number of lookups: at most rounds x candidates + 1.
//
// Only a crop the database matches poorly is cut: at a confidence of keepTrackConfidence
// (0.2) or more it is a hand the tracker would keep tracking, and a removal could only trade it
// for a near-identical entry at the distance's noise level (a rendering of a database entry
// then no longer finds itself). Measured on the first frames of seeds 1, 5, 11, 23, 37 with
// `chromocap evaluate --frames 1`: the hand alone matches at confidence 0.38-0.75, the crops
// with a touching object that the cut repairs at 0.00-0.08 (docs/RESULTS.md, issue 8).
int Tracker::cutTouching(const ImageRegion& region, const LocatorResult& located, Crop& crop,
                         ImageRegion& hand) {
  tracking::TouchCut& touch = *p_->touchCut;
  const IdImageView ids = p_->classify.editableIds();
  float current = lookUpDistance(crop);
  if (!std::isfinite(current) || confidenceOf(static_cast<std::uint32_t>(current)) >= config_.keepTrackConfidence)
    return 0;
  int removed = 0;
  for (int round = 0; round < config_.touchCut.rounds; ++round) {
    const int n = touch.label(ids, hand);
    float best = (1.0f - config_.touchCut.margin) * current;
    int chosen = -1;
    Crop bestCrop;
    ImageRegion bestHand;
    for (int i = 0; i < n; ++i) {
      touch.clear(ids, i);
      Crop c;
      ImageRegion h;
      if (cropAround(region, located, c, h)) {
        p_->classify.keepOnly(h);
        const float d = lookUpDistance(c, best);
        if (d < best) {
          best = d;
          chosen = i;
          bestCrop = c;
          bestHand = h;
        }
      }
      touch.restore(ids);
    }
    if (chosen < 0) break;
    touch.clear(ids, chosen);
    p_->classify.keepOnly(bestHand);
    removed += touch.candidatePixels(chosen);
    crop = bestCrop;
    hand = bestHand;
    current = best;
  }
  return removed;
}

// The lookup distance this frame would get as a gated track: the region around the last crop,
// §5.1 in it, classified, gated by the last pose, cropped (cut when the gate stood aside).
float Tracker::trackedDistance(const Frame& frame) {
  const ImageRegion search = p_->region.aroundLast();
  LocatorResult located;
  ImageRegion region = search;
  if (p_->locate) {
    const ImageRegion r = p_->locate->locate(frame.image, search, located);
    if (!r.empty()) region = r;
  }
  CropStep step;
  StageTimes unused;  // a trial's stages are not the frame's
  if (!classifyGateCrop(frame, region, located, false, true, step, unused)) return INFINITY;
  return lookUpDistance(step.crop);
}

// The lookup distance of the whole frame searched without the gate, as after a loss: the best
// of §5.1's first modes (locatorCandidates), each with its touching objects cut; infinity
// unless it beats `toBeat` (the tracked crop's distance, all tryRelease compares it with).
float Tracker::wholeFrameDistance(const Frame& frame, float toBeat) {
  const ImageRegion whole = ImageRegion::whole(camera_.width, camera_.height);
  if (!p_->locate) return candidateDistance(frame, LocatorResult{}, whole, true, toBeat);
  const auto n = static_cast<std::size_t>(config_.locatorCandidates);
  const int found = p_->locate->locateModes(frame.image, whole, std::span(p_->modes).first(n),
                                            std::span(p_->modeRegions).first(n));
  float best = toBeat;  // only an answer below what the caller compares it with matters
  for (std::size_t m = 0; m < static_cast<std::size_t>(found); ++m)
    best = std::min(best, candidateDistance(frame, p_->modes[m], p_->modeRegions[m], true, best));
  return best < toBeat ? best : INFINITY;
}

// The gate can only be as right as the pose it was predicted from. A track held on an object
// (or a pose that took an object in) makes a prediction that explains the object, so the gate
// keeps it, the lookup keeps matching it poorly and nothing moves the track away: a region
// search around it finds it again, and a periodic whole-frame search comes too late and, at a
// confidence above keepTrackConfidence, is ignored. Poor lookups on gated frames are the sign;
// after gateReleaseFrames of them the next frame tries a release (tryRelease).
void Tracker::releaseGateIfWrong(float confidence) {
  if (!p_->gate || !p_->gate->armed() || config_.gateReleaseConfidence <= 0.0f) {
    gatedWeakFrames_ = 0;
    return;
  }
  gatedWeakFrames_ = diagnostics_.gateApplied && confidence < config_.gateReleaseConfidence ? gatedWeakFrames_ + 1 : 0;
  if (gatedWeakFrames_ < config_.gateReleaseFrames) return;
  gatedWeakFrames_ = 0;
  releaseTrial_ = true;
}

// A release that simply searched the whole frame without the gate (session 7) made tracks
// worse: a poor lookup is as often the hand with an object against it as a wrong track, and
// the ungated search then found the distractor, or the hand with the object in again, and
// re-armed the gate on that. So the frame is looked at both ways and the tracker's own
// measure decides: the gated track as it stands, and the whole frame without the gate (its
// §5.1 modes weighed by the lookup, touching objects cut). Only when the whole-frame answer's
// lookup distance is lower is the track dropped (search region, gate, IK history), so that
// findGlove() tracks this frame as after a loss; otherwise the track goes on, gated, and a
// release is not tried again before gateReleaseFrames more poor frames.
void Tracker::tryRelease(const Frame& frame) {
  releaseTrial_ = false;
  diagnostics_.releaseTried = true;
  const float tracked = trackedDistance(frame);
  const float whole = wholeFrameDistance(frame, tracked);
  if (!(whole < tracked)) return;
  p_->region.lost();
  if (p_->gate) p_->gate->forget();
  if (p_->ik) p_->ik->forget();
  diagnostics_.gateReleased = true;
}

}  // namespace chromocap
