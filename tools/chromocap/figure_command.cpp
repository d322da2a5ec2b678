// chromocap figure db-coverage: Figure 4-5 (nearest-neighbour distance versus database size).
#include "commands.h"

#include "assets.h"
#include "coverage.h"
#include "overlay.h"

#include "chromocap/platform/mapped_file.h"
#include "chromocap/platform/png_file.h"

#include <algorithm>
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
  const int width = 900, height = 560, left = 90, right = 30, top = 60, bottom = 70;
  RgbImage image(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      p[0] = p[1] = p[2] = 255;
    }
  double yMax = 1.0;
  for (const auto& p : points) yMax = std::max({yMax, p.poseNnMm, p.imageNnMm});
  yMax = std::ceil(yMax / 10.0) * 10.0;
  const double xMin = std::log10(static_cast<double>(points.front().size));
  const double xMax = std::log10(static_cast<double>(points.back().size));
  auto at = [&](double size, double mm) {
    const double fx = xMax > xMin ? (std::log10(size) - xMin) / (xMax - xMin) : 0.5;
    return Vec2f(static_cast<float>(left + fx * (width - left - right)),
                 static_cast<float>(height - bottom - mm / yMax * (height - top - bottom)));
  };
  const eval::Rgb black{0, 0, 0}, grey{200, 200, 200}, blue{30, 80, 220}, red{220, 40, 40};
  for (int i = 0; i <= 5; ++i) {
    const double mm = yMax * i / 5.0;
    eval::drawLine(image, at(points.front().size, mm), at(points.back().size, mm), grey, 1.0f);
    eval::drawLabel(image, 10, static_cast<int>(at(points.front().size, mm).y()) - 7,
                    std::to_string(static_cast<int>(mm)).c_str(), black, 2);
  }
  for (const auto& p : points)
    eval::drawLabel(image, static_cast<int>(at(static_cast<double>(p.size), 0).x()) - 20, height - bottom + 12,
                    std::to_string(p.size).c_str(), black, 2);
  eval::drawLine(image, at(points.front().size, 0), at(points.back().size, 0), black, 2.0f);
  eval::drawLine(image, at(points.front().size, 0), at(points.front().size, yMax), black, 2.0f);
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    eval::drawLine(image, at(points[i].size, points[i].poseNnMm), at(points[i + 1].size, points[i + 1].poseNnMm), blue, 3.0f);
    eval::drawLine(image, at(points[i].size, points[i].imageNnMm), at(points[i + 1].size, points[i + 1].imageNnMm), red, 3.0f);
  }
  eval::drawLabel(image, left, 12, "DISTANCE TO NEAREST NEIGHBOUR (MM) VS DATABASE SIZE", black, 2);
  eval::drawLabel(image, left, 34, "BLUE: POSE NN   RED: IMAGE NN", black, 2);
  eval::drawLabel(image, width / 2 - 120, height - 28, "DATABASE SIZE (LOG)", black, 2);
  return image;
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
}

}  // namespace chromocap::cli
