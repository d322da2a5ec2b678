#include "sequence_run.h"

#include "chromocap/pose_math.h"

#include <cstdio>
#include <optional>
#include <string>

namespace chromocap::eval {

namespace {
constexpr Rgb kTruthColour{255, 255, 255};
constexpr Rgb kEstimateColour{40, 255, 60};
constexpr Rgb kLostColour{255, 60, 40};

RgbImage makeStrip(const RunOptions& options, const HandTileRenderer* tiles, const CameraIntrinsics& camera) {
  const int n = options.stripTiles;
  if (tiles == nullptr) return RgbImage(n * camera.width / 2, camera.height);
  const int columns = std::min(n, kStripColumns), rows = (n + kStripColumns - 1) / kStripColumns;
  return RgbImage(columns * tiles->tileWidth() + (columns - 1) * kStripGap,
                  rows * tiles->tileHeight() + (rows - 1) * kStripGap);
}

void placeTile(RgbImage& strip, const RgbImage& tile, int index) {
  const int x0 = (index % kStripColumns) * (tile.width() + kStripGap);
  const int y0 = (index / kStripColumns) * (tile.height() + kStripGap);
  for (int y = 0; y < tile.height() && y0 + y < strip.height(); ++y)
    for (int x = 0; x < tile.width() && x0 + x < strip.width(); ++x)
      std::copy_n(tile.view().pixel(x, y), 3, strip.pixel(x0 + x, y0 + y));
}

}  // namespace

SequenceRunner::SequenceRunner(const HandModel& model, const Garment& garment,
                               const CameraIntrinsics& camera)
    : model_(model), garment_(garment), overlay_(model, garment, camera) {}

SequenceRun SequenceRunner::run(Tracker& tracker, SimulatedFrameSource& source,
                                const RunOptions& options) {
  SequenceRun run;
  tracker.reset();  // each sequence starts as a new session would: no history, no search region
  const CameraIntrinsics& camera = tracker.camera();
  const int tiles = options.stripTiles;
  std::optional<HandTileRenderer> tileRenderer;
  if (tiles > 0 && options.stripStyle == StripStyle::kHandCrops)
    tileRenderer.emplace(model_, garment_, camera, options.panel);
  if (tiles > 0) run.strip = makeStrip(options, tileRenderer ? &*tileRenderer : nullptr, camera);
  const int tileEvery = std::max(1, source.frameCount() / std::max(1, tiles));
  const int total = source.frameCount();
  Frame frame;
  for (int i = 0; source.next(frame, 0) == 0; ++i) {
    const sim::SimulatedFrame& simulated = source.current();
    const TrackedPose pose = tracker.track(frame);
    if (options.onPose) options.onPose(pose);
    FrameRecord r;
    r.found = pose.found;
    r.confidence = pose.confidence;
    r.estimate = pose.pose;
    r.truth = simulated.truth.pose;
    r.estimate3 = pose.joints3;
    r.truth3 = simulated.truth.joints3;
    r.estimate2 = pose.joints2;
    r.truth2 = simulated.truth.joints2;
    r.box = pose.box;
    r.distractorContact = simulated.truth.distractorContact;
    r.times = tracker.diagnostics().times;
    const float error = pose.found ? rootRelativeJointError(r.estimate3, r.truth3) : 0.0f;
    if (options.perFrame) {
      char line[320];
      const TrackerDiagnostics& d = tracker.diagnostics();
      char search[32] = "region";  // whole-frame searches say which §5.1 mode was kept
      if (d.fullFrame) std::snprintf(search, sizeof search, "full, mode %d", d.locatorMode);
      char gate[96] = "";  // what the silhouette gate and the touching-object cut removed
      const int used = d.gateCut > 0 ? std::snprintf(gate, sizeof gate, ", gate cut %d px%s", d.gateCut,
                                                     d.gateLimited ? " (capped)" : "")
                                     : 0;
      if (d.touchCut > 0 || d.releaseTried)
        std::snprintf(gate + used, sizeof gate - static_cast<std::size_t>(used), "%s%s%s",
                      d.touchCut > 0 ? ", touching object cut" : "", d.releaseTried ? ", release tried" : "",
                      d.gateReleased ? " and taken" : "");
      if (pose.found)
        std::snprintf(line, sizeof line,
                      "%s frame %4d  joint error %6.1f mm  keypoints %6.1f px  conf %.2f  %6.2f ms  "
                      "box %4.0f %4.0f %4.0f%s  %s%s\n",
                      source.name().c_str(), i, error, keypointError(r.estimate2, r.truth2),
                      pose.confidence, static_cast<double>(r.times.total) * 1e-6,
                      static_cast<double>(d.crop.centreX), static_cast<double>(d.crop.centreY),
                      static_cast<double>(2.0f * d.crop.halfSize),
                      boxHoldsHand(r.box, r.truth2) ? "" : " off the hand", search, gate);
      else
        std::snprintf(line, sizeof line, "%s frame %4d  no glove\n", source.name().c_str(), i);
      *options.perFrame << line << std::flush;
    }
    if (tiles > 0 && total > 0 && i % tileEvery == 0 && i / tileEvery < tiles) {
      if (tileRenderer) {
        TileFrame tf;
        tf.image = &simulated.image;
        tf.index = simulated.index;
        tf.truth = &simulated.truth.joints2;
        tf.pose = &pose;
        tf.errorMm = error;
        tf.classified = tracker.classified();
        tf.region = tracker.diagnostics().region;
        placeTile(run.strip, tileRenderer->render(tf), i / tileEvery);
      } else {
        addFrameTile(run, i / tileEvery, simulated, pose, error);
      }
    }
    if (options.overlayFrame && run.overlayStatus)
      run.overlayStatus = options.overlayFrame(overlayFrame(simulated, pose, error));
    run.records.push_back(r);
    run.poses.push_back(pose);
  }
  // Baseline: the sequence's mean pose, answered for every frame.
  std::vector<HandPose> truths;
  for (const auto& r : run.records) truths.push_back(r.truth);
  std::vector<float> weights(truths.size(), truths.empty() ? 0.0f : 1.0f / static_cast<float>(truths.size()));
  Joints3 meanJoints{};
  if (!truths.empty()) model_.forwardKinematics(blendPoses(truths, weights), meanJoints);
  run.metrics = summarise(source.name(), run.records, meanJoints);
  return run;
}

RgbImage SequenceRunner::overlayFrame(const sim::SimulatedFrame& frame, const TrackedPose& pose,
                                      float errorMm) {
  RgbImage picture = frame.image;
  char label[64];
  if (pose.found) {
    overlay_.draw(picture, pose.pose);
    drawSkeleton(picture, frame.truth.joints2, kTruthColour);
    drawSkeleton(picture, pose.joints2, kEstimateColour);
    std::snprintf(label, sizeof label, "FRAME %d  EST %.1f MM", frame.index, static_cast<double>(errorMm));
    drawLabel(picture, 8, 8, label, kEstimateColour, 2);
  } else {
    drawSkeleton(picture, frame.truth.joints2, kTruthColour);
    std::snprintf(label, sizeof label, "FRAME %d  NO GLOVE", frame.index);
    drawLabel(picture, 8, 8, label, kLostColour, 2);
  }
  return picture;
}

void SequenceRunner::addFrameTile(SequenceRun& run, int tile, const sim::SimulatedFrame& frame,
                             const TrackedPose& pose, float errorMm) {
  RgbImage truth = frame.image;
  drawSkeleton(truth, frame.truth.joints2, kTruthColour);
  drawLabel(truth, 8, 8, ("TRUTH " + std::to_string(frame.index)).c_str(), kTruthColour, 3);
  RgbImage estimate = frame.image;
  if (pose.found) {
    overlay_.draw(estimate, pose.pose);
    drawSkeleton(estimate, pose.joints2, kEstimateColour);
    char label[64];
    std::snprintf(label, sizeof label, "EST %.0f MM", static_cast<double>(errorMm));
    drawLabel(estimate, 8, 8, label, kEstimateColour, 3);
  } else {
    drawLabel(estimate, 8, 8, "NO GLOVE", kLostColour, 3);
  }
  const int w = truth.width() / 2, h = truth.height() / 2;
  pasteShrunk(run.strip, truth, tile * w, 0, 2);
  pasteShrunk(run.strip, estimate, tile * w, h, 2);
}

}  // namespace chromocap::eval
