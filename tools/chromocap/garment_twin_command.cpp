// chromocap garment twin: the glove for the other hand (two-hand tracking). The §3.3 pairs are
// searched on the other hand's images; the colours are the twin's own ten, mapped onto the
// pairs so that the two gloves differ at every patch (tools/garment/twin_garment.h).
#include "commands.h"

#include "assets.h"
#include "chart_sources.h"
#include "colour_assignment.h"
#include "hand_images.h"
#include "twin_garment.h"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>

namespace chromocap::cli {
namespace {

struct TwinArgs {
  std::string twin;
  std::string output;
  std::string name = "glove20-right";
  HandSide hand = HandSide::kRight;
  garment::ChartSource chart;
  std::uint64_t tries = 1'000'000;
  std::uint64_t seed = 1;
  int images = 2000;
  std::uint64_t imageSeed = 33;
};

int fail(const std::string& message, int code) {
  std::cerr << "chromocap garment twin: " << message << "\n";
  return code;
}

int runTwin(const TwinArgs& a) {
  Result<Garment> twin = eval::loadGarment(a.twin.empty() ? eval::defaultGarmentPath() : a.twin);
  if (!twin) return fail(twin.message(), 2);
  Result<garment::ChartDistances> d = garment::loadChartDistances(a.chart);
  if (!d) return fail(d.message(), 2);
  Result<std::array<int, kColourCount>> hues = garment::chartHuesOf(*twin, d->matrix.n);
  if (!hues) return fail(hues.message(), 2);
  garment::DistanceMatrix colours{kColourCount, {}};
  for (int i = 0; i < kColourCount; ++i)
    for (int j = 0; j < kColourCount; ++j)
      colours.d.push_back(d->matrix.at((*hues)[static_cast<std::size_t>(i)], (*hues)[static_cast<std::size_t>(j)]));

  const auto t0 = std::chrono::steady_clock::now();
  garment::HandImageOptions imageOptions;
  imageOptions.count = a.images;
  imageOptions.seed = a.imageSeed;
  Result<std::vector<garment::TinyPatchImage>> images =
      garment::renderHandImages(HandModel::create(190.0f, a.hand), imageOptions);
  if (!images) return fail(images.message(), 1);
  const garment::PatchDistances amd = garment::averageMinimalDistances(*images);
  const garment::AssignmentResult r = garment::searchAssignment(amd, {a.tries, a.seed});
  std::printf("%s hand: best of %llu random assignments on %zu images: S(a) = %.3f px; %s on the same images: %.3f px\n",
              toString(a.hand), static_cast<unsigned long long>(a.tries), images->size(), r.score,
              twin->name.c_str(), garment::assignmentScore(amd, garment::pairingOf(*twin)));
  const garment::TwinLabelling l = garment::labelTwinPairs(amd, r.pairing, colours, *twin);
  std::printf("against %s: smallest per-patch colour distance %.2f sigma (%d patches share a colour); "
              "adjacent patches: smallest separation %.2f sigma; %.1f s\n",
              twin->name.c_str(), l.minTwinSeparation, l.sharedPatches, l.minAdjacentSeparation,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  const Garment g = garment::buildTwinGarment(a.name, *twin, r.pairing, l);
  const std::string text = formatGarment(g);
  if (Result<Garment> check = parseGarment(text, a.output); !check) return fail("internal: " + check.message(), 1);
  if (Status s = eval::writeTextFile(a.output, text); !s) return fail(s.message(), 1);
  std::cout << "wrote " << a.output << "\n";
  return 0;
}

}  // namespace

void addGarmentTwinCommand(CLI::App& garmentCommand, int& exitCode) {
  auto args = std::make_shared<TwinArgs>();
  CLI::App* c = garmentCommand.add_subcommand(
      "twin", "The glove for the other hand: the same ten colours, pairs by §3.3, told apart at every patch");
  c->add_option("--twin", args->twin, "The first hand's garment (default: deploy/garments/glove20.garment)");
  c->add_option("-o,--output", args->output, "Garment file to write")->required();
  c->add_option("--name", args->name, "Garment name")->capture_default_str();
  c->add_option("--hand", args->hand, "The hand the new glove is for: left or right")
      ->transform(CLI::CheckedTransformer(std::map<std::string, HandSide>{{"left", HandSide::kLeft}, {"right", HandSide::kRight}}))
      ->capture_default_str();
  c->add_option("--chart", args->chart.chartFiles, "Chart model file(s) for the §3.1 distances (default: simulate)");
  c->add_option("--tries", args->tries, "Random assignments (§3.3)")->capture_default_str();
  c->add_option("--seed", args->seed, "Search seed")->capture_default_str();
  c->add_option("--images", args->images, "Hand images for the patch distances")->capture_default_str();
  c->add_option("--image-seed", args->imageSeed, "Pose seed of the hand images")->capture_default_str();
  c->callback([args, &exitCode] { exitCode = runTwin(*args); });
}

}  // namespace chromocap::cli
