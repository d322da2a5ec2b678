#include "chromocap/tracker.h"

#include <string>

namespace chromocap {

Status TrackerConfig::validate() const {
  if (neighbours < 1 || neighbours > static_cast<int>(kMaxNeighbours))
    return Status::error("tracker.neighbours: " + std::to_string(neighbours) + " is outside 1.." +
                         std::to_string(kMaxNeighbours));
  if (!(colourThreshold > 0.0f))
    return Status::error("tracker.colour_threshold: must be positive");
  if (minGlovePixels < crop.minPixels)
    return Status::error("tracker.min_glove_pixels: must be at least crop.min_pixels (" +
                         std::to_string(crop.minPixels) + ")");
  if (rerank < 1 || rerank > static_cast<int>(kHammingMaxK))
    return Status::error("tracker.rerank: " + std::to_string(rerank) + " is outside 1.." +
                         std::to_string(kHammingMaxK));
  if (locatorCandidates < 1 || locatorCandidates > kMaxLocatorCandidates)
    return Status::error("tracker.locator_candidates: " + std::to_string(locatorCandidates) +
                         " is outside 1.." + std::to_string(kMaxLocatorCandidates));
  if (ikRounds < 1 || ikRounds > 4)
    return Status::error("tracker.ik_rounds: " + std::to_string(ikRounds) + " is outside 1..4");
  if (Status s = silhouette.validate(); !s) return Status::error("tracker." + s.message());
  if (!(priorSpreadGain >= 0.0f && priorSpreadGain <= 100.0f))
    return Status::error("tracker.prior_spread_gain: must be 0..100");
  if (!(temporalBlendGain >= 0.0f && temporalBlendGain <= 100.0f))
    return Status::error("tracker.temporal_blend_gain: must be 0..100");
  if (!(rotationSearch.stepDeg >= 0.0f && rotationSearch.stepDeg <= 90.0f))
    return Status::error("tracker.rotation_search.step_deg: must be 0..90");
  if (rotationSearch.levels < 1 || rotationSearch.levels > 4)
    return Status::error("tracker.rotation_search.levels: " + std::to_string(rotationSearch.levels) +
                         " is outside 1..4");
  if (rotationSearch.neighbourCandidates < 0 ||
      rotationSearch.neighbourCandidates > static_cast<int>(kMaxNeighbours))
    return Status::error("tracker.rotation_search.neighbour_candidates: " +
                         std::to_string(rotationSearch.neighbourCandidates) + " is outside 0.." +
                         std::to_string(kMaxNeighbours));
  if (rotationSearch.searchBelowPatches < 0 || rotationSearch.searchBelowPatches > kPatchCount)
    return Status::error("tracker.rotation_search.search_below_patches: " +
                         std::to_string(rotationSearch.searchBelowPatches) + " is outside 0.." +
                         std::to_string(kPatchCount));
  if (rotationSearch.downscale < 1 || rotationSearch.downscale > 8)
    return Status::error("tracker.rotation_search.downscale: " +
                         std::to_string(rotationSearch.downscale) + " is outside 1..8");
  if (hypotheses.rotationSearch && !rotationSearch.enabled())
    return Status::error("tracker.hypotheses.rotation_search: needs the rotation search on "
                         "(tracker.rotation_search.step_deg or neighbour_candidates)");
  if (!(hypotheses.clusterDeg > 0.0f && hypotheses.clusterDeg <= 180.0f))
    return Status::error("tracker.hypotheses.cluster_deg: must be in (0, 180]");
  if (!(hypotheses.margin >= 0.0f && hypotheses.margin <= 1.0f))
    return Status::error("tracker.hypotheses.margin: must be 0..1");
  if (!(hypotheses.fitBelow >= 0.0f && hypotheses.fitBelow <= 1.0f))
    return Status::error("tracker.hypotheses.fit_below: must be 0..1");
  if (!(hypotheses.clusterShare >= 0.0f && hypotheses.clusterShare < 1.0f))
    return Status::error("tracker.hypotheses.cluster_share: must be in [0, 1)");
  if (hypotheses.rounds < 1) return Status::error("tracker.hypotheses.rounds: must be at least 1");
  if (!(confidenceScalePx > 0.0f))
    return Status::error("tracker.confidence_scale_px: must be positive");
  if (!(regionMargin >= 0.0f && regionMargin <= 10.0f))
    return Status::error("tracker.region_margin: must be 0..10");
  if (regionMinHalfSize < 8) return Status::error("tracker.region_min_half_size: must be at least 8");
  if (fullSearchInterval < 0) return Status::error("tracker.full_search_interval: must be >= 0");
  if (!(keepTrackConfidence >= 0.0f && keepTrackConfidence <= 1.0f))
    return Status::error("tracker.keep_track_confidence: must be 0..1");
  if (!(lostConfidence >= 0.0f && lostConfidence <= 1.0f))
    return Status::error("tracker.lost_confidence: must be 0..1");
  if (lostAfterFrames < 1) return Status::error("tracker.lost_after_frames: must be at least 1");
  if (!(gateReleaseConfidence >= 0.0f && gateReleaseConfidence <= 1.0f))
    return Status::error("tracker.gate_release_confidence: must be 0..1");
  if (gateReleaseFrames < 1) return Status::error("tracker.gate_release_frames: must be at least 1");
  if (Status s = validateBackgroundModelConfig(staticCamera.model); !s)
    return Status::error("tracker.static_camera.model: " + s.message());
  if (staticCamera.updateRowStride < 1 || staticCamera.updateRowStride > 16)
    return Status::error("tracker.static_camera.update_row_stride: " + std::to_string(staticCamera.updateRowStride) +
                         " is outside 1..16");
  if (!(staticCamera.freezeGrowth >= 0.0f && staticCamera.freezeGrowth <= 2.0f))
    return Status::error("tracker.static_camera.freeze_growth: must be 0..2");
  if (staticCamera.holdFrames < 0) return Status::error("tracker.static_camera.hold_frames: must be >= 0");
  if (Status s = validateMeanShiftParams(crop); !s) return s;
  if (Status s = validateSilhouetteGateParams(silhouetteGate); !s) return s;
  if (Status s = validateTouchCutParams(touchCut); !s) return s;
  return Status::ok();
}

const char* toString(TrackStatus status) {
  switch (status) {
    case TrackStatus::kOk: return "ok";
    case TrackStatus::kNoGlove: return "no glove";
    case TrackStatus::kFrameSize: return "frame size differs from the camera model";
  }
  return "?";
}

}  // namespace chromocap
