// BodyTracker::track() per frame: two 640x480 views of the shirt (§6.3: the thesis took 120 ms
// on a 2.4 GHz Core 2; issue 11 asks <= 8 ms on one core). Frames of the reach and jumping-jacks
// sequences are rendered first; the benchmark cycles through them in order, so the tracker
// tracks (region, temporal term) as it does live. CPU time is the figure (one thread).
// Database: $CHROMOCAP_BODY_DB, else a 2000-entry one built at start-up.
#include "body_database.h"
#include "body_evaluation.h"
#include "colour_calibration.h"
#include "sim/body_sequences.h"

#include "chromocap/body_tracker.h"
#include "chromocap/platform/mapped_file.h"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>

namespace chromocap {
namespace {

struct Setup {
  BodyModel model = *BodyModel::create();
  Garment shirt;
  std::vector<std::byte> bytes;
  std::optional<platform::DatabaseFile> file;
  std::optional<DatabaseView> db;
  ColourModel colours;
  std::vector<sim::BodyFrame> frames;

  Setup() {
    std::ifstream in(std::string(CHROMOCAP_SOURCE_DIR) + "/deploy/garments/shirt20.garment");
    std::stringstream s;
    s << in.rdbuf();
    shirt = *parseGarment(s.str(), "shirt20.garment");
    if (const char* path = std::getenv("CHROMOCAP_BODY_DB")) {
      Result<platform::DatabaseFile> opened = platform::openDatabase(path);
      if (!opened) std::fprintf(stderr, "%s\n", opened.message().c_str()), std::exit(2);
      file.emplace(std::move(*opened));
      db.emplace(file->view());
    } else {
      dbbuild::BodyBuildOptions o;
      o.entries = 2000;
      bytes = *dbbuild::buildBodyDatabase(model, shirt, o)->serialise();
      db.emplace(*DatabaseView::open(bytes, "bench body database"));
    }
    colours = *eval::fitColourModelFromSimulation(model, shirt);
    sim::BodySimulationConfig config;
    config.lamp = true;
    sim::BodySimulator simulator(model, shirt, config);
    for (const char* name : {"reach", "jumping-jacks"}) {
      const sim::BodySequence seq = *sim::BodySequence::make(name, 60);
      for (int i = 0; i < seq.frameCount(); ++i) frames.push_back(simulator.render(seq, i));
    }
  }
};

void trackFrame(benchmark::State& state) {
  static Setup setup;
  BodyTrackerConfig config;
  config.posePrior = state.range(0) != 0;
  config.whiteBalance = state.range(0) != 0;
  Result<std::unique_ptr<BodyTracker>> created = BodyTracker::create(setup.model, setup.shirt, setup.colours, Mat3f::Identity(), *setup.db,
                                      sim::standardStereoRig(), config);
  BodyTracker* tracker = created->get();
  std::size_t i = 0;
  for (auto _ : state) {
    const sim::BodyFrame& f = setup.frames[i];
    benchmark::DoNotOptimize(tracker->track({f.images[0].view(), f.images[1].view()}));
    if (++i == setup.frames.size()) i = 0, tracker->reset();
  }
  state.SetLabel(config.posePrior ? "prior+wb" : "no prior, no wb");
}
BENCHMARK(trackFrame)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->MinTime(3.0);

}  // namespace
}  // namespace chromocap

BENCHMARK_MAIN();
