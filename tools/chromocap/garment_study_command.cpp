// chromocap garment study: Figure 3-5 on our data — retrieval error against the number of
// patches on the glove (tools/garment/patch_study.h says how gloves with fewer patches are made).
#include "commands.h"

#include "assets.h"
#include "patch_study.h"
#include "plot.h"

#include "chromocap/platform/png_file.h"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>

namespace chromocap::cli {
namespace {

struct StudyArgs {
  std::string garment;
  std::string plot;
  garment::PatchStudyOptions options;
};

RgbImage plotStudy(const std::vector<garment::PatchStudyPoint>& points) {
  eval::PlotSeries mean{"MEAN", {30, 80, 220}, {}, {}}, median{"MEDIAN", {220, 40, 40}, {}, {}};
  for (const auto& p : points) {
    mean.x.push_back(p.patches);
    mean.y.push_back(p.meanErrorMm);
    median.x.push_back(p.patches);
    median.y.push_back(p.medianErrorMm);
  }
  eval::PlotSpec spec;
  spec.title = "RETRIEVAL ERROR VS NUMBER OF PATCHES";
  spec.xLabel = "NUMBER OF PATCHES";
  spec.yLabel = "RMS VERTEX ERROR OF THE NEAREST ENTRY - MM";
  const eval::PlotSeries series[] = {mean, median};
  return eval::plotLines(spec, series);
}

int runStudy(const StudyArgs& a) {
  Result<Garment> glove = eval::loadGarment(a.garment.empty() ? eval::defaultGarmentPath() : a.garment);
  if (!glove) {
    std::cerr << "chromocap garment study: " << glove.message() << "\n";
    return 2;
  }
  const auto t0 = std::chrono::steady_clock::now();
  Result<std::vector<garment::PatchStudyPoint>> points = garment::runPatchStudy(
      HandModel::create(), *glove, a.options,
      [](const char* stage, int done, int total) { std::fprintf(stderr, "\r%s %d/%d   ", stage, done, total); });
  std::fprintf(stderr, "\n");
  if (!points) {
    std::cerr << "chromocap garment study: " << points.message() << "\n";
    return 2;
  }
  std::printf("database %d poses, %d queries (held out), nearest entry by the Hausdorff-like distance\n",
              a.options.databaseSize, a.options.queries);
  std::printf("patches  colours  mean error mm  median error mm\n");
  for (const auto& p : *points)
    std::printf("%7d  %7d  %13.1f  %15.1f\n", p.patches, p.colours, p.meanErrorMm, p.medianErrorMm);
  std::printf("in %.1f s\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  if (!a.plot.empty()) {
    if (Status s = platform::writePng(a.plot, plotStudy(*points).view()); !s) {
      std::cerr << "chromocap garment study: " << s.message() << "\n";
      return 1;
    }
    std::cout << "wrote " << a.plot << "\n";
  }
  return 0;
}

}  // namespace

void addGarmentStudyCommand(CLI::App& garmentCommand, int& exitCode) {
  auto args = std::make_shared<StudyArgs>();
  CLI::App* s = garmentCommand.add_subcommand(
      "study", "Figure 3-5: retrieval error vs number of patches (fewer patches by merging ours)");
  s->add_option("--garment", args->garment, "The 20-patch glove (default: deploy/garments/glove20.garment)");
  s->add_option("--plot", args->plot, "Plot PNG");
  s->add_option("--database", args->options.databaseSize, "Database poses")->capture_default_str();
  s->add_option("--queries", args->options.queries, "Held-out query poses")->capture_default_str();
  s->add_option("--seed", args->options.seed, "Pose seed")->capture_default_str();
  s->add_option("--patches", args->options.patchCounts, "Patch counts (1 2 3 5 7 9 20)")->delimiter(',');
  s->callback([args, &exitCode] { exitCode = runStudy(*args); });
}

}  // namespace chromocap::cli
