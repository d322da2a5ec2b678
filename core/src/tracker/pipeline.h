// The tracker's stages and their scratch, created once by Tracker::create (tracker.h). One
// member per stage of Figure 5-6, in the order track() runs them; optional stages are absent
// when TrackerStages switches them off.
#pragma once

#include "chromocap/tracker.h"
#include "tracker/background_stage.h"
#include "tracker/blend_stage.h"
#include "tracker/classify_stage.h"
#include "tracker/detached_cut.h"
#include "tracker/hypothesis_stage.h"
#include "tracker/ik_stage.h"
#include "tracker/locate_stage.h"
#include "tracker/pose_render.h"
#include "tracker/refine_stage.h"
#include "tracker/rotation_search.h"
#include "tracker/search_region.h"
#include "tracker/silhouette_gate.h"
#include "tracker/touch_cut.h"

#include <array>
#include <memory>
#include <optional>

namespace chromocap {

struct Tracker::Pipeline {
  tracking::SearchRegion region;
  std::optional<tracking::LocateStage> locate;
  tracking::ClassifyStage classify;
  std::optional<tracking::SilhouetteGate> gate;  // with TrackerStages::silhouetteGate
  // Exactly one of the two lookups is set.
  std::unique_ptr<BruteForceLookup> bruteForce;
  std::unique_ptr<HammingLookup> hamming;
  tracking::BlendStage blend;  // Eq. 4.1, re-weighted by q_h (TrackerConfig::temporalBlendGain)
  // Present when any of IK, pose-assisted colour or white balance runs.
  std::optional<tracking::PoseRender> render;
  std::optional<tracking::RefineStage> refine;  // with IK
  std::optional<tracking::IkStage> ik;
  std::optional<tracking::RotationSearch> rotation;  // with IK and rotationSearch.enabled()
  std::optional<tracking::HypothesisStage> hypotheses;  // with IK and hypotheses.enabled()
  // This frame's answer was not the last fit: its refine maps are the hypothesis stage's copy.
  bool answerKept = false;
  int expectedPixels = 0;  // the last final pose's rendered area (0 after a loss)
  // A whole-frame search's §5.1 modes and their regions (Tracker::locateHand).
  std::array<LocatorResult, kMaxLocatorCandidates> modes{};
  std::array<ImageRegion, kMaxLocatorCandidates> modeRegions{};
  // With TrackerConfig::touchCut.candidates > 0: an ungated crop's touching objects (touch_cut.h).
  std::optional<tracking::TouchCut> touchCut{};
  // With TrackerConfig::staticCamera: the scene without the hand, masking locate, classify and
  // refine (attached at creation) and learning after findGlove (background_stage.h).
  std::optional<tracking::BackgroundStage> background{};
  // With the gate and silhouetteGate.attachFraction > 0: what is not connected to the prediction.
  std::optional<tracking::DetachedCut> detached{};

  std::size_t search(const TinyImage& query, std::span<Neighbour> out) {
    return hamming ? hamming->search(query, out) : bruteForce->search(query, out);
  }
  // The nearest entry if its distance is < below, else none (returns 0 or 1). The trials that
  // only ask "does this crop match better than that one" (touch cut, the §5.1 modes, the gate's
  // release) pass the distance to beat: the Hamming re-rank then abandons every candidate that
  // cannot beat it, which on a crop that matches poorly is most of them.
  std::size_t nearestBelow(const TinyImage& query, Neighbour& out, std::uint32_t below) {
    const std::span<Neighbour> one(&out, 1);
    if (hamming) return hamming->search(query, one, below);
    return bruteForce->search(query, one) == 1 && out.distance < below ? 1 : 0;
  }
};

}  // namespace chromocap
