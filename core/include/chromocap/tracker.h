// The hand tracker, stage by stage as Figure 5-6:
//   region      around the previous crop while tracking, the whole frame on loss / periodically
//   locate      §5.1 histogram localisation inside it -> the region to classify
//   classify    §5.3.1 white balance W + Gaussian classes + denoise, one pass over the region,
//               with the reference-illuminant recovery when too few pixels classify
//   gate        while tracking, pixels beyond the reach of the last pose's silhouette are cut
//               (silhouette_gate.h: an object touching the hand stays out of the crop)
//   crop        grown from the located window across small gaps (seededCrop; mean-shift,
//               §4.1.2, when nothing was located); ids outside the hand's box cleared
//   lookup      tiny image -> §4.2 codes (or brute force) -> k nearest
//   blend       Eq. 4.1, placed in the camera from the crop -> the prior q_p
//   predict     rasterize q_p (§5.3.2)
//   refine      §5.3.3 pose-assisted classification -> colour and patch maps
//   ik          §4.3 / §5.3.4 centroid (and patch-shape) correspondences, Gauss-Newton with prior Q and
//               temporal P terms -> q*
//   white bal.  §5.3.5 W for the next frame from q*'s rasterization
// Each stage lives in its own file under core/src/tracker/ with its scratch sized at creation;
// TrackerStages switches the optional ones for the ablations of `chromocap evaluate`.
//
// track() allocates nothing: every buffer is sized by create() for the camera's resolution.
#pragma once

#include "chromocap/background_model.h"
#include "chromocap/camera.h"
#include "chromocap/colour_classifier.h"
#include "chromocap/database.h"
#include "chromocap/garment.h"
#include "chromocap/histogram_locator.h"
#include "chromocap/ik_correspondences.h"
#include "chromocap/ik_silhouette.h"
#include "chromocap/ik_covariances.h"
#include "chromocap/ik_solver.h"
#include "chromocap/pose_assisted_classifier.h"
#include "chromocap/white_balance_tracker.h"
#include "chromocap/hamming_lookup.h"
#include "chromocap/hand_model.h"
#include "chromocap/image.h"
#include "chromocap/io.h"
#include "chromocap/lookup.h"
#include "chromocap/mean_shift_crop.h"
#include "chromocap/silhouette_gate_params.h"
#include "chromocap/status.h"
#include "chromocap/tiny_image.h"
#include "chromocap/touch_cut_params.h"
#include "chromocap/tracked_pose.h"

#include <array>
#include <cstdint>
#include <memory>

namespace chromocap {

// Which nearest-neighbour search the tracker runs. Auto: the §4.2 Hamming lookup when the
// database has codes, else brute force. Hamming on a database without codes fails create().
enum class LookupMethod { Auto, BruteForce, Hamming };

inline constexpr int kMaxLocatorCandidates = 4;  // TrackerConfig::locatorCandidates

// The optional stages (the ablations of Figures 6-7 and 6-10). Switching one off changes what
// track() computes, not how the other stages work.
struct TrackerStages {
  bool blend = true;         // §4.1.4 Eq. 4.1 over k neighbours; off: the nearest neighbour alone
  bool ik = true;            // §4.3 refinement from patch centroids (with the prior term Q)
  bool temporal = true;      // §4.3.1 term P toward the previous frame's pose (needs ik)
  bool poseAssisted = true;  // §5.3.3 the prediction as a colour prior for the IK's centroids
  bool whiteBalance = true;  // §5.3.5 W re-estimated every frame, §5.3.1 cached-W recovery
  bool localise = true;      // §5.1 histogram localisation before classification
  bool region = true;        // classify and search only around the previous crop while tracking
  bool silhouetteGate = true;  // §5.3.3's d before the crop: pixels no motion of the last pose explains are cut
};

// How the rotation search scores a candidate.
enum class RotationScore : std::uint8_t {
  kAllColours,       // +1 per pixel whose rendered and classified colour ids differ (session 7)
  kRotationPatches,  // the palm-bone patches rendered alone: -1 agrees, +1 differs, 0 finger colours
};

// §4.3 / §5.3.4: the prior's rotation chosen among a few by comparing their renderings with the
// classified colours before the IK (core/src/tracker/rotation_search.h). Off unless enabled()
// (stepDeg 0 and no neighbour candidates).
struct RotationSearchConfig {
  float stepDeg = 0.0f;  // the first round's turn about each camera axis, degrees (0: no turns)
  int levels = 2;        // rounds of ±step about x, y, z, each at half the last one's step
  int downscale = 2;     // candidates are rendered at 1/downscale of the frame's resolution
  RotationScore score = RotationScore::kAllColours;
  int neighbourCandidates = 0;  // up to this many of the k neighbours' rotations are candidates
  // 0: search every frame; n > 0: only when fewer than n rotation patches are visible in the
  // prior's rendering (the IK then lacks rotation constraints; rotation_search.h).
  int searchBelowPatches = 0;
  bool enabled() const { return stepDeg > 0.0f || neighbourCandidates > 0; }
};

// §5.1 (last paragraph): background subtraction for a static camera
// (core/src/tracker/background_stage.h). Turn it on when the camera does not move — the desk
// appliance on its stand, a fixed webcam — and the scene holds objects of the glove's colours
// (Figure 5-3); never on a hand-held or moving camera, where the whole scene is foreground and
// the stage only costs time. Off by default.
struct StaticCameraConfig {
  bool enabled = false;
  // The per-pixel model; learnUpdates > 1 so that a pixel is background only once the model
  // has seen it without the hand in that many updates in a row.
  BackgroundModelConfig model{5, 3.0f, 64, 256, 4};
  // Each frame learns every updateRowStride-th row, rotating: the cost of the update over the
  // frame divided by it, the model's time constant multiplied by it.
  int updateRowStride = 2;
  // The freeze: the hand's box grown by freezeGrowth of its longer side on each side.
  float freezeGrowth = 0.125f;
  // After a loss the last freeze holds this many frames, then the whole frame learns again.
  int holdFrames = 30;
};

// §4.3 / §5.3.4 from more than one prior: besides the lookup's blend (a), the IK runs from
// each hypothesis switched on here and the final pose whose rendering agrees best with the
// classified colours is kept (core/src/tracker/hypothesis_stage.h). Off unless enabled(): with
// (b) and (c) on and the other fields' defaults the 17 runs' mean goes 9.80 -> 7.52 mm, none
// worse, but the frame costs about 0.8 ms more (docs/RESULTS.md, issue 8 "session 10").
struct HypothesisConfig {
  bool otherCluster = false;    // (b) the blend of the neighbours' other rotation group
  bool previous = false;        // (c) the previous frame's final pose, moved with the crop
  bool rotationSearch = false;  // (d) the rotation search's answer (needs rotationSearch.enabled())
  float clusterDeg = 30.0f;     // (b): a neighbour this far from the best one's rotation starts a group
  // (b) only when its group holds more than this share of Eq. 4.1's weights (0: whenever the
  // neighbours split).
  float clusterShare = 0.0f;
  // IK rounds of each hypothesis after (a) before it is scored; one that wins gets the rest of
  // TrackerConfig::ikRounds from there. At ikRounds (2, the default) each is fitted as (a) is:
  // one round before the score lost most of the gain (docs/RESULTS.md, issue 8 "session 10").
  int rounds = 2;
  // A hypothesis replaces (a) only when its agreement beats (a)'s by more than this fraction
  // of the classified glove pixels in the hand's region (hypothesis_stage.h: a pose 0.5° off
  // scores 1-4.4% of them below the truth on exact renders; 0.05 lost medley seed 1 to
  // 0.03's gain in the 17 runs).
  float margin = 0.03f;
  // The others are fitted only when (a)'s final pose agrees with fewer than this fraction of
  // those pixels (1: every frame): an answer that explains the image costs one fit. At 0.85
  // about a quarter of the frames fit the others.
  float fitBelow = 0.85f;
  bool enabled() const { return otherCluster || previous || rotationSearch; }
};

struct TrackerConfig {
  TrackerStages stages;
  LookupMethod lookup = LookupMethod::Auto;
  int rerank = static_cast<int>(kDefaultRerank);  // K of §4.2: Hamming candidates re-ranked exactly
  int neighbours = 10;                            // k of §4.1.4
  float colourThreshold = kDefaultColourThreshold;  // T of §5.3.1 (Mahalanobis units)
  int minGlovePixels = 150;   // fewer classified pixels than this: 'no glove'
  bool denoise = true;        // 3x3 two-thirds filter on the id map (stands in for §4.1.2's bilateral; see denoiseIds)
  MeanShiftParams crop;
  // While tracking, the classified pixels farther from the last pose's rasterized silhouette
  // (moved by the last motion) than the reach are cut before the crop (silhouette_gate.h): a
  // glove-coloured object touching the hand stays out of the crop, the tiny image and the IK.
  SilhouetteGateParams silhouetteGate;
  HistogramLocatorConfig locator;
  float locatorMargin = kDefaultRegionMargin;  // classified region = margin x the located side
  // A whole-frame search (on loss and every fullSearchInterval frames) tries the first
  // locatorCandidates modes of §5.1's colourfulness and keeps the one whose crop the database
  // matches best (lookup distance): §5.1 finds what is colourful, the lookup says what looks
  // like a hand. 1: §5.1's answer alone. Costs a classification and a lookup per mode, on
  // those frames only.
  int locatorCandidates = 3;
  // IK rounds a frame: the first solves from the prior's rendering; each later one renders the
  // last answer, pairs the observed patch centroids with it again and solves from there
  // (same prior, same observed patches). 2 rounds: alphabet 12.1 -> 10.3 mm, jitter down by a
  // third (docs/RESULTS.md), for one more render and solve. 1: one solve.
  int ikRounds = 2;
  PoseAssistedConfig poseAssisted;
  // §4.3's patch centroids. The patch shape (shapeWeight, ik_patch_shape.h) is an option, off:
  // over the 17 runs of docs/RESULTS.md (issue 8, session 9) it gains 0.37 mm for 0.43 ms a
  // frame; the silhouette below gains 2.3 mm for about the same, and both together do not fit
  // the 4 ms frame budget.
  CorrespondenceConfig correspondences;
  // Outline constraints beside the centroids' (ik_silhouette.h), on: 64 rays from the
  // predicted mask's centroid, Tukey's smooth cap, weight 0.45 (docs/RESULTS.md, issue 8,
  // session 9: the mean of the 17 runs 12.12 -> 9.80 mm, every run better, jitter within the
  // target; +0.44 ms a frame). `--silhouette-weight 0`: off.
  SilhouetteConfig silhouette{.weight = 0.45f, .points = 64, .sampling = SilhouetteSampling::kRays, .smoothCap = true};
  IkSolverConfig ik;
  IkCovariances ikCovariances = defaultIkCovariances();
  // §4.3 Q per frame: Q + priorSpreadGain x the k neighbours' spread about their blend (the
  // moment-matched covariance of the Eq. 4.1 mixture at 1; ik_prior_spread.h). 0: Q alone.
  float priorSpreadGain = 0.0f;
  // §4.3.1 before Eq. 4.1: with the temporal stage and a previous pose q_h, each neighbour's
  // weight is multiplied by exp(-g/2 |q_i - q_h|^2 under (P + Q)^-1) on rotation and fingers
  // before the blend (temporal_blend.h; g = 1 is the posterior of the neighbours given q_h).
  // 0: Eq. 4.1 alone. The first frame after a loss has no q_h and uses Eq. 4.1.
  float temporalBlendGain = 0.0f;
  RotationSearchConfig rotationSearch;
  HypothesisConfig hypotheses;
  WhiteBalanceTrackerConfig whiteBalance;
  // While tracking, the search region's half side is (1 + regionMargin) times the previous
  // crop's, at least regionMinHalfSize pixels; the whole frame is searched again on loss and
  // every fullSearchInterval frames (0: only on loss).
  float regionMargin = 1.0f;
  int regionMinHalfSize = 48;
  int fullSearchInterval = 30;
  // A periodic whole-frame search that locates the glove elsewhere than the tracked hand is
  // taken only when the track is weak (last confidence below keepTrackConfidence): a hand
  // tracked well is not traded for a colourful object §5.1 rates higher (Figure 5-3). A track
  // whose confidence stays below lostConfidence for lostAfterFrames frames is dropped, so a
  // lock on a distractor ends with a whole-frame search.
  float keepTrackConfidence = 0.2f;
  float lostConfidence = 0.05f;
  int lostAfterFrames = 3;
  // The silhouette gate is the last pose's prediction; on a track held on the wrong thing it
  // explains that thing frame after frame. When the gate cut a frame and the lookup's
  // confidence stays below gateReleaseConfidence for gateReleaseFrames such frames, the next
  // frame is also searched whole without the gate, and that answer replaces the track only
  // when the database matches it better than the gated track's (lookup distance; 0: never
  // tried; docs/LOCATE.md).
  float gateReleaseConfidence = 0.2f;
  int gateReleaseFrames = 3;
  // On a whole-frame search the gate did not cut (no track to predict from), same-colour
  // components of the crop that reach its border are removed when the lookup matches the crop
  // clearly better without them: an object touching the hand from the first frame
  // (core/src/tracker/touch_cut.h). candidates 0: off.
  TouchCutParams touchCut;
  // Best-match distance (pixels of the tiny image) at which confidence falls to 1/e.
  float confidenceScalePx = 2.0f;
  StaticCameraConfig staticCamera;  // off by default

  Status validate() const;  // names the offending field
};

// Wall time of each stage of the last frame, nanoseconds (zero without a Clock).
struct StageTimes {
  std::uint64_t locate = 0, classify = 0, crop = 0, normalise = 0, lookup = 0, blend = 0,
                predict = 0, refine = 0, ik = 0, whiteBalance = 0, gate = 0, background = 0, total = 0;
};
// Every field of StageTimes with its name, for tables and logs.
struct StageTimeField {
  const char* name;
  std::uint64_t StageTimes::*field;
};
// gate: the silhouette gate's cut before the crop and its prediction after the pose.
// background: the static camera's model update (its masks are in locate and classify).
inline constexpr std::array<StageTimeField, 13> kStageTimeFields = {{
    {"locate", &StageTimes::locate}, {"classify", &StageTimes::classify},
    {"crop", &StageTimes::crop}, {"tiny", &StageTimes::normalise},
    {"lookup", &StageTimes::lookup}, {"blend", &StageTimes::blend},
    {"predict", &StageTimes::predict}, {"refine", &StageTimes::refine}, {"ik", &StageTimes::ik},
    {"white balance", &StageTimes::whiteBalance}, {"gate", &StageTimes::gate},
    {"background", &StageTimes::background}, {"total", &StageTimes::total}}};

// Why a frame gave no pose. kFrameSize is a set-up fault (the tracker was built for another
// resolution than the source delivers) and deserves an error message; kNoGlove is a normal
// answer.
enum class TrackStatus { kOk, kNoGlove, kFrameSize };
const char* toString(TrackStatus status);

// What the last track() saw, for overlays, evaluation and debugging.
struct TrackerDiagnostics {
  TrackStatus status = TrackStatus::kOk;
  ImageRegion region;     // where the frame was classified and searched
  ImageRegion hand;       // the crop's grown box: the hand's glove pixels (frame pixels)
  ImageRegion refined;    // hand, a little grown: pose-assisted colour, IK, W update
  bool fullFrame = true;  // region is the whole frame (first frame, after a loss, periodic)
  int glovePixels = 0;    // classified glove pixels inside the region
  int gateCut = 0;        // of those, cut by the silhouette gate (0 when it stood aside or is off)
  bool gateApplied = false;  // the gate had a prediction that explained the frame, and cut by it
  bool gateLimited = false;  // it kept only maxGrowth x the predicted area (an object against the hand)
  bool releaseTried = false; // after poor gated lookups, this frame was also searched whole without the gate
  bool gateReleased = false; // ... and that answer matched the database better: the track was replaced
  int touchCut = 0;          // glove pixels removed as an object touching the hand (touch_cut.h)
  LocatorResult located;  // §5.1 (when the stage ran)
  int locatorMode = 0;    // which of a whole-frame search's modes was chosen (0: §5.1's first)
  bool recoverySearched = false;  // §5.3.1: too few pixels classified, the W cache was searched
  IkConstraintSet constraints;    // §4.3 IK constraints of the last solve
  IkResult ik;                    // the last solve (when the stage ran)
  HandPose prior = HandPose::Zero();  // q_p: the blended, placed estimate before IK
  // With TrackerConfig::hypotheses: whose fit is the answer (0 the blend, 1 the other rotation
  // group, 2 the previous pose, 3 the rotation search; hypothesis_stage.h) and how many ran.
  int hypothesis = 0;
  int hypothesesFitted = 0;
  bool cropFound = false;
  Crop crop;
  TinyImage query;
  std::array<Neighbour, kMaxNeighbours> neighbours{};
  int neighbourCount = 0;
  StageTimes times;
};

class Tracker {
 public:
  // The database must have been rendered with the same garment colouring as the colour model
  // is for, and must outlive the tracker, as must the model. `clock` (optional) times the
  // stages.
  static Result<std::unique_ptr<Tracker>> create(const TrackerConfig& config,
                                                 const DatabaseView& database,
                                                 const HandModel& model,
                                                 const ColourModel& colours,
                                                 const Garment& garment,
                                                 const CameraIntrinsics& camera,
                                                 const Clock* clock = nullptr);
  ~Tracker();

  // Estimates the pose in one frame. A frame of another size than the camera's, or one without
  // the glove, yields found = false with a neutral (zero) pose, joints, box and confidence;
  // diagnostics().status says which.
  TrackedPose track(const Frame& frame);
  // Forgets earlier frames (search region, history, the adapted white balance and its cache of
  // illuminations: back to the set-up W): the next frame is tracked as a new session's first.
  void reset();
  // Forgets the track only (search region, history), keeping the adapted white balance: the
  // next frame is searched whole, as after a loss. Allocation-free (reset() is not: it
  // rebuilds the white balance tracker), so MultiHandTracker can call it per frame.
  void forgetTrack();

  // The white balance W for the next frame (a calibration profile's, §5.2); with the
  // whiteBalance stage it also becomes the first reference illumination.
  void setWhiteBalance(const Mat3f& w);
  const Mat3f& whiteBalance() const;
  const TrackerDiagnostics& diagnostics() const { return diagnostics_; }
  // The classified colour ids of the last frame (background outside diagnostics().region).
  ConstIdImageView classified() const;
  // The §5.3.3 patch ids of the last frame that the IK's centroids were taken from (frame-sized,
  // read inside diagnostics().refined; empty without the IK stage). StereoTracker corresponds its
  // own renders against them.
  ConstIdImageView refinedPatches() const;
  const CameraIntrinsics& camera() const { return camera_; }
  const HandModel& model() const { return model_; }
  const TrackerConfig& config() const { return config_; }
  // The search create() chose (never Auto).
  LookupMethod lookupMethod() const;

 private:
  struct Pipeline;  // the stages and their scratch (core/src/tracker/pipeline.h)
  Tracker(const TrackerConfig& config, const DatabaseView& database, const HandModel& model,
          const CameraIntrinsics& camera, const Clock* clock, std::unique_ptr<Pipeline> pipeline);
  std::uint64_t now() const;
  // The confidence of a §4.2 lookup distance: exp(-distance in pixels / confidenceScalePx).
  float confidenceOf(std::uint32_t distance) const;
  // Drops the track (search region, expected area, IK history, gate, the counters on it): the
  // next frame is searched whole with no history. Keeps the white balance.
  void forgetTrackState();
  TrackedPose notFound(const Frame& frame, TrackStatus why);
  // One classify-gate-crop pass over `region`, shared by findGlove() and trackedDistance().
  struct CropStep {
    int glovePixels = 0;  // classified, less the gate's and the touch cut's removals
    bool gateApplied = false, gateLimited = false;
    int gateCut = 0, touchCut = 0;
    bool recoverySearched = false;
    bool detachedMask = false;  // the detached cut wrote its allowed() mask for this region
    Crop crop;
    ImageRegion hand;
  };
  bool classifyGateCrop(const Frame& frame, const ImageRegion& region, const LocatorResult& located,
                        bool recover, bool cutUngated, CropStep& step, StageTimes& times);
  bool findGlove(const Frame& frame, std::uint64_t start);
  void learnBackground(const Frame& frame, const ImageRegion& hand);
  void useRefineMask(bool gated);
  bool keepTrack() const;
  ImageRegion locateHand(const Frame& frame, const ImageRegion& search);
  float candidateDistance(const Frame& frame, const LocatorResult& located, const ImageRegion& region, bool cut,
                          float toBeat = INFINITY);
  bool cropAround(const ImageRegion& region, const LocatorResult& located, Crop& crop, ImageRegion& hand);
  // tracker_recovery.cpp: the crop with the touching-object cut, and the gate's release.
  bool cropHand(const ImageRegion& region, const LocatorResult& located, bool cut, Crop& crop,
                ImageRegion& hand, int& removed);
  int cutTouching(const ImageRegion& region, const LocatorResult& located, Crop& crop, ImageRegion& hand);
  float lookUpDistance(const Crop& crop, float toBeat = INFINITY);
  float trackedDistance(const Frame& frame);
  float wholeFrameDistance(const Frame& frame, float toBeat);
  void tryRelease(const Frame& frame);
  HandPose refine(const Frame& frame, const HandPose& prior);
  // One prior's fit in refine()'s region (§5.3.3-§5.3.4 step 4): its answer and what the
  // frame's outputs read of it.
  struct Fit {
    HandPose pose = HandPose::Zero();
    bool refined = false;  // the prior rendered in the region: the refine stage's maps were made for it
    bool open = false;     // its last IK round succeeded: a later round may follow
    int rounds = 0;        // IK rounds done
    IkResult ik;           // the last round's (none: the default)
    IkConstraintSet constraints;
  };
  // Renders h, refines the colours from that rendering, and runs `rounds` IK rounds with h as
  // q_p (the first from h, each later one from the last answer's rendering). `t` is the
  // running clock of refine()'s stage times.
  Fit fitPrior(const Frame& frame, const HandPose& h, int rounds, std::uint64_t& t);
  // More IK rounds of `fit` (prior h) up to `rounds`; the render holds fit.pose already when
  // `rendered` (kAll: the rendering its score was read from).
  void continueFit(Fit& fit, const HandPose& h, int rounds, bool rendered);
  // tracker_hypotheses.cpp: TrackerConfig::hypotheses after (a)'s fit `answer`. Scores it, and
  // when it explains too little fits the others and keeps the best in `answer` (no fit is
  // repeated). `answerRendered`: the render's patch ids are answer.pose's (false: render it
  // again), `rendered` its glove pixels.
  void chooseHypothesis(const Frame& frame, const HandPose& prior, const HandPose& searched, Fit& answer,
                        bool& answerRendered, int& rendered, std::uint64_t& t);
  void releaseGateIfWrong(float confidence);

  TrackerConfig config_;
  const DatabaseView& database_;
  const HandModel& model_;
  CameraIntrinsics camera_;
  const Clock* clock_;
  std::unique_ptr<Pipeline> p_;
  float lastConfidence_ = 0.0f;  // of the last frame found (0 after a loss)
  int weakFrames_ = 0;           // consecutive frames below lostConfidence
  int gatedWeakFrames_ = 0;      // consecutive gated frames below gateReleaseConfidence
  bool releaseTrial_ = false;    // the next frame tries a release (tryRelease)
  TrackerDiagnostics diagnostics_;
};

}  // namespace chromocap
