// chromocap garment: ch. 3 garment design — the measured hue chart (§3.1), the exact colour
// selection, the §3.3 colour assignment, the Figure 3-5 patch-count study and printable
// patterns. docs/GARMENT.md walks through them.
#include "commands.h"

#include "assets.h"
#include "chart_model_text.h"
#include "chart_sources.h"
#include "colour_assignment.h"
#include "colour_selection.h"
#include "plot.h"

#include "chromocap/config.h"
#if CHROMOCAP_HAVE_CAIRO
#include "pattern.h"
#endif

#include "chromocap/platform/png_file.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

namespace chromocap::cli {
namespace {

// --chart FILE... or a simulated measurement (--illuminant, --views, --chart-seed).
struct ChartOptions {
  garment::ChartSource source;
  void addTo(CLI::App& command) {
    command.add_option("--chart", source.chartFiles, "Chart model file(s) from 'garment chart' (default: simulate)");
    command.add_option("--illuminant", source.illuminant, "Simulated chart: all | daylight | tungsten | led")
        ->capture_default_str();
    command.add_option("--views", source.simulation.views, "Simulated chart: photographs of the sheet")
        ->capture_default_str();
    command.add_option("--chart-seed", source.simulation.seed, "Simulated chart: noise seed")->capture_default_str();
    command.add_option("--hue-count", source.simulation.hueCount, "Simulated chart: hues")->capture_default_str();
  }
};
using garment::ChartDistances;
Result<ChartDistances> loadChartDistances(const ChartOptions& o) { return garment::loadChartDistances(o.source); }

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string hueList(const std::vector<int>& hues, int hueCount) {
  std::string s;
  for (int h : hues) {
    if (!s.empty()) s += ' ';
    s += std::to_string(std::lround(garment::chartHueDegrees(h, hueCount)));
  }
  return s;
}

// ---- chart ---------------------------------------------------------------------------------

struct ChartArgs {
  std::string output;
  std::string illuminant = "daylight";
  std::vector<std::string> photos;
  std::vector<std::string> labels;
  garment::ChartSimulation simulation;
};

int runChart(const ChartArgs& a) {
  Result<garment::ChartModel> model = Status::error("");
  if (!a.photos.empty()) {
    model = garment::fitChartFromPhotos(a.photos, a.labels, a.simulation.hueCount);
  } else {
    Result<garment::ChartIlluminant> light = garment::findChartIlluminant(a.illuminant);
    if (!light) {
      std::cerr << "chromocap garment chart: --illuminant: " << light.message() << "\n";
      return 2;
    }
    model = garment::simulateChartModel(*light, a.simulation);
  }
  if (!model) {
    std::cerr << "chromocap garment chart: " << model.message() << "\n";
    return 2;
  }
  if (Status s = eval::writeTextFile(a.output, garment::formatChartModel(*model)); !s) {
    std::cerr << "chromocap garment chart: " << s.message() << "\n";
    return 1;
  }
  std::cout << "wrote " << a.output << " (" << model->hues.size() << " hues, " << model->source << ")\n";
  return 0;
}

// ---- select --------------------------------------------------------------------------------

struct SelectArgs {
  ChartOptions chart;
  int k = kColourCount;
  bool bruteForce = false;
};

int runSelect(const SelectArgs& a) {
  Result<ChartDistances> d = loadChartDistances(a.chart);
  if (!d) {
    std::cerr << "chromocap garment select: " << d.message() << "\n";
    return 2;
  }
  const auto t0 = Clock::now();
  Result<garment::Selection> s = a.bruteForce ? garment::bruteForceSelection(d->matrix, a.k)
                                              : garment::selectColours(d->matrix, a.k);
  const double seconds = secondsSince(t0);
  if (!s) {
    std::cerr << "chromocap garment select: " << s.message() << "\n";
    return 2;
  }
  const int n = d->matrix.n;
  std::printf("chart: %d hues, %s\n", n, d->description.c_str());
  std::printf("selected %d colours (hue degrees): %s\n", a.k, hueList(s->members, n).c_str());
  std::printf("separation S = %.2f sigma (closest pair: hues %ld and %ld deg)\n", s->separation,
              std::lround(garment::chartHueDegrees(s->closestA, n)),
              std::lround(garment::chartHueDegrees(s->closestB, n)));
  std::printf("%s search: %llu %s in %.3f s\n", a.bruteForce ? "brute-force" : "exact branch-and-bound",
              static_cast<unsigned long long>(s->nodes), a.bruteForce ? "subsets" : "nodes", seconds);
  return 0;
}

// ---- assign --------------------------------------------------------------------------------

struct AssignArgs {
  ChartOptions chart;
  std::string output;
  std::string plot;
  std::string name = "designed";
  std::vector<int> hues;  // chart indices; empty: select them exactly
  std::uint64_t tries = 10'000'000;
  std::uint64_t seed = 1;
  int images = 2000;
  std::uint64_t imageSeed = 33;
};

RgbImage plotConvergence(const garment::AssignmentResult& r) {
  eval::PlotSeries best{"BEST SCORE", {30, 80, 220}, {}, {}};
  for (const auto& p : r.convergence) {
    best.x.push_back(static_cast<double>(p.tries));
    best.y.push_back(p.bestScore);
  }
  eval::PlotSpec spec;
  spec.title = "BEST ASSIGNMENT SCORE VS ASSIGNMENTS TRIED";
  spec.xLabel = "RANDOM ASSIGNMENTS TRIED - LOG";
  spec.yLabel = "BEST SCORE - PX";
  spec.logX = true;
  spec.yMin = 0.0;
  spec.yMax = garment::kSigmaMax;
  for (double t = 1; t <= static_cast<double>(r.convergence.back().tries) * 1.0001; t *= 10) spec.xTicks.push_back(t);
  const eval::PlotSeries series[] = {best};
  return eval::plotLines(spec, series);
}

int runAssign(const AssignArgs& a) {
  Result<ChartDistances> d = loadChartDistances(a.chart);
  if (!d) {
    std::cerr << "chromocap garment assign: " << d.message() << "\n";
    return 2;
  }
  const int n = d->matrix.n;
  std::vector<int> hues = a.hues;
  if (hues.empty()) {
    Result<garment::Selection> s = garment::selectColours(d->matrix, kColourCount);
    if (!s) {
      std::cerr << "chromocap garment assign: " << s.message() << "\n";
      return 2;
    }
    hues = s->members;
  }
  if (hues.size() != static_cast<std::size_t>(kColourCount)) {
    std::cerr << "chromocap garment assign: --hues needs " << kColourCount << " chart indices (got " << hues.size() << ")\n";
    return 2;
  }
  for (int h : hues)
    if (h < 0 || h >= n) {
      std::cerr << "chromocap garment assign: --hues: index " << h << " outside the chart's 0.." << n - 1 << "\n";
      return 2;
    }
  const garment::Selection chosen = garment::scoreSubset(d->matrix, hues);
  std::printf("colours (hue degrees): %s, separation S = %.2f sigma\n", hueList(chosen.members, n).c_str(),
              chosen.separation);

  const HandModel model = HandModel::create();
  garment::HandImageOptions imageOptions;
  imageOptions.count = a.images;
  imageOptions.seed = a.imageSeed;
  auto t0 = Clock::now();
  Result<std::vector<garment::TinyPatchImage>> images = garment::renderHandImages(model, imageOptions);
  if (!images) {
    std::cerr << "chromocap garment assign: " << images.message() << "\n";
    return 1;
  }
  const garment::PatchDistances amd = garment::averageMinimalDistances(*images);
  std::printf("patch distances from %zu hand images (40x40) in %.1f s\n", images->size(), secondsSince(t0));

  t0 = Clock::now();
  const garment::AssignmentResult r = garment::searchAssignment(amd, {a.tries, a.seed});
  std::printf("best of %llu random assignments: S(a) = %.3f px (sigma_max %.0f) in %.1f s\n",
              static_cast<unsigned long long>(a.tries), r.score, garment::kSigmaMax, secondsSince(t0));
  std::printf("default glove20 on the same images: S(a) = %.3f px\n",
              garment::assignmentScore(amd, garment::pairingOf(defaultGlove())));
  std::printf("fingertips sharing a colour with a palm-side patch: %d\n", garment::fingertipRuleViolations(r.pairing));

  std::vector<double> sub(static_cast<std::size_t>(kColourCount * kColourCount));
  garment::DistanceMatrix selected{kColourCount, {}};
  for (int i = 0; i < kColourCount; ++i)
    for (int j = 0; j < kColourCount; ++j)
      selected.d.push_back(d->matrix.at(chosen.members[static_cast<std::size_t>(i)], chosen.members[static_cast<std::size_t>(j)]));
  const garment::ColourLabelling labelling = garment::labelPairs(amd, r.pairing, selected);
  std::printf("adjacent patches: smallest colour separation %.2f sigma\n", labelling.minAdjacentSeparation);

  const Garment g = garment::buildGarment(a.name, chosen.members, n, r.pairing, labelling);
  std::string text = formatGarment(g);
  if (Result<Garment> check = parseGarment(text, a.output); !check) {
    std::cerr << "chromocap garment assign: internal: " << check.message() << "\n";
    return 1;
  }
  if (Status s = eval::writeTextFile(a.output, text); !s) {
    std::cerr << "chromocap garment assign: " << s.message() << "\n";
    return 1;
  }
  std::cout << "wrote " << a.output << "\n";
  if (!a.plot.empty()) {
    if (Status s = platform::writePng(a.plot, plotConvergence(r).view()); !s) {
      std::cerr << "chromocap garment assign: " << s.message() << "\n";
      return 1;
    }
    std::cout << "wrote " << a.plot << "\n";
  }
  return 0;
}

// ---- pattern -------------------------------------------------------------------------------

struct PatternArgs {
  std::string output;
  std::string garment;
  float handLength = 190.0f;
  double sizeMm = 180.0;
  int hueCount = garment::kChartHues;
};

int runPattern(const PatternArgs& a, bool chart) {
#if CHROMOCAP_HAVE_CAIRO
  Status s = Status::ok();
  if (chart) {
    s = garment::writeChartPattern(a.output, {a.hueCount, a.sizeMm});
  } else {
    Result<Garment> g = eval::loadGarment(a.garment.empty() ? eval::defaultGarmentPath() : a.garment);
    if (!g) {
      std::cerr << "chromocap garment pattern: " << g.message() << "\n";
      return 2;
    }
    if (!(a.handLength >= 100 && a.handLength <= 400)) {
      std::cerr << "chromocap garment pattern: --hand-length must be 100..400 mm\n";
      return 2;
    }
    s = garment::writeGlovePattern(a.output, HandModel::create(a.handLength), *g);
  }
  if (!s) {
    std::cerr << "chromocap garment pattern: " << s.message() << "\n";
    return 2;
  }
  std::cout << "wrote " << a.output << "\n";
  return 0;
#else
  (void)a;
  (void)chart;
  std::cerr << "chromocap garment pattern: this chromocap was built without cairo (install libcairo2-dev and reconfigure)\n";
  return 1;
#endif
}

void addPatternCommands(CLI::App& garmentCommand, int& exitCode) {
  CLI::App* pattern = garmentCommand.add_subcommand("pattern", "Printable patterns at true scale (PDF or SVG, by extension)");
  pattern->require_subcommand(1);
  auto chart = std::make_shared<PatternArgs>();
  CLI::App* c = pattern->add_subcommand("chart", "The 36-hue chart of §3.1 on A4, with a 100 mm scale bar");
  c->add_option("-o,--output", chart->output, "chart.pdf or chart.svg")->required();
  c->add_option("--size-mm", chart->sizeMm, "Side of the hue grid (the thesis: 203.2)")->capture_default_str();
  c->add_option("--hues", chart->hueCount, "Hues on the chart")->capture_default_str();
  c->callback([chart, &exitCode] { exitCode = runPattern(*chart, true); });
  auto glove = std::make_shared<PatternArgs>();
  CLI::App* g = pattern->add_subcommand("glove", "The glove's 20 patches unfolded at true scale, with a colour legend");
  g->add_option("-o,--output", glove->output, "glove.pdf or glove.svg")->required();
  g->add_option("--garment", glove->garment, "Garment file (default: deploy/garments/glove20.garment)");
  g->add_option("--hand-length", glove->handLength, "Hand length, mm (§6.1.1)")->capture_default_str();
  g->callback([glove, &exitCode] { exitCode = runPattern(*glove, false); });
}

}  // namespace

void addGarmentCommand(CLI::App& app, int& exitCode) {
  CLI::App* garment = app.add_subcommand("garment", "Garment design (ch. 3): chart, select, assign, study, pattern");
  garment->require_subcommand(1);

  auto chart = std::make_shared<ChartArgs>();
  CLI::App* c = garment->add_subcommand("chart", "Measure the 36-hue chart (§3.1): simulated, or from labelled photos");
  c->add_option("-o,--output", chart->output, "Chart model file to write")->required();
  c->add_option("--illuminant", chart->illuminant, "Simulated: daylight | tungsten | led")->capture_default_str();
  c->add_option("--views", chart->simulation.views, "Simulated: photographs of the sheet")->capture_default_str();
  c->add_option("--seed", chart->simulation.seed, "Simulated: noise seed")->capture_default_str();
  c->add_option("--hues", chart->simulation.hueCount, "Hues on the chart")->capture_default_str();
  c->add_option("--photo", chart->photos, "Photograph(s) of the printed chart (PNG)");
  c->add_option("--labels", chart->labels,
                "Label PNG per photo: red channel k = hue k-1 (0: unlabelled), as §3.1's scribbles");
  c->callback([chart, &exitCode] { exitCode = runChart(*chart); });

  auto select = std::make_shared<SelectArgs>();
  CLI::App* s = garment->add_subcommand("select", "Choose k chart colours by the exact max-min separation search (§3.1)");
  select->chart.addTo(*s);
  s->add_option("-k", select->k, "Colours to choose")->capture_default_str();
  s->add_flag("--brute-force", select->bruteForce, "Enumerate every subset instead (small charts)");
  s->callback([select, &exitCode] { exitCode = runSelect(*select); });

  auto assign = std::make_shared<AssignArgs>();
  CLI::App* a = garment->add_subcommand("assign", "Assign the colours to the 20 patches by §3.3's random search");
  assign->chart.addTo(*a);
  a->add_option("-o,--output", assign->output, "Garment file to write")->required();
  a->add_option("--plot", assign->plot, "Convergence plot PNG (Figure 3-6)");
  a->add_option("--name", assign->name, "Garment name")->capture_default_str();
  a->add_option("--hues", assign->hues, "The 10 chart hue indices (default: garment select's choice)")->delimiter(',');
  a->add_option("--tries", assign->tries, "Random assignments")->capture_default_str();
  a->add_option("--seed", assign->seed, "Search seed")->capture_default_str();
  a->add_option("--images", assign->images, "Hand images for the patch distances")->capture_default_str();
  a->add_option("--image-seed", assign->imageSeed, "Pose seed of the hand images")->capture_default_str();
  a->callback([assign, &exitCode] { exitCode = runAssign(*assign); });

  addPatternCommands(*garment, exitCode);
  addGarmentStudyCommand(*garment, exitCode);
  addGarmentTwinCommand(*garment, exitCode);

}

}  // namespace chromocap::cli
