// The tracker's frame cost (issue 8: "<= 4 ms including IK" on one core, 640x480, 100k entries):
// simulated frames of the built-in sequences are rendered first, then tracked, and the median
// and 90th percentile of each stage and of the whole track() are printed, with the stages
// switched as `chromocap evaluate --ablation` does. Only Tracker::track() is timed; the simulator
// is not. Each sequence starts from a reset tracker (a whole-frame search, no history), as a
// session would. Run it pinned to one core: `taskset -c 1 tracker_frame --db ...`. Stages are
// timed in the thread's CPU time (--wall: wall clock), so that other processes on a shared
// machine do not count; the two agree on an idle one.
//
// --write-frames / --write-colours save the frames and the colour model for tracker_count, the
// core-only driver that counts instructions per frame under qemu-user (bench/CMakeLists.txt).
//
//   tracker_frame --db hand.chromodb [--sequence all|NAME] [--frames 60] [--seed 1] [--no-ik]
//                 [--no-region] [--no-locate] [--clutter] [--wall] [--write-frames F] [--write-colours F]
//                 [any tracker flag of `chromocap evaluate`: tools/common/tracker_options.h]
#include "assets.h"
#include "frame_file.h"
#include "session.h"
#include "sequence.h"
#include "sim_source.h"
#include "stage_stats.h"
#include "tracker_options.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <map>
#include <vector>

namespace chromocap {
namespace {

using bench::percentile;
using bench::ThreadCpuClock;

struct Clip {
  std::string name;
  std::size_t first = 0, count = 0;  // frames[first, first + count)
};

int run(int argc, char** argv) {
  CLI::App app{"tracker_frame: median and p90 time per stage of Tracker::track()"};
  eval::SessionOptions options;
  std::string sequence = "all", framesOut, coloursOut;
  int frames = 60;
  std::uint64_t seed = 1;
  bool noIk = false, noRegion = false, noLocate = false, wall = false, clutter = false;
  app.add_option("--db", options.database, "Pose database")->required();
  app.add_option("--sequence", sequence, "Simulated sequence, or all of them in turn");
  app.add_option("--frames", frames, "Frames per sequence")->check(CLI::PositiveNumber);
  app.add_option("--seed", seed, "Sequence seed");
  app.add_flag("--no-ik", noIk, "Without IK, pose-assisted colour and white balance");
  app.add_flag("--no-region", noRegion, "Classify the whole frame every frame");
  app.add_flag("--no-locate", noLocate, "Without the §5.1 localisation");
  app.add_flag("--clutter", clutter,
               "Colourful background and glove-coloured distractors (Figure 5-3): the frames where the "
               "touch cut and the gate's release trial run");
  eval::addTrackerOptions(app, options.tracker);
  app.add_flag("--wall", wall, "Time with the wall clock instead of the thread's CPU time");
  app.add_option("--write-frames", framesOut, "Also write the frames (for tracker_count)");
  app.add_option("--write-colours", coloursOut, "Also write the session's colour model (for tracker_count)");
  CLI11_PARSE(app, argc, argv);
  if (noIk) options.tracker.stages.ik = options.tracker.stages.whiteBalance = false;
  options.tracker.stages.region = !noRegion;
  options.tracker.stages.localise = !noLocate;
  Result<std::unique_ptr<eval::Session>> session = eval::openSession(options);
  if (!session) {
    std::fprintf(stderr, "tracker_frame: %s\n", session.message().c_str());
    return 2;
  }
  eval::Session& s = **session;
  const ThreadCpuClock cpuClock;
  if (!wall) {
    Result<std::unique_ptr<Tracker>> t = Tracker::create(s.tracker->config(), s.database.view(), s.model,
                                                         s.colours, s.garment, s.tracker->camera(), &cpuClock);
    if (!t) {
      std::fprintf(stderr, "tracker_frame: %s\n", t.message().c_str());
      return 2;
    }
    s.tracker = std::move(t.value());
    if (s.whiteBalance) s.tracker->setWhiteBalance(*s.whiteBalance);
  }

  const std::vector<std::string> names =
      sequence == "all" ? poses::Sequence::names() : std::vector<std::string>{sequence};
  std::vector<RgbImage> images;
  std::vector<Clip> clips;
  for (const std::string& name : names) {
    Result<poses::Sequence> seq = poses::Sequence::make(name, frames, seed);
    if (!seq) {
      std::fprintf(stderr, "tracker_frame: --sequence: %s\n", seq.message().c_str());
      return 2;
    }
    sim::SimulationConfig scene;
    if (clutter) {
      scene.background = sim::SimulationConfig::Background::Colourful;
      scene.distractors = true;
    }
    eval::SimulatedFrameSource source(s.model, s.garment, scene, std::move(seq.value()));
    clips.push_back({name, images.size(), 0});
    Frame f;
    while (source.next(f, 0) == 0) images.push_back(source.current().image);
    clips.back().count = images.size() - clips.back().first;
  }
  if (!framesOut.empty() && !bench::writeFrameFile(framesOut, images)) return 1;
  if (!coloursOut.empty()) {
    if (Status st = eval::writeTextFile(coloursOut, formatColourModel(s.colours)); !st) {
      std::fprintf(stderr, "tracker_frame: --write-colours: %s\n", st.message().c_str());
      return 1;
    }
  }

  std::vector<std::vector<double>> stage(kStageTimeFields.size());
  int found = 0, othersFitted = 0, switched = 0;  // TrackerConfig::hypotheses' frames
  for (const Clip& clip : clips) {
    s.tracker->reset();
    for (std::size_t i = clip.first; i < clip.first + clip.count; ++i) {
      Frame frame;
      frame.image = images[i].view();
      frame.sequence = i - clip.first;
      found += s.tracker->track(frame).found;
      othersFitted += s.tracker->diagnostics().hypothesesFitted > 0;
      switched += s.tracker->diagnostics().hypothesis != 0;
      const StageTimes& t = s.tracker->diagnostics().times;
      for (std::size_t k = 0; k < kStageTimeFields.size(); ++k)
        stage[k].push_back(static_cast<double>(t.*kStageTimeFields[k].field) * 1e-6);
    }
  }
  std::string seqs;
  for (const Clip& c : clips) seqs += (seqs.empty() ? "" : ", ") + c.name;
  std::printf("%s, %zu entries, %s (%d frames each, seed %llu%s), %d of %zu frames found\n",
              options.database.c_str(), s.database.view().size(), seqs.c_str(), frames,
              static_cast<unsigned long long>(seed), clutter ? ", colourful clutter" : "", found, images.size());
  std::printf("  %-14s %8s %8s %8s %8s  (ms per frame, %s)\n", "stage", "median", "p90", "max", "mean",
              wall ? "wall clock" : "thread CPU time");
  for (std::size_t k = 0; k < kStageTimeFields.size(); ++k) {
    double sum = 0.0;
    for (double v : stage[k]) sum += v;
    std::printf("  %-14s %8.3f %8.3f %8.3f %8.3f\n", kStageTimeFields[k].name, percentile(stage[k], 0.5),
                percentile(stage[k], 0.9), percentile(stage[k], 1.0),
                stage[k].empty() ? 0.0 : sum / static_cast<double>(stage[k].size()));
  }
  if (s.tracker->config().hypotheses.enabled())
    std::printf("  hypotheses: the others fitted on %d of %zu frames, the answer not the blend's on %d\n",
                othersFitted, images.size(), switched);
  return 0;
}

}  // namespace
}  // namespace chromocap

int main(int argc, char** argv) { return chromocap::run(argc, argv); }
