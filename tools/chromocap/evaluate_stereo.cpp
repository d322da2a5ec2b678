// chromocap evaluate --stereo (evaluate_stereo.h).
#include "evaluate_stereo.h"

#include "assets.h"
#include "profile_file.h"
#include "stereo_config.h"
#include "stereo_run.h"

#include "chromocap/platform/png_file.h"
#include "chromocap/stereo_rig.h"
#include "chromocap/stereo_tracker.h"

#include <cstdio>
#include <iostream>
#include <sstream>

namespace chromocap::cli {

namespace {

std::string stereoTable(const std::vector<eval::StereoSequenceMetrics>& all) {
  std::ostringstream out;
  out << "| sequence | offset ms | frames | found: camera 1 / camera 2 / stereo | wrist depth error mm, "
         "1 camera (mean / median) | 2 cameras (mean / median) | 3-D wrist error mm, 1 / 2 | "
         "joint error mm (root-relative), 1 / 2 | wrist speed mm/frame | ms per pair |\n"
         "|---|---|---|---|---|---|---|---|---|---|\n";
  char line[512];
  double monoDepth = 0, stereoDepth = 0, monoJoint = 0, stereoJoint = 0;
  for (const auto& m : all) {
    std::snprintf(line, sizeof line,
                  "| %s | %.0f | %d | %d / %d / %d | %.1f / %.1f | %.1f / %.1f | %.1f / %.1f | %.1f / %.1f | %.1f | %.1f |\n",
                  m.name.c_str(), m.offsetMs, m.frames, m.monoFound, m.secondFound, m.stereoFound,
                  m.mono.wristDepthMm, m.mono.wristDepthMedianMm, m.stereo.wristDepthMm,
                  m.stereo.wristDepthMedianMm, m.mono.wristMm, m.stereo.wristMm, m.mono.jointMm,
                  m.stereo.jointMm, m.wristSpeedMm, m.medianTrackMs);
    out << line;
    monoDepth += m.mono.wristDepthMm;
    stereoDepth += m.stereo.wristDepthMm;
    monoJoint += m.mono.jointMm;
    stereoJoint += m.stereo.jointMm;
  }
  const double n = all.empty() ? 1.0 : static_cast<double>(all.size());
  std::snprintf(line, sizeof line, "| mean | | | | %.1f | %.1f | | %.1f / %.1f | | |\n", monoDepth / n,
                stereoDepth / n, monoJoint / n, stereoJoint / n);
  out << line;
  return out.str();
}

Result<StereoCamera> chooseRig(const StereoEvaluateOptions& o, const CameraIntrinsics& camera) {
  if (o.profile.empty()) return convergentStereoRig(camera, o.baselineMm);
  Result<CalibrationProfile> p = eval::loadProfile(o.profile);
  if (!p) return p.status();
  return stereoRigFromProfile(*p, o.profile);
}

}  // namespace

void addStereoOptions(CLI::App& command, StereoEvaluateOptions& o) {
  command.add_flag("--stereo", o.enabled,
                   "§8.2.1: track every sequence with two cameras and compare the wrist depth and joint\n"
                   "errors of one camera and two (the rig: the --profile's stereo extrinsics, else a\n"
                   "simulated one --baseline-mm to the right, turned toward the workspace)");
  command.add_option("--stereo-offset-ms", o.offsetsMs,
                     "With --stereo: camera 2's frames this many ms after camera 1's (0..30; a list, e.g. 0,15,30,\n"
                     "runs each)")
      ->delimiter(',')->capture_default_str();
  command.add_option("--baseline-mm", o.baselineMm, "With --stereo and no profile: the simulated rig's baseline")
      ->check(CLI::Range(20.0, 2000.0))->capture_default_str();
  command.add_option("--stereo-rounds", o.rounds,
                     "With --stereo: two-view solves per pair (1: on each view's own constraints only; each\n"
                     "further round renders the answer in both cameras and corresponds afresh)")
      ->check(CLI::Range(1, 5))->capture_default_str();
  command.add_flag("!--no-offset-compensation", o.compensateOffset,
                   "With --stereo: ignore the time offset in the solve (camera 2's constraints at camera 1's time)");
}

int runStereoEvaluate(eval::Session& s, const StereoEvaluateOptions& o, const std::vector<std::string>& sequences,
                      const SimOptions& sim, bool perFrame, const std::string& picturePrefix,
                      const std::string& markdown, const std::string& database) {
  const CameraIntrinsics camera = s.tracker->camera();
  Result<StereoCamera> rig = chooseRig(o, camera);
  if (!rig) {
    std::cerr << "chromocap evaluate --stereo: " << rig.message() << "\n";
    return 2;
  }
  for (double offset : o.offsetsMs)
    if (Status st = sim::validateStereoOffset(offset); !st) {
      std::cerr << "chromocap evaluate --stereo: " << st.message() << "\n";
      return 2;
    }
  const StereoTrackerConfig config = eval::stereoConfigFrom(s.tracker->config(), o.rounds, o.compensateOffset);
  Result<std::unique_ptr<StereoTracker>> tracker =
      StereoTracker::create(config, s.database.view(), s.model, s.colours, s.garment, camera, *rig);
  if (!tracker) {
    std::cerr << "chromocap evaluate --stereo: " << tracker.message() << "\n";
    return 2;
  }
  StereoTracker& t = **tracker;
  eval::StereoSequenceRunner runner(s.model, s.garment);
  std::vector<eval::StereoSequenceMetrics> all;
  for (const std::string& name : sequences) {
    Result<poses::Sequence> seq = sim.sequence(name);
    if (!seq) {
      std::cerr << "chromocap evaluate: " << seq.message() << "\n";
      return 2;
    }
    for (double offset : o.offsetsMs) {
      sim::SimulationConfig first = sim.config();
      first.camera = camera;
      sim::StereoFrameSimulator simulator(s.model, s.garment, first, *rig, offset * 1e-3);
      if (s.whiteBalance)
        for (int v = 0; v < kStereoViewCount; ++v) t.view(v).setWhiteBalance(*s.whiteBalance);
      eval::StereoRunOptions options;
      options.perFrame = perFrame;
      options.pictureFrames = picturePrefix.empty() ? 0 : 2;
      eval::StereoSequenceRun run = runner.run(t, simulator, *seq, options);
      all.push_back(run.metrics);
      std::cerr << "stereo: " << seq->name() << " at +" << offset << " ms done\n";
      if (!picturePrefix.empty()) {
        char suffix[64];
        std::snprintf(suffix, sizeof suffix, "-%s-%.0fms.png", seq->name().c_str(), offset);
        const std::string path = picturePrefix + suffix;
        if (Status st = platform::writePng(path, run.picture.view()); !st) {
          std::cerr << "chromocap evaluate: " << st.message() << "\n";
          return 1;
        }
        std::cerr << "wrote " << path << "\n";
      }
    }
  }
  const StereoCamera& r = *rig;
  char head[256];
  std::snprintf(head, sizeof head, "baseline %.0f mm, offset compensation %s, %d round%s", r.translation.norm(),
                o.compensateOffset ? "on" : "off", o.rounds, o.rounds == 1 ? "" : "s");
  const std::string text = stereoTable(all);
  std::cout << "database " << database << " (" << s.database.view().size() << " entries), seed " << sim.seed
            << ", background " << sim.background << ", " << head << "\n" << text;
  if (!markdown.empty())
    if (Status st = eval::writeTextFile(markdown, text); !st) {
      std::cerr << "chromocap evaluate: " << st.message() << "\n";
      return 1;
    }
  return 0;
}

}  // namespace chromocap::cli
