// The body tracker's frame cost split by stage (issue 11: two 640x480 views <= 8 ms on one
// core), beside tracker_frame's split of the hand tracker: frames of the reach and jumping-jacks
// sequences under the lamp are rendered first (the simulator is not timed), then tracked in
// order from a reset tracker, and the median, p90 and mean of each stage of
// BodyTracker::track() (BodyStage) and of the whole call are printed, in the tracking thread's
// CPU time. Run it pinned to one core:
//
//   taskset -c 1 body_stages --db shirt.chromodb [--frames 60] [--neither]
#include "body_evaluation.h"
#include "colour_calibration.h"
#include "sim/body_sequences.h"
#include "stage_stats.h"

#include "chromocap/body_tracker.h"
#include "chromocap/platform/mapped_file.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

namespace chromocap {
namespace {

using bench::percentile;
using bench::ThreadCpuClock;

void printRow(const char* name, const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) sum += x;
  std::printf("  %-12s %8.3f %8.3f %8.3f\n", name, percentile(v, 0.5), percentile(v, 0.9),
              v.empty() ? 0.0 : sum / static_cast<double>(v.size()));
}

int run(int argc, char** argv) {
  CLI::App app{"body_stages: median and p90 time per stage of BodyTracker::track() (two views)"};
  std::string dbPath, garmentPath = std::string(CHROMOCAP_SOURCE_DIR) + "/deploy/garments/shirt20.garment";
  int frames = 0;
  bool neither = false;
  app.add_option("--db", dbPath, "Body database (chromocap body db build)")->required();
  app.add_option("--garment", garmentPath, "Shirt garment file");
  app.add_option("--frames", frames, "Frames per sequence (0: its length)")->check(CLI::NonNegativeNumber);
  app.add_flag("--neither", neither, "Without the pose prior and white balance");
  CLI11_PARSE(app, argc, argv);

  std::ifstream in(garmentPath);
  std::stringstream text;
  text << in.rdbuf();
  Result<Garment> shirt = parseGarment(text.str(), garmentPath);
  if (!shirt) return std::fprintf(stderr, "body_stages: %s\n", shirt.message().c_str()), 2;
  Result<platform::DatabaseFile> file = platform::openDatabase(dbPath);
  if (!file) return std::fprintf(stderr, "body_stages: %s\n", file.message().c_str()), 2;
  const DatabaseView db = file->view();
  const BodyModel model = *BodyModel::create();
  sim::BodySimulationConfig simConfig;
  simConfig.lamp = true;
  Result<ColourModel> colours = eval::fitColourModelFromSimulation(model, *shirt);
  if (!colours) return std::fprintf(stderr, "body_stages: %s\n", colours.message().c_str()), 2;
  sim::BodySimulator simulator(model, *shirt, simConfig);
  std::vector<std::vector<sim::BodyFrame>> clips;
  for (const char* name : {"reach", "jumping-jacks"}) {
    const sim::BodySequence seq = *sim::BodySequence::make(name, frames);
    clips.emplace_back();
    for (int i = 0; i < seq.frameCount(); ++i) clips.back().push_back(simulator.render(seq, i));
  }

  BodyTrackerConfig config;
  config.posePrior = config.whiteBalance = !neither;
  const ThreadCpuClock clock;
  Result<std::unique_ptr<BodyTracker>> tracker = BodyTracker::create(
      model, *shirt, *colours, Mat3f::Identity(), db, sim::standardStereoRig(), config, &clock);
  if (!tracker) return std::fprintf(stderr, "body_stages: %s\n", tracker.message().c_str()), 2;
  std::vector<std::vector<double>> stage(kBodyStageCount);
  std::vector<double> total;
  std::size_t count = 0, found = 0;
  for (const std::vector<sim::BodyFrame>& clip : clips) {
    (*tracker)->reset();
    for (const sim::BodyFrame& f : clip) {
      const std::uint64_t t0 = clock.nowNs();
      const BodyTrackResult r = (*tracker)->track({f.images[0].view(), f.images[1].view()});
      total.push_back(static_cast<double>(clock.nowNs() - t0) * 1e-6);
      for (std::size_t k = 0; k < stage.size(); ++k) stage[k].push_back(static_cast<double>(r.stageNs[k]) * 1e-6);
      ++count, found += r.found;
    }
  }
  std::printf("%s, %zu entries, reach + jumping-jacks under the lamp, %s: %zu of %zu frames found\n",
              dbPath.c_str(), db.size(), neither ? "no prior, no white balance" : "prior + white balance",
              found, count);
  std::printf("  %-12s %8s %8s %8s  (ms per frame, both views, thread CPU time)\n", "stage", "median",
              "p90", "mean");
  for (int k = 0; k < kBodyStageCount; ++k) printRow(toString(static_cast<BodyStage>(k)), stage[static_cast<std::size_t>(k)]);
  printRow("track()", total);
  return 0;
}

}  // namespace
}  // namespace chromocap

int main(int argc, char** argv) { return chromocap::run(argc, argv); }
