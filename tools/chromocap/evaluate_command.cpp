// chromocap evaluate: the §6.2 measures on simulated sequences with ground truth.
#include "body_commands.h"
#include "commands.h"
#include "evaluate_breakdown.h"
#include "evaluate_two_hands.h"
#include "sim_options.h"

#include "assets.h"
#include "evaluate_stereo.h"
#include "sequence_run.h"
#include "session.h"
#include "video_file.h"

#include "chromocap/platform/png_file.h"

#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace chromocap::cli {

namespace {

struct EvaluateArgs {
  eval::SessionOptions session;
  std::vector<std::string> sequences;
  SimOptions sim;
  bool perFrame = false;
  bool breakdown = false;  // --breakdown (evaluate_breakdown.h)
  std::string strip;     // PNG path prefix: <prefix>-<sequence>.png
  bool stripFrames = false;
  std::string overlay;   // video path prefix: <prefix>-<sequence>.mp4
  std::string markdown;  // table file
  bool ablation = false;
  int hands = 1;
  TwoHandEvaluateArgs twoHands;
  StereoEvaluateOptions stereo;  // --stereo (evaluate_stereo.h)
};

double ms(std::uint64_t ns) { return static_cast<double>(ns) * 1e-6; }

std::string table(const std::vector<eval::SequenceMetrics>& all) {
  std::ostringstream out;
  out << "| sequence | frames | tracked | joint error mm (mean / median) | mean-pose baseline mm | "
         "ratio | 2-D error px | jitter mm (truth) | box on hand % |";
  for (const StageTimeField& f : kStageTimeFields) out << ' ' << f.name << " |";
  out << "\n|---|---|---|---|---|---|---|---|---|";
  for (std::size_t i = 0; i < kStageTimeFields.size(); ++i) out << "---|";
  out << "\n";
  char line[512];
  for (const auto& m : all) {
    std::snprintf(line, sizeof line, "| %s | %d | %d | %.1f / %.1f | %.1f | %.2f | %.1f | %.2f (%.2f) | %.1f |",
                  m.name.c_str(), m.frames, m.found, m.jointErrorMm, m.jointErrorMedianMm,
                  m.meanPoseErrorMm, m.meanPoseErrorMm > 0 ? m.jointErrorMm / m.meanPoseErrorMm : 0.0,
                  m.keypointErrorPx, m.jitterMm, m.truthJitterMm, 100.0 * m.boxOnHand);
    out << line;
    for (const StageTimeField& f : kStageTimeFields) {
      std::snprintf(line, sizeof line, " %.2f |", ms(m.medianTimes.*f.field));
      out << line;
    }
    out << "\n";
  }
  return out.str();
}

// The ablation of Figures 6-7 / 6-10: each row adds one stage to the one above.
struct Variant {
  const char* name;
  TrackerStages stages;
};
std::vector<Variant> ablationVariants() {
  TrackerStages s;
  s.blend = s.ik = s.temporal = s.poseAssisted = s.whiteBalance = false;
  std::vector<Variant> v{{"NN only", s}};
  s.blend = true;
  v.push_back({"+ blending", s});
  s.ik = true;
  v.push_back({"+ IK", s});
  s.temporal = true;
  v.push_back({"+ temporal", s});
  s.poseAssisted = true;
  v.push_back({"+ pose-assisted colour", s});
  s.whiteBalance = true;
  v.push_back({"+ white balance", s});
  return v;
}

std::string ablationTable(const std::vector<std::string>& sequences,
                          const std::vector<std::pair<std::string, std::vector<eval::SequenceMetrics>>>& rows) {
  std::ostringstream out;
  out << "| stages |";
  for (const std::string& s : sequences) out << ' ' << s << " |";
  out << " mean |\n|---|";
  for (std::size_t i = 0; i <= sequences.size(); ++i) out << "---|";
  out << "\n";
  char cell[96];
  for (const auto& [name, metrics] : rows) {
    out << "| " << name << " |";
    double sum = 0;
    for (const auto& m : metrics) {
      std::snprintf(cell, sizeof cell, " %.1f mm / %.1f px%s |", m.jointErrorMm, m.keypointErrorPx,
                    m.found < m.frames ? " *" : "");
      out << cell;
      sum += m.jointErrorMm;
    }
    std::snprintf(cell, sizeof cell, " %.1f mm |\n", metrics.empty() ? 0.0 : sum / static_cast<double>(metrics.size()));
    out << cell;
  }
  out << "\nCells: mean root-relative joint error / mean 2-D keypoint error; * = glove lost in some frames.\n";
  return out.str();
}

int runEvaluate(EvaluateArgs& a) {
  // The garment file says what is tracked: a shirt goes to the body's evaluation (ch. 6).
  if (!a.session.garment.empty()) {
    Result<Garment> g = eval::loadGarment(a.session.garment);
    if (g && g->kind == GarmentKind::kBody) return runBodyEvaluation(a.session.database, a.session.garment);
  }
  if (a.hands == 2) return runTwoHandEvaluate(a.session, a.twoHands, a.sequences, a.sim, a.perFrame, a.markdown);
  Result<std::unique_ptr<eval::Session>> session = eval::openSession(a.session);
  if (!session) {
    std::cerr << "chromocap evaluate: " << session.message() << "\n";
    return 2;
  }
  eval::Session& s = **session;
  if (!a.sim.poses.empty()) a.sequences = {a.sim.poses};
  if (a.sequences.empty()) a.sequences = poses::Sequence::names();
  if (a.stereo.enabled) {
    a.stereo.profile = a.session.profile;
    return runStereoEvaluate(s, a.stereo, a.sequences, a.sim, a.perFrame, a.strip, a.markdown, a.session.database);
  }
  eval::SequenceRunner runner(s.model, s.garment, a.session.camera);
  if (a.ablation) {
    std::vector<std::pair<std::string, std::vector<eval::SequenceMetrics>>> rows;
    for (const Variant& v : ablationVariants()) {
      TrackerConfig config = a.session.tracker;
      config.stages = v.stages;
      if (Status st = eval::rebuildTracker(s, config, a.session.camera); !st) {
        std::cerr << "chromocap evaluate: " << st.message() << "\n";
        return 2;
      }
      std::vector<eval::SequenceMetrics> metrics;
      for (const std::string& name : a.sequences) {
        Result<poses::Sequence> seq = a.sim.sequence(name);
        if (!seq) {
          std::cerr << "chromocap evaluate: " << seq.message() << "\n";
          return 2;
        }
        eval::SimulatedFrameSource source(s.model, s.garment, a.sim.config(), std::move(seq.value()));
        eval::RunOptions options;
        options.stripTiles = 0;
        metrics.push_back(runner.run(*s.tracker, source, options).metrics);
      }
      std::cerr << "ablation: " << v.name << " done\n";
      rows.emplace_back(v.name, std::move(metrics));
    }
    std::vector<std::string> names;
    for (const auto& m : rows.front().second) names.push_back(m.name);
    const std::string text = ablationTable(names, rows);
    std::cout << "database " << a.session.database << " (" << s.database.view().size()
              << " entries), seed " << a.sim.seed << ", background " << a.sim.background
              << (a.sim.distractors ? " + distractors" : "") << ", occluders " << a.sim.occluders
              << ", lighting " << a.sim.lighting << ", blur " << a.sim.blur << "\n" << text;
    if (!a.markdown.empty())
      if (Status st = eval::writeTextFile(a.markdown, text); !st) {
        std::cerr << "chromocap evaluate: " << st.message() << "\n";
        return 1;
      }
    return 0;
  }
  std::vector<eval::SequenceMetrics> all;
  std::vector<std::pair<std::string, ErrorBreakdown>> breakdowns;
  std::vector<HandPose> priors;
  for (const std::string& name : a.sequences) {
    Result<poses::Sequence> seq = a.sim.sequence(name);
    if (!seq) {
      std::cerr << "chromocap evaluate: " << seq.message() << "\n";
      return 2;
    }
    const std::string shortName = seq->name();
    eval::SimulatedFrameSource source(s.model, s.garment, a.sim.config(), std::move(seq.value()));
    eval::RunOptions options;
    options.perFrame = a.perFrame ? &std::cout : nullptr;
    options.stripTiles = a.strip.empty() ? 0 : 6;
    options.stripStyle = a.stripFrames ? eval::StripStyle::kWholeFrames : eval::StripStyle::kHandCrops;
    std::unique_ptr<eval::VideoFileWriter> video;
    if (!a.overlay.empty()) {
      Result<std::unique_ptr<eval::VideoFileWriter>> opened = eval::VideoFileWriter::open(
          a.overlay + "-" + shortName + ".mp4", s.tracker->camera().width, s.tracker->camera().height, 30.0);
      if (!opened) {
        std::cerr << "chromocap evaluate: --overlay: " << opened.message() << "\n";
        return 1;
      }
      video = std::move(opened.value());
      options.overlayFrame = [&](const RgbImage& picture) { return video->write(picture.view()); };
    }
    priors.clear();
    if (a.breakdown)
      options.onPose = [&](const TrackedPose&) { priors.push_back(s.tracker->diagnostics().prior); };
    eval::SequenceRun run = runner.run(*s.tracker, source, options);
    all.push_back(run.metrics);
    if (a.breakdown) {
      ErrorBreakdown tracked, prior;
      for (std::size_t i = 0; i < run.records.size(); ++i) {
        if (!run.records[i].found) continue;
        addToBreakdown(s.model, run.records[i].estimate, run.records[i].truth, tracked);
        addToBreakdown(s.model, priors[i], run.records[i].truth, prior);
        if (a.perFrame) {
          ErrorBreakdown e, p;
          addToBreakdown(s.model, run.records[i].estimate, run.records[i].truth, e);
          addToBreakdown(s.model, priors[i], run.records[i].truth, p);
          std::printf("%s frame %4zu  joint %5.1f (prior %5.1f) mm  rotation %5.1f (%5.1f) deg  "
                      "fingers-only %5.1f (%5.1f) mm\n", shortName.c_str(), i, e.jointMm, p.jointMm,
                      e.rotationDeg, p.rotationDeg, e.fingersOnlyMm, p.fingersOnlyMm);
        }
      }
      finishBreakdown(tracked);
      finishBreakdown(prior);
      breakdowns.emplace_back(shortName, tracked);
      breakdowns.emplace_back(shortName + " prior", prior);
    }
    if (video) {
      Status st = run.overlayStatus;
      if (st) st = video->close();
      if (!st) {
        std::cerr << "chromocap evaluate: --overlay: " << st.message() << "\n";
        return 1;
      }
      std::cerr << "wrote " << video->path() << "\n";
    }
    if (!a.strip.empty()) {
      const std::string path = a.strip + "-" + shortName + ".png";
      if (Status st = platform::writePng(path, run.strip.view()); !st) {
        std::cerr << "chromocap evaluate: " << st.message() << "\n";
        return 1;
      }
      std::cerr << "wrote " << path << "\n";
    }
  }
  const std::string text = table(all);
  std::cout << "database " << a.session.database << " (" << s.database.view().size()
            << " entries), k = " << a.session.tracker.neighbours << ", seed " << a.sim.seed
            << ", background " << a.sim.background
            << (a.sim.distractors ? (a.sim.distractorsFollowHand ? " + distractors (following the hand)"
                                                                 : " + distractors (static)")
                                  : "")
            << "\n" << text;
  // How hard the clutter was: frames in which a distractor touched or lay under the glove.
  if (a.sim.distractors)
    for (const eval::SequenceMetrics& m : all)
      std::cout << m.name << ": a distractor touches or lies under the glove in " << m.contactFrames
                << " of " << m.frames << " frames\n";
  if (a.breakdown) std::cout << "\n" << breakdownTable(breakdowns);
  if (!a.markdown.empty())
    if (Status st = eval::writeTextFile(a.markdown, text); !st) {
      std::cerr << "chromocap evaluate: " << st.message() << "\n";
      return 1;
    }
  return 0;
}

}  // namespace

void addEvaluateCommand(CLI::App& app, int& exitCode) {
  auto args = std::make_shared<EvaluateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "evaluate", "Track simulated sequences with ground truth and report joint error, 2-D error,\n"
                  "jitter (§6.2) and time per stage");
  addSessionOptions(*cmd, args->session);
  cmd->add_option("--sequence", args->sequences, "Sequences (default: all of rigid, open-close, jiggle, alphabet, medley)");
  cmd->add_flag("--per-frame", args->perFrame, "Print one line per frame");
  cmd->add_option("--prior-spread-gain", args->session.tracker.priorSpreadGain,
                  "§4.3 Q per frame = Q + this x the blended neighbours' spread (1: the Eq. 4.1\n"
                  "mixture's covariance; 0: Q alone; ik_prior_spread.h)")->capture_default_str();
  cmd->add_option("--temporal-blend-gain", args->session.tracker.temporalBlendGain,
                  "§4.3.1 before Eq. 4.1: the k neighbours re-weighted by their agreement with the\n"
                  "previous frame's pose under (P + Q)^-1, to this power (temporal_blend.h; 0: off)")->capture_default_str();
  cmd->add_option("--area-ratio-power", args->session.tracker.correspondences.areaRatioPower,
                  "§4.3 a patch constraint's weight times (smaller / larger of its observed and\n"
                  "predicted pixel counts) to this power (ik_correspondences.h; 0: off)")->capture_default_str();
  cmd->add_option("--shape-weight", args->session.tracker.correspondences.shapeWeight,
                  "§4.3 patch shape: this share of an elongated patch's weight moves from its\n"
                  "centroid to four constraints at its pixel ellipse's axis ends (ik_patch_shape.h;\n"
                  "0: off, 1: ends only)")->capture_default_str();
  cmd->add_option("--silhouette-weight", args->session.tracker.silhouette.weight,
                  "§4.3 outline constraints beside the patch centroids, each of this weight: the\n"
                  "predicted outline pulled onto the observed glove mask's (ik_silhouette.h; 0: off)")->capture_default_str();
  cmd->add_option("--silhouette-sampling", args->session.tracker.silhouette.sampling,
                  "Where the outline samples are taken: scan (every k-th outline pixel in scan\n"
                  "order) or rays (each ray's outermost crossing, fixed angles from the predicted\n"
                  "mask's centroid; ik_silhouette.h)")
      ->transform(CLI::CheckedTransformer(std::map<std::string, SilhouetteSampling>{
          {"scan", SilhouetteSampling::kScanOrder}, {"rays", SilhouetteSampling::kRays}}));
  cmd->add_option("--silhouette-points", args->session.tracker.silhouette.points,
                  "Outline samples per solve")->capture_default_str();
  cmd->add_option("--silhouette-smooth-cap", args->session.tracker.silhouette.smoothCap,
                  "1: a sample's weight falls smoothly to 0 at the cap (Tukey); 0: a hard cap")->capture_default_str();
  cmd->add_option("--rotation-search-deg", args->session.tracker.rotationSearch.stepDeg,
                  "§4.3 the prior's rotation chosen before the IK among turns of this many degrees\n"
                  "about each camera axis, by matching their renderings with the classified colours\n"
                  "(rotation_search.h; 0: off)")->capture_default_str();
  cmd->add_option("--rotation-search-levels", args->session.tracker.rotationSearch.levels,
                  "Rounds of the rotation search, each at half the last one's step")->capture_default_str();
  cmd->add_option("--rotation-search-downscale", args->session.tracker.rotationSearch.downscale,
                  "The rotation search renders at 1/this of the frame's resolution")->capture_default_str();
  cmd->add_option("--rotation-search-score", args->session.tracker.rotationSearch.score,
                  "What a rotation-search candidate is scored on: colours (every pixel whose colour\n"
                  "differs) or rotation-patches (the palm-bone patches rendered alone; agreement counts,\n"
                  "colours only fingers wear are neutral; rotation_search.h)")
      ->transform(CLI::CheckedTransformer(std::map<std::string, RotationScore>{
          {"colours", RotationScore::kAllColours}, {"rotation-patches", RotationScore::kRotationPatches}}));
  cmd->add_option("--rotation-search-neighbours", args->session.tracker.rotationSearch.neighbourCandidates,
                  "Up to this many of the k neighbours' rotations are rotation-search candidates\n"
                  "(also turns the search on without --rotation-search-deg)")->capture_default_str();
  cmd->add_option("--rotation-search-below-patches", args->session.tracker.rotationSearch.searchBelowPatches,
                  "Run the rotation search only when fewer than this many palm-bone patches are\n"
                  "visible in the prior's rendering (0: every frame)")->capture_default_str();
  cmd->add_option_function<std::vector<std::string>>(
         "--hypotheses",
         [args](const std::vector<std::string>& names) {
           HypothesisConfig& h = args->session.tracker.hypotheses;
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
  cmd->add_option("--hypothesis-margin", args->session.tracker.hypotheses.margin,
                  "A hypothesis replaces the lookup's blend only when its agreement beats the\n"
                  "blend's by more than this fraction of the region's glove pixels")->capture_default_str();
  cmd->add_option("--hypotheses-below", args->session.tracker.hypotheses.fitBelow,
                  "Fit the other hypotheses only when the blend's answer agrees with fewer than this\n"
                  "fraction of the region's glove pixels (1: every frame)")->capture_default_str();
  cmd->add_option("--hypothesis-rounds", args->session.tracker.hypotheses.rounds,
                  "IK rounds of each other hypothesis before its score; a winner gets the rest of\n"
                  "the IK's rounds (hypothesis_stage.h)")->capture_default_str();
  cmd->add_option("--hypothesis-cluster-share", args->session.tracker.hypotheses.clusterShare,
                  "Fit the other rotation group only when it holds more than this share of the\n"
                  "blend's weights (0: whenever the neighbours split)")->capture_default_str();
  cmd->add_option("--gate-max-growth", args->session.tracker.silhouetteGate.maxGrowth,
                  "The silhouette gate keeps at most this x the predicted area (silhouette_gate.h;\n"
                  "100: no cap)")->capture_default_str();
  cmd->add_option("--gate-release-confidence", args->session.tracker.gateReleaseConfidence,
                  "Gated frames below this lookup confidence count toward a release of the gate\n"
                  "(tracker.h; 0: never released)")->capture_default_str();
  cmd->add_option("--touch-cut-candidates", args->session.tracker.touchCut.candidates,
                  "On an ungated whole-frame search, the crop's same-colour components tried for removal\n"
                  "as an object touching the hand (touch_cut.h; 0: off)")->capture_default_str();
  cmd->add_flag("--static-camera", args->session.tracker.staticCamera.enabled,
                "Background subtraction for a static camera (§5.1; background_stage.h): the learnt scene is\n"
                "never glove, so a still glove-coloured object is not tracked (the desk appliance)");
  cmd->add_flag("--breakdown", args->breakdown,
                "Split each sequence's joint error into global rotation and finger angles, per finger\n"
                "and per finger DOF, for the tracked pose and for the prior q_p (before IK)");
  cmd->add_option("--strip", args->strip,
                  "Write <prefix>-<sequence>.png: six frames cropped around the glove (truth, estimate,\n"
                  "classified colours)");
  cmd->add_flag("--strip-frames", args->stripFrames, "The --strip pictures of whole frames instead");
  cmd->add_option("--overlay", args->overlay, "Write <prefix>-<sequence>.mp4: every frame with the tracked hand");
  cmd->add_option("--markdown", args->markdown, "Write the results table (Markdown) to this file");
  cmd->add_flag("--ablation", args->ablation,
                "Figures 6-7/6-10: run each sequence with NN only, + blending, + IK, + temporal,\n"
                "+ pose-assisted colour, + white balance, and print one table");
  cmd->add_option("--hands", args->hands, "1, or 2: the two-hand sequences (apart, crossing, touching, yoke,\n"
                                          "trackball) with --db2 for the other hand")->check(CLI::Range(1, 2))->capture_default_str();
  cmd->add_option("--db2", args->twoHands.secondDatabase, "--hands 2: the other hand's database (db build --hand right)");
  cmd->add_option("--garment2", args->twoHands.secondGarment,
                  "--hands 2: the other hand's garment (default: deploy/garments/glove20-right.garment)");
  cmd->add_option("--picture", args->twoHands.picture,
                  "--hands 2: write <prefix>-<sequence>.png, six whole frames with both hands' skeletons");
  cmd->add_option("--picture-frames", args->twoHands.pictureFrames,
                  "--hands 2: the frames of --picture (default: six spread over the sequence)")
      ->check(CLI::NonNegativeNumber)->delimiter(',');
  cmd->add_option("--challenge", args->twoHands.challenge,
                  "--hands 2: a lost hand looks at every glove each N frames (0: never; multi_hand_tracker.h)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  addStereoOptions(*cmd, args->stereo);
  args->sim.addTo(*cmd);
  cmd->callback([args, &exitCode] { exitCode = runEvaluate(*args); });
}

}  // namespace chromocap::cli
