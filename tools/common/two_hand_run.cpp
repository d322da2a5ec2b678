#include "two_hand_run.h"

#include "overlay.h"

#include "chromocap/pose_math.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace chromocap::eval {
namespace {

constexpr Rgb kTruth{255, 255, 255};
constexpr std::array<Rgb, 2> kEstimate{{{40, 220, 60}, {255, 140, 0}}};  // hand 0 green, hand 1 orange

float meanDistance(const Joints2& a, const Joints2& b) { return keypointError(a, b); }

Joints3 meanPoseJoints(const HandModel& model, const std::vector<FrameRecord>& records) {
  std::vector<HandPose> truths;
  for (const auto& r : records) truths.push_back(r.truth);
  Joints3 j = zeroJoints<Joints3>();
  if (truths.empty()) return j;
  std::vector<float> weights(truths.size(), 1.0f / static_cast<float>(truths.size()));
  model.forwardKinematics(blendPoses(truths, weights), j);
  return j;
}

RgbImage annotated(const sim::TwoHandFrame& frame, const std::array<TrackedPose, 2>& poses) {
  RgbImage picture = frame.image;
  for (int h = 0; h < 2; ++h) {
    const auto k = static_cast<std::size_t>(h);
    drawSkeleton(picture, frame.truth[k].joints2, kTruth);
    if (poses[k].found) drawSkeleton(picture, poses[k].joints2, kEstimate[k]);
  }
  char label[48];
  std::snprintf(label, sizeof label, "FRAME %d", frame.index);
  drawLabel(picture, 8, 8, label, kTruth);
  return picture;
}

}  // namespace

TwoHandRun runTwoHands(MultiHandTracker& tracker, sim::TwoHandSimulator& simulator,
                       const poses::TwoHandSequence& sequence,
                       const std::array<const HandModel*, 2>& models, const TwoHandRunOptions& options) {
  TwoHandRun run;
  tracker.reset();
  TwoHandMetrics& m = run.metrics;
  m.name = sequence.name();
  m.frames = sequence.frameCount();
  std::array<std::vector<FrameRecord>, 2> records;
  std::vector<std::uint64_t> frameNs;
  const std::vector<int>& chosen = options.pictureFrames;
  const int tiles = options.pictureTiles > 0 && !chosen.empty() ? static_cast<int>(chosen.size()) : options.pictureTiles;
  const int w = simulator.config().camera.width, h = simulator.config().camera.height;
  if (tiles > 0) run.picture = RgbImage(tiles * (w / 2), h / 2);
  for (int i = 0; i < sequence.frameCount(); ++i) {
    const sim::TwoHandFrame simulated = simulator.render(sequence, i);
    Frame frame{simulated.image.view(), static_cast<std::uint64_t>(i),
                static_cast<std::uint64_t>(simulated.timeSeconds * 1e9)};
    std::array<TrackedPose, 2> poses;
    tracker.track(frame, poses);
    std::uint64_t ns = 0;
    for (int hand = 0; hand < 2; ++hand) {
      const auto k = static_cast<std::size_t>(hand);
      const TrackedPose& p = poses[k];
      ns += tracker.tracker(hand).diagnostics().times.total;
      if (tracker.yielded(hand)) ++m.yielded[k];
      FrameRecord r;
      r.found = p.found;
      r.confidence = p.confidence;
      r.estimate = p.pose;
      r.truth = simulated.truth[k].pose;
      r.estimate3 = p.joints3;
      r.truth3 = simulated.truth[k].joints3;
      r.estimate2 = p.joints2;
      r.truth2 = simulated.truth[k].joints2;
      r.times = tracker.tracker(hand).diagnostics().times;
      records[k].push_back(r);
      if (p.found)
        m.worstJointErrorMm[k] = std::max(m.worstJointErrorMm[k],
                                          static_cast<double>(rootRelativeJointError(p.joints3, simulated.truth[k].joints3)));
      if (p.found && meanDistance(p.joints2, simulated.truth[k].joints2) <
                         meanDistance(p.joints2, simulated.truth[1 - k].joints2))
        ++m.identityKept[k];
    }
    frameNs.push_back(ns);
    if (options.perFrame) {
      char line[256];
      int at = std::snprintf(line, sizeof line, "%s frame %4d", m.name.c_str(), i);
      for (int hand = 0; hand < 2; ++hand) {
        const auto k = static_cast<std::size_t>(hand);
        const TrackedPose& p = poses[k];
        at += p.found ? std::snprintf(line + at, sizeof line - static_cast<std::size_t>(at),
                                      "  %s %6.1f mm %6.1f px (other %6.1f px) conf %.2f",
                                      toString(p.hand), rootRelativeJointError(p.joints3, simulated.truth[k].joints3),
                                      keypointError(p.joints2, simulated.truth[k].joints2),
                                      keypointError(p.joints2, simulated.truth[1 - k].joints2), p.confidence)
                      : std::snprintf(line + at, sizeof line - static_cast<std::size_t>(at), "  %s no glove%36s",
                                      toString(p.hand), "");
      }
      *options.perFrame << line << "\n" << std::flush;
    }
    const int n = sequence.frameCount();
    if (tiles > 0 && !chosen.empty()) {
      for (std::size_t t = 0; t < chosen.size(); ++t)
        if (chosen[t] == i) pasteShrunk(run.picture, annotated(simulated, poses), static_cast<int>(t) * (w / 2), 0, 2);
    } else if (tiles > 0 && n > 0) {
      const int every = std::max(1, n / tiles);
      if ((i - every / 2) % every == 0 && (i - every / 2) / every < tiles && i >= every / 2)
        pasteShrunk(run.picture, annotated(simulated, poses), ((i - every / 2) / every) * (w / 2), 0, 2);
    }
    run.poses.push_back(poses);
  }
  for (int hand = 0; hand < 2; ++hand) {
    const auto k = static_cast<std::size_t>(hand);
    m.hands[k] = summarise(m.name + " " + toString(models[k]->side()), records[k], meanPoseJoints(*models[k], records[k]));
  }
  if (!frameNs.empty()) {
    std::nth_element(frameNs.begin(), frameNs.begin() + static_cast<std::ptrdiff_t>(frameNs.size() / 2), frameNs.end());
    m.medianFrameNs = frameNs[frameNs.size() / 2];
  }
  return run;
}

std::string twoHandTable(const std::vector<TwoHandMetrics>& all) {
  std::ostringstream out;
  out << "| sequence | hand | frames | tracked | identity kept | yielded | joint error mm (mean / median) | "
         "worst frame mm | mean-pose baseline mm | 2-D error px | both hands ms (median) |\n"
         "|---|---|---|---|---|---|---|---|---|---|---|\n";
  char line[384];
  for (const auto& m : all)
    for (int h = 0; h < 2; ++h) {
      const SequenceMetrics& s = m.hands[static_cast<std::size_t>(h)];
      std::snprintf(line, sizeof line, "| %s | %d | %d | %d | %.1f%% | %d | %.1f / %.1f | %.1f | %.1f | %.1f | %.2f |\n",
                    m.name.c_str(), h, s.frames, s.found, 100.0 * m.identityRate(h), m.yielded[static_cast<std::size_t>(h)],
                    s.jointErrorMm, s.jointErrorMedianMm, m.worstJointErrorMm[static_cast<std::size_t>(h)],
                    s.meanPoseErrorMm, s.keypointErrorPx,
                    static_cast<double>(m.medianFrameNs) * 1e-6);
      out << line;
    }
  return out.str();
}

}  // namespace chromocap::eval
