#include "tracker_options.h"

#include <map>
#include <string>
#include <vector>

namespace chromocap::eval {

void addTrackerOptions(CLI::App& command, TrackerConfig& config) {
  command.add_option("--prior-spread-gain", config.priorSpreadGain,
                     "§4.3 Q per frame = Q + this x the blended neighbours' spread (1: the Eq. 4.1\n"
                     "mixture's covariance; 0: Q alone; ik_prior_spread.h)")->capture_default_str();
  command.add_option("--temporal-blend-gain", config.temporalBlendGain,
                     "§4.3.1 before Eq. 4.1: the k neighbours re-weighted by their agreement with the\n"
                     "previous frame's pose under (P + Q)^-1, to this power (temporal_blend.h; 0: off)")->capture_default_str();
  command.add_option("--area-ratio-power", config.correspondences.areaRatioPower,
                     "§4.3 a patch constraint's weight times (smaller / larger of its observed and\n"
                     "predicted pixel counts) to this power (ik_correspondences.h; 0: off)")->capture_default_str();
  command.add_option("--shape-weight", config.correspondences.shapeWeight,
                     "§4.3 patch shape: this share of an elongated patch's weight moves from its\n"
                     "centroid to four constraints at its pixel ellipse's axis ends (ik_patch_shape.h;\n"
                     "0: off, 1: ends only)")->capture_default_str();
  command.add_option("--silhouette-weight", config.silhouette.weight,
                     "§4.3 outline constraints beside the patch centroids, each of this weight: the\n"
                     "predicted outline pulled onto the observed glove mask's (ik_silhouette.h; 0: off)")->capture_default_str();
  command.add_option("--silhouette-sampling", config.silhouette.sampling,
                     "Where the outline samples are taken: scan (every k-th outline pixel in scan\n"
                     "order) or rays (each ray's outermost crossing, fixed angles from the predicted\n"
                     "mask's centroid; ik_silhouette.h)")
      ->transform(CLI::CheckedTransformer(std::map<std::string, SilhouetteSampling>{
          {"scan", SilhouetteSampling::kScanOrder}, {"rays", SilhouetteSampling::kRays}}));
  command.add_option("--silhouette-points", config.silhouette.points,
                     "Outline samples per solve")->capture_default_str();
  command.add_option("--silhouette-smooth-cap", config.silhouette.smoothCap,
                     "1: a sample's weight falls smoothly to 0 at the cap (Tukey); 0: a hard cap")->capture_default_str();
  command.add_option("--rotation-search-deg", config.rotationSearch.stepDeg,
                     "§4.3 the prior's rotation chosen before the IK among turns of this many degrees\n"
                     "about each camera axis, by matching their renderings with the classified colours\n"
                     "(rotation_search.h; 0: off)")->capture_default_str();
  command.add_option("--rotation-search-levels", config.rotationSearch.levels,
                     "Rounds of the rotation search, each at half the last one's step")->capture_default_str();
  command.add_option("--rotation-search-downscale", config.rotationSearch.downscale,
                     "The rotation search renders at 1/this of the frame's resolution")->capture_default_str();
  command.add_option("--rotation-search-score", config.rotationSearch.score,
                     "What a rotation-search candidate is scored on: colours (every pixel whose colour\n"
                     "differs) or rotation-patches (the palm-bone patches rendered alone; agreement counts,\n"
                     "colours only fingers wear are neutral; rotation_search.h)")
      ->transform(CLI::CheckedTransformer(std::map<std::string, RotationScore>{
          {"colours", RotationScore::kAllColours}, {"rotation-patches", RotationScore::kRotationPatches}}));
  command.add_option("--rotation-search-neighbours", config.rotationSearch.neighbourCandidates,
                     "Up to this many of the k neighbours' rotations are rotation-search candidates\n"
                     "(also turns the search on without --rotation-search-deg)")->capture_default_str();
  command.add_option("--rotation-search-below-patches", config.rotationSearch.searchBelowPatches,
                     "Run the rotation search only when fewer than this many palm-bone patches are\n"
                     "visible in the prior's rendering (0: every frame)")->capture_default_str();
  command.add_option_function<std::vector<std::string>>(
         "--hypotheses",
         [&config](const std::vector<std::string>& names) {
           HypothesisConfig& h = config.hypotheses;
           h.otherCluster = h.previous = h.rotationSearch = false;  // exactly these
           for (const std::string& n : names) {
             h.otherCluster |= n == "cluster";
             h.previous |= n == "previous";
             h.rotationSearch |= n == "search";
           }
         },
         "§4.3 the IK also from these priors, the final pose whose rendering agrees best with the\n"
         "classified colours kept (hypothesis_stage.h; comma-separated; off by default):\n"
         "cluster (the neighbours' other rotation group), previous (the last frame's pose), search\n"
         "(the rotation search's answer; needs --rotation-search-deg or\n"
         "--rotation-search-neighbours), none (the lookup's blend alone)")
      ->delimiter(',')
      ->check(CLI::IsMember({"cluster", "previous", "search", "none"}));
  command.add_option("--hypothesis-margin", config.hypotheses.margin,
                     "A hypothesis replaces the lookup's blend only when its agreement beats the\n"
                     "blend's by more than this fraction of the region's glove pixels")->capture_default_str();
  command.add_option("--hypotheses-below", config.hypotheses.fitBelow,
                     "Fit the other hypotheses only when the blend's answer agrees with fewer than this\n"
                     "fraction of the region's glove pixels (1: every frame)")->capture_default_str();
  command.add_option("--hypothesis-rounds", config.hypotheses.rounds,
                     "IK rounds of each other hypothesis before its score; a winner gets the rest of\n"
                     "the IK's rounds (hypothesis_stage.h)")->capture_default_str();
  command.add_option("--hypothesis-cluster-share", config.hypotheses.clusterShare,
                     "Fit the other rotation group only when it holds more than this share of the\n"
                     "blend's weights (0: whenever the neighbours split)")->capture_default_str();
  command.add_option("--gate-max-growth", config.silhouetteGate.maxGrowth,
                     "The silhouette gate keeps at most this x the predicted area (silhouette_gate.h;\n"
                     "100: no cap)")->capture_default_str();
  command.add_option("--gate-attach", config.silhouetteGate.attachFraction,
                     "After the gate, keep only glove pixels connected to one within this x the hand's\n"
                     "side of the prediction (tracker/detached_cut.h; 0: off)")->capture_default_str();
  command.add_option("--gate-release-confidence", config.gateReleaseConfidence,
                     "Gated frames below this lookup confidence count toward a release of the gate\n"
                     "(tracker.h; 0: never released)")->capture_default_str();
  command.add_option("--touch-cut-candidates", config.touchCut.candidates,
                     "On an ungated whole-frame search, the crop's same-colour components tried for removal\n"
                     "as an object touching the hand (touch_cut.h; 0: off)")->capture_default_str();
  command.add_flag("--static-camera", config.staticCamera.enabled,
                   "Background subtraction for a static camera (§5.1; background_stage.h): the learnt scene is\n"
                   "never glove, so a still glove-coloured object is not tracked (the desk appliance)");
  command.add_option("--background-row-stride", config.staticCamera.updateRowStride,
                     "With --static-camera: the model learns every Nth row a frame")->capture_default_str();
}

}  // namespace chromocap::eval
