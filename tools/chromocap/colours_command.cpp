// chromocap colours: fit the Gaussian colour model (§5.2).
#include "commands.h"

#include "assets.h"
#include "colour_calibration.h"
#include "colours_fit.h"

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

  auto real = std::make_shared<ColoursFitArgs>();
  CLI::App* fitReal = colours->add_subcommand(
      "fit", "Fit the colour model of your glove from photographs (§5.2): from label images (--labels),\n"
             "or from a box around the open hand (--box: chrominance peaks aligned with the garment's\n"
             "colours); prints each colour's separation, writes the model, an overlay and the profile");
  fitReal->add_option("--photo", real->photos, "Photograph(s) of the glove (PNG); --box uses the first");
  fitReal->add_option("--source", real->source,
                      "Or take the photograph from a camera (v4l2:/dev/video0, libcamera:0, ...) with --box:\n"
                      "hold the open hand in the box during the countdown, watching --preview");
  fitReal->add_option("--countdown", real->countdown, "--source: frames before the photograph is taken")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  fitReal->add_option("--preview", real->preview,
                      "--source: PNG rewritten during the countdown, the frame with the box outlined");
  fitReal->add_option("--save-photo", real->savePhoto, "--source: keep the photograph taken (PNG), for --photo later");
  fitReal->add_option("--labels", real->labels,
                      "Label image per photo: grey PNG, pixel value = colour id (0 = unlabelled)");
  fitReal->add_option("--box", real->box,
                      "X,Y,W,H: box around the open hand in the first photo; 'auto': found by §5.1's uniformity");
  fitReal->add_option("--white-patch", real->whitePatch,
                      "X,Y,W,H of a grey card in the first photo: manual white balance");
  fitReal->add_option("--reference", real->reference,
                      "Reference colour model: align to its colours and solve the W onto it (§5.2)");
  fitReal->add_option("--garment", real->garment, "Garment file (default: deploy/garments/glove20.garment)");
  fitReal->add_option("-o,--output", real->output, "Colour model file to write")->required();
  fitReal->add_option("--profile", real->profile, "Calibration profile to write the colours and W into");
  fitReal->add_option("--overlay", real->overlay, "PNG: the first photo classified with the model");
  fitReal->callback([real, &exitCode] { exitCode = runColoursFit(*real); });
}

}  // namespace chromocap::cli
