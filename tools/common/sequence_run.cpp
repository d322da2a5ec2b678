#include "sequence_run.h"

#include "chromocap/pose_math.h"

#include <cstdio>
#include <string>

namespace chromocap::eval {

namespace {
constexpr Rgb kTruthColour{255, 255, 255};
constexpr Rgb kEstimateColour{40, 255, 60};
constexpr Rgb kLostColour{255, 60, 40};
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
  if (tiles > 0) run.strip = RgbImage(tiles * camera.width / 2, camera.height);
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
    r.times = tracker.diagnostics().times;
    const float error = pose.found ? rootRelativeJointError(r.estimate3, r.truth3) : 0.0f;
    if (options.perFrame) {
      char line[256];
      if (pose.found)
        std::snprintf(line, sizeof line,
                      "%s frame %4d  joint error %6.1f mm  keypoints %6.1f px  conf %.2f  %6.2f ms\n",
                      source.name().c_str(), i, error, keypointError(r.estimate2, r.truth2),
                      pose.confidence, static_cast<double>(r.times.total) * 1e-6);
      else
        std::snprintf(line, sizeof line, "%s frame %4d  no glove\n", source.name().c_str(), i);
      *options.perFrame << line << std::flush;
    }
    if (tiles > 0 && total > 0 && i % std::max(1, total / tiles) == 0 && i / std::max(1, total / tiles) < tiles)
      addTile(run, i / std::max(1, total / tiles), simulated, pose, error);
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

void SequenceRunner::addTile(SequenceRun& run, int tile, const sim::SimulatedFrame& frame,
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
