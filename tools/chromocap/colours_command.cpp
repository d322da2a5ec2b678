// chromocap colours: fit the Gaussian colour model (§5.2).
#include "commands.h"

#include "assets.h"
#include "colour_calibration.h"

#include <iostream>
#include <memory>

namespace chromocap::cli {

namespace {

struct ColoursArgs {
  std::string output;
  std::string garment;
  float handLength = 190.0f;
  int frames = 6;
  std::uint64_t seed = 7001;
};

int runFitSim(const ColoursArgs& a) {
  Result<Garment> garment = eval::loadGarment(a.garment.empty() ? eval::defaultGarmentPath() : a.garment);
  if (!garment) {
    std::cerr << "chromocap colours: " << garment.message() << "\n";
    return 2;
  }
  const HandModel model = HandModel::create(a.handLength);
  Result<ColourModel> colours = eval::fitColourModelFromSimulation(model, *garment, a.frames, a.seed);
  if (!colours) {
    std::cerr << "chromocap colours: " << colours.message() << "\n";
    return 1;
  }
  if (Status s = eval::writeTextFile(a.output, formatColourModel(*colours)); !s) {
    std::cerr << "chromocap colours: " << s.message() << "\n";
    return 1;
  }
  std::cout << "wrote " << a.output << "\n";
  return 0;
}

}  // namespace

void addColoursCommand(CLI::App& app, int& exitCode) {
  CLI::App* colours = app.add_subcommand("colours", "Colour model of the garment (§5.2)");
  colours->require_subcommand(1);
  auto args = std::make_shared<ColoursArgs>();
  CLI::App* fit = colours->add_subcommand(
      "fit-sim", "Fit one Gaussian per glove colour on simulated frames labelled by ground truth");
  fit->add_option("-o,--output", args->output, "Colour model file to write")->required();
  fit->add_option("--garment", args->garment, "Garment file (default: deploy/garments/glove20.garment)");
  fit->add_option("--frames", args->frames, "Calibration frames")->capture_default_str();
  fit->add_option("--seed", args->seed, "Simulation seed")->capture_default_str();
  fit->callback([args, &exitCode] { exitCode = runFitSim(*args); });
}

}  // namespace chromocap::cli
