// chromocap figure db-coverage: Figure 4-5 (nearest-neighbour distance versus database size).
// chromocap figure chapter4: the §4.1.3-§4.2 lookup claims (ch4_measure.h, ch4_report.h).
#include "commands.h"

#include "assets.h"
#include "coverage.h"
#include "ch4_measure.h"
#include "ch4_report.h"
#include "plot.h"

#include "chromocap/platform/mapped_file.h"
#include "chromocap/platform/png_file.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

namespace chromocap::cli {

namespace {

struct CoverageArgs {
  std::string database;
  std::string garment;
  std::vector<std::size_t> sizes{100, 300, 1000, 3000, 10000, 30000, 100000};
  int queries = 100;
  std::string png;
  std::string csv;
};

// A log-x line plot of both curves, in the manner of the thesis' figure.
RgbImage plotCoverage(const std::vector<eval::CoveragePoint>& points) {
  eval::PlotSeries pose{"POSE NN", {30, 80, 220}, {}, {}}, image{"IMAGE NN", {220, 40, 40}, {}, {}};
  for (const auto& p : points) {
    pose.x.push_back(static_cast<double>(p.size));
    pose.y.push_back(p.poseNnMm);
    image.x.push_back(static_cast<double>(p.size));
    image.y.push_back(p.imageNnMm);
  }
  eval::PlotSpec spec;
  spec.title = "DISTANCE TO NEAREST NEIGHBOUR VS DATABASE SIZE";
  spec.xLabel = "DATABASE SIZE - LOG";
  spec.yLabel = "MEAN DISTANCE - MM";
  spec.logX = true;
  const eval::PlotSeries series[] = {pose, image};
  return eval::plotLines(spec, series);
}

int runCoverage(const CoverageArgs& a) {
  Result<platform::DatabaseFile> db = platform::openDatabase(a.database, Verify::Full);
  if (!db) {
    std::cerr << "chromocap figure: " << db.message() << "\n";
    return 2;
  }
  Result<Garment> garment = eval::loadGarment(a.garment.empty() ? eval::defaultGarmentPath() : a.garment);
  if (!garment) {
    std::cerr << "chromocap figure: " << garment.message() << "\n";
    return 2;
  }
  std::vector<std::size_t> sizes;
  for (std::size_t s : a.sizes)
    if (s <= db->view().size()) sizes.push_back(s);
  std::sort(sizes.begin(), sizes.end());
  if (sizes.size() < 2) {
    std::cerr << "chromocap figure: --sizes: need two sizes no larger than the database ("
              << db->view().size() << " entries)\n";
    return 2;
  }
  const HandModel model = HandModel::create(db->view().metadata().handLengthMm);
  eval::CoverageOptions options;
  options.sizes = sizes;
  options.queries = a.queries;
  const auto points = eval::databaseCoverage(model, *garment, db->view(), options,
                                             [](std::size_t done, std::size_t total) {
                                               std::fprintf(stderr, "\rqueries %zu / %zu", done, total);
                                             });
  std::fputc('\n', stderr);
  std::ostringstream csv;
  csv << "size,pose_nn_mm,image_nn_mm,image_nn_px\n";
  std::printf("| database size | pose NN (mm) | image NN (mm) | image NN distance (px) |\n|---|---|---|---|\n");
  for (const auto& p : points) {
    char line[128];
    std::snprintf(line, sizeof line, "%zu,%.2f,%.2f,%.3f\n", p.size, p.poseNnMm, p.imageNnMm, p.imageNnPx);
    csv << line;
    std::printf("| %zu | %.1f | %.1f | %.2f |\n", p.size, p.poseNnMm, p.imageNnMm, p.imageNnPx);
  }
  if (!a.csv.empty())
    if (Status s = eval::writeTextFile(a.csv, csv.str()); !s) {
      std::cerr << "chromocap figure: " << s.message() << "\n";
      return 1;
    }
  if (!a.png.empty())
    if (Status s = platform::writePng(a.png, plotCoverage(points).view()); !s) {
      std::cerr << "chromocap figure: " << s.message() << "\n";
      return 1;
    }
  return 0;
}

struct Chapter4Args {
  std::string database;
  std::string queries;
  std::string out;
  eval::ch4::Options options;
};

int runChapter4(const Chapter4Args& a) {
  Result<platform::DatabaseFile> db = platform::openDatabase(a.database, Verify::Full);
  Result<platform::DatabaseFile> queries = platform::openDatabase(a.queries, Verify::Full);
  if (!db || !queries) {
    std::cerr << "chromocap figure chapter4: " << (!db ? db.message() : queries.message()) << "\n";
    return 2;
  }
  const HandModel model = HandModel::create(db->view().metadata().handLengthMm);
  std::string lastStage;
  int lastPercent = -1;
  auto stageStart = std::chrono::steady_clock::now();
  // One line per stage, rewritten in place; the stage's wall time once it is complete.
  auto progress = [&](const char* stage, std::size_t done, std::size_t total) {
    const int percent = total ? static_cast<int>(100 * done / total) : 100;
    if (stage == lastStage && percent == lastPercent) return;
    if (stage != lastStage) {
      if (!lastStage.empty()) std::fputc('\n', stderr);
      stageStart = std::chrono::steady_clock::now();
    }
    lastStage = stage;
    lastPercent = percent;
    std::fprintf(stderr, "\r%-28s %8zu / %zu (%3d%%)", stage, done, total, percent);
    if (done == total)
      std::fprintf(stderr, " %.1f s",
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - stageStart).count());
  };
  std::fprintf(stderr, "chapter 4: %zu entries, %zu held-out queries\n", db->view().size(),
               std::min(a.options.maxQueries, queries->view().size()));
  Result<eval::ch4::Results> results =
      eval::ch4::measureChapter4(model, db->view(), queries->view(), a.options, progress);
  std::fputc('\n', stderr);
  if (!results) {
    std::cerr << "chromocap figure chapter4: " << results.message() << "\n";
    return 2;
  }
  const eval::ch4::ReportSource source{a.database, a.queries, queries->view().metadata().builderSeed};
  if (Status s = eval::ch4::writeChapter4Report(*results, source, a.out); !s) {
    std::cerr << "chromocap figure chapter4: " << s.message() << "\n";
    return 1;
  }
  std::printf("wrote %s/chapter4.md, CSVs and plots\n", a.out.c_str());
  return 0;
}

void addChapter4Command(CLI::App& figure, int& exitCode) {
  auto args = std::make_shared<Chapter4Args>();
  eval::ch4::Options& o = args->options;
  CLI::App* c = figure.add_subcommand(
      "chapter4", "§4.1.3-§4.2: rank vs code bits, recall and speed-up vs K, Hausdorff-like vs L2, blending");
  c->add_option("--db", args->database, "Database with learned codes")->required();
  c->add_option("--queries", args->queries,
                "Held-out database (another seed, --code-bits 0): its entries are the queries")->required();
  c->add_option("--out", args->out, "Directory for the CSVs, PNGs and chapter4.md")->required();
  c->add_option("--max-queries", o.maxQueries, "Use the first this many held-out entries")->capture_default_str();
  c->add_option("--timed-queries", o.timedQueries, "Brute-force searches timed")->capture_default_str();
  c->add_option("--bits", o.codeBits, "Code lengths for the rank study")->delimiter(',')->capture_default_str();
  c->add_option("--rerank", o.rerankK, "Re-rank K values")->delimiter(',')->capture_default_str();
  c->add_option("--blend", o.blendK, "Neighbours blended (Eq. 4.1)")->delimiter(',')->capture_default_str();
  c->add_option("--blend-rerank", o.blendRerank, "K of the Hamming lookup whose neighbours are blended")
      ->capture_default_str();
  c->add_option("--threads", o.threads, "Worker threads for the untimed passes (0: all cores)")->capture_default_str();
  c->callback([args, &exitCode] { exitCode = runChapter4(*args); });
}

}  // namespace

void addFigureCommand(CLI::App& app, int& exitCode) {
  CLI::App* figure = app.add_subcommand("figure", "Regenerate the thesis' figures on our data");
  figure->require_subcommand(1);
  auto args = std::make_shared<CoverageArgs>();
  CLI::App* coverage = figure->add_subcommand(
      "db-coverage", "Figure 4-5: nearest-neighbour distance versus database size");
  coverage->add_option("--db", args->database, "Database (its prefixes are the smaller sizes)")->required();
  coverage->add_option("--garment", args->garment, "Garment file");
  coverage->add_option("--sizes", args->sizes, "Database sizes")->delimiter(',')->capture_default_str();
  coverage->add_option("--queries", args->queries, "Random query poses")->capture_default_str();
  coverage->add_option("--png", args->png, "Write the plot");
  coverage->add_option("--csv", args->csv, "Write the numbers");
  coverage->callback([args, &exitCode] { exitCode = runCoverage(*args); });
  addChapter4Command(*figure, exitCode);
}

}  // namespace chromocap::cli
