// The tracker's frame cost (issue: "<= 4 ms including IK" on one core, 640x480, 100k entries):
// simulated frames are rendered first, then tracked, and the median of each stage and of the
// whole track() is printed, with the stages switched as `chromocap evaluate --ablation` does.
// Only Tracker::track() is timed; the simulator is not.
//
//   tracker_frame --db hand.chromodb [--sequence medley] [--frames 150] [--no-ik] [--no-region]
#include "session.h"
#include "sequence.h"
#include "sim_source.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <vector>

namespace chromocap {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

int run(int argc, char** argv) {
  CLI::App app{"tracker_frame: median time per stage of Tracker::track()"};
  eval::SessionOptions options;
  std::string sequence = "medley";
  int frames = 150;
  bool noIk = false, noRegion = false, noLocate = false;
  app.add_option("--db", options.database, "Pose database")->required();
  app.add_option("--sequence", sequence, "Simulated sequence");
  app.add_option("--frames", frames, "Frames");
  app.add_flag("--no-ik", noIk, "Without IK, pose-assisted colour and white balance");
  app.add_flag("--no-region", noRegion, "Classify the whole frame every frame");
  app.add_flag("--no-locate", noLocate, "Without the §5.1 localisation");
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
  Result<poses::Sequence> seq = poses::Sequence::make(sequence, frames, 1);
  if (!seq) {
    std::fprintf(stderr, "tracker_frame: %s\n", seq.message().c_str());
    return 2;
  }
  eval::SimulatedFrameSource source(s.model, s.garment, sim::SimulationConfig{}, std::move(seq.value()));
  std::vector<RgbImage> images;
  Frame f;
  while (source.next(f, 0) == 0) images.push_back(source.current().image);
  std::vector<std::vector<double>> stage(kStageTimeFields.size());
  int found = 0;
  for (std::size_t i = 0; i < images.size(); ++i) {
    Frame frame;
    frame.image = images[i].view();
    frame.sequence = i;
    found += s.tracker->track(frame).found;
    const StageTimes& t = s.tracker->diagnostics().times;
    for (std::size_t k = 0; k < kStageTimeFields.size(); ++k)
      stage[k].push_back(static_cast<double>(t.*kStageTimeFields[k].field) * 1e-6);
  }
  std::printf("%s, %zu entries, %s, %d of %zu frames found; median ms per stage:\n",
              options.database.c_str(), s.database.view().size(), sequence.c_str(), found, images.size());
  for (std::size_t k = 0; k < kStageTimeFields.size(); ++k)
    std::printf("  %-14s %7.3f\n", kStageTimeFields[k].name, median(stage[k]));
  return 0;
}

}  // namespace
}  // namespace chromocap

int main(int argc, char** argv) { return chromocap::run(argc, argv); }
