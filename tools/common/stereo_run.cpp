#include "stereo_run.h"

#include "metrics.h"
#include "overlay.h"

#include "chromocap/stereo_rig.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

namespace chromocap::eval {

namespace {

constexpr Rgb kTruthColour{255, 255, 255};
constexpr Rgb kStereoColour{40, 255, 60};
constexpr Rgb kMonoColour{255, 150, 30};
constexpr Rgb kLostColour{255, 60, 40};
constexpr int kGap = 8;

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

Joints2 projectJoints(const CameraIntrinsics& camera, const Joints3& joints) {
  Joints2 out = zeroJoints<Joints2>();
  for (std::size_t j = 0; j < joints.size(); ++j)
    if (joints[j].z() > 1.0f) out[j] = camera.project(joints[j].cast<double>()).cast<float>();
  return out;
}

void paste(RgbImage& picture, const RgbImage& panel, int x0, int y0) {
  for (int y = 0; y < panel.height() && y0 + y < picture.height(); ++y)
    std::copy_n(panel.view().pixel(0, y), 3 * std::min(panel.width(), picture.width() - x0),
                picture.pixel(x0, y0 + y));
}

// One row of the picture: camera 1 with the stereo estimate drawn (hand and skeleton) and the
// single-camera skeleton, camera 2 with the stereo estimate moved into its frame and camera 2's
// own single-camera skeleton; the truth thin and white in both.
class PairPainter {
 public:
  PairPainter(const HandModel& model, const Garment& garment, const StereoCamera& rig,
              const CameraIntrinsics& first)
      : model_(model), rig_(rig), first_(first),
        overlay1_(model, garment, first), overlay2_(model, garment, rig.camera) {}

  void paint(RgbImage& picture, int row, const sim::StereoSimulatedFrame& frame, const TrackedPose& stereo,
             const TrackedPose& mono1, const TrackedPose& mono2, const StereoFrameErrors* e1,
             const StereoFrameErrors* e2) {
    RgbImage a = frame.first.image, b = frame.second.image;
    char label[96];
    if (stereo.found) {
      overlay1_.draw(a, stereo.pose);
      const HandPose inSecond = poseInSecondCamera(rig_, stereo.pose);
      overlay2_.draw(b, inSecond);
      Joints3 j2;
      model_.forwardKinematics(inSecond, j2);
      drawSkeleton(b, projectJoints(rig_.camera, j2), kStereoColour);
    }
    drawSkeleton(a, frame.first.truth.joints2, kTruthColour);
    drawSkeleton(b, frame.second.truth.joints2, kTruthColour);
    if (mono1.found) drawSkeleton(a, mono1.joints2, kMonoColour);
    if (mono2.found) drawSkeleton(b, mono2.joints2, kMonoColour);
    if (stereo.found) drawSkeleton(a, stereo.joints2, kStereoColour);
    std::snprintf(label, sizeof label, "CAMERA 1  FRAME %d", frame.first.index);
    drawLabel(a, 8, 8, label, kTruthColour, 2);
    if (e1 && e2) {
      std::snprintf(label, sizeof label, "DEPTH ERROR 1 CAMERA %.0f MM", static_cast<double>(e1->wristDepthMm));
      drawLabel(a, 8, 30, label, kMonoColour, 2);
      std::snprintf(label, sizeof label, "DEPTH ERROR 2 CAMERAS %.0f MM", static_cast<double>(e2->wristDepthMm));
      drawLabel(a, 8, 52, label, kStereoColour, 2);
    } else {
      drawLabel(a, 8, 30, "NO GLOVE IN CAMERA 1", kLostColour, 2);
    }
    std::snprintf(label, sizeof label, "CAMERA 2  +%.0f MS", frame.offsetSeconds * 1e3);
    drawLabel(b, 8, 8, label, kTruthColour, 2);
    if (!mono2.found) drawLabel(b, 8, 30, "NO GLOVE IN CAMERA 2", kLostColour, 2);
    const int y0 = row * (first_.height + kGap);
    paste(picture, a, 0, y0);
    paste(picture, b, first_.width + kGap, y0);
  }

 private:
  const HandModel& model_;
  StereoCamera rig_;
  CameraIntrinsics first_;
  HandOverlay overlay1_, overlay2_;
};

}  // namespace

StereoFrameErrors stereoFrameErrors(const Joints3& estimate, const Joints3& truth) {
  StereoFrameErrors e;
  e.wristDepthMm = std::abs(estimate[0].z() - truth[0].z());
  e.wristMm = (estimate[0] - truth[0]).norm();
  e.jointMm = rootRelativeJointError(estimate, truth);
  return e;
}

StereoErrorSummary summariseStereoErrors(const std::vector<StereoFrameErrors>& frames) {
  StereoErrorSummary s;
  if (frames.empty()) return s;
  std::vector<double> depth;
  for (const StereoFrameErrors& f : frames) {
    s.wristDepthMm += f.wristDepthMm;
    s.wristMm += f.wristMm;
    s.jointMm += f.jointMm;
    depth.push_back(f.wristDepthMm);
  }
  const double n = static_cast<double>(frames.size());
  s.wristDepthMm /= n;
  s.wristMm /= n;
  s.jointMm /= n;
  s.wristDepthMedianMm = median(std::move(depth));
  return s;
}

StereoSequenceRunner::StereoSequenceRunner(const HandModel& model, const Garment& garment)
    : model_(model), garment_(garment) {}

StereoSequenceRun StereoSequenceRunner::run(StereoTracker& tracker, sim::StereoFrameSimulator& simulator,
                                            const poses::Sequence& sequence, const StereoRunOptions& options) {
  StereoSequenceRun run;
  StereoSequenceMetrics& m = run.metrics;
  m.name = sequence.name();
  m.offsetMs = simulator.offsetSeconds() * 1e3;
  tracker.reset();
  const CameraIntrinsics& first = tracker.camera();
  const int total = sequence.frameCount();
  const int shown = std::min(options.pictureFrames, total);
  std::optional<PairPainter> painter;
  if (shown > 0) {
    painter.emplace(model_, garment_, simulator.rig(), first);
    run.picture = RgbImage(first.width + kGap + simulator.rig().camera.width,
                           shown * first.height + (shown - 1) * kGap);
  }
  const int every = shown > 0 ? std::max(1, total / shown) : total + 1;
  const double framePeriodNs = 1e9 / static_cast<double>(sequence.fps());
  const auto offsetNs = static_cast<std::int64_t>(std::llround(simulator.offsetSeconds() * 1e9));
  std::vector<double> times;
  std::optional<Vec3f> lastWrist;
  for (int i = 0; i < total; ++i) {
    const sim::StereoSimulatedFrame pair = simulator.render(sequence, i);
    if (lastWrist) m.wristSpeedMm += (pair.first.truth.joints3[0] - *lastWrist).norm();
    lastWrist = pair.first.truth.joints3[0];
    Frame a{pair.first.image.view(), static_cast<std::uint64_t>(i),
            static_cast<std::uint64_t>(std::llround(i * framePeriodNs))};
    Frame b{pair.second.image.view(), static_cast<std::uint64_t>(i),
            static_cast<std::uint64_t>(static_cast<std::int64_t>(a.timestampNs) + offsetNs)};
    const auto t0 = std::chrono::steady_clock::now();
    const TrackedPose stereo = tracker.track(a, b, offsetNs);
    times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    const TrackedPose& mono = tracker.viewPose(0);
    ++m.frames;
    m.monoFound += mono.found ? 1 : 0;
    m.secondFound += tracker.viewPose(1).found ? 1 : 0;
    m.stereoFound += stereo.found ? 1 : 0;
    const bool compared = mono.found && stereo.found;
    if (compared) {
      ++m.compared;
      run.mono.push_back(stereoFrameErrors(mono.joints3, pair.first.truth.joints3));
      run.stereo.push_back(stereoFrameErrors(stereo.joints3, pair.first.truth.joints3));
    }
    if (options.perFrame) {
      if (compared)
        std::printf("%s +%.0f ms frame %4d  wrist depth error %6.1f mm (1 camera) %6.1f mm (2 cameras)  "
                    "joint error %5.1f / %5.1f mm  prior from camera %d%s  constraints %d + %d, rms %.1f px\n",
                    m.name.c_str(), m.offsetMs, i, static_cast<double>(run.mono.back().wristDepthMm),
                    static_cast<double>(run.stereo.back().wristDepthMm),
                    static_cast<double>(run.mono.back().jointMm), static_cast<double>(run.stereo.back().jointMm),
                    tracker.diagnostics().priorView + 1, tracker.diagnostics().used[1] ? "" : ", camera 2 unused",
                    tracker.diagnostics().constraints[0], tracker.diagnostics().constraints[1],
                    tracker.diagnostics().ik.finalRmsPx);
      else
        std::printf("%s +%.0f ms frame %4d  %s\n", m.name.c_str(), m.offsetMs, i,
                    stereo.found ? "no glove in camera 1" : "no glove");
    }
    if (painter && i % every == 0 && i / every < shown)
      painter->paint(run.picture, i / every, pair, stereo, mono, tracker.viewPose(1),
                     compared ? &run.mono.back() : nullptr, compared ? &run.stereo.back() : nullptr);
  }
  m.mono = summariseStereoErrors(run.mono);
  m.stereo = summariseStereoErrors(run.stereo);
  m.medianTrackMs = median(times);
  if (total > 1) m.wristSpeedMm /= total - 1;
  return run;
}

}  // namespace chromocap::eval
