// chromocap simulate: render a synthetic glove sequence to PNG frames plus ground truth.
#include "commands.h"
#include "sim_options.h"

#include "assets.h"
#include "sequence.h"

#include "chromocap/platform/png_file.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

namespace chromocap::cli {

namespace {

struct SimulateArgs {
  std::string sequence = "medley";
  std::string output;
  std::string garment;
  float handLength = 190.0f;
  SimOptions sim;
};

nlohmann::json truthJson(const sim::SimulatedFrame& f) {
  nlohmann::json j;
  j["frame"] = f.index;
  j["time"] = f.timeSeconds;
  j["dofs"] = std::vector<float>(f.truth.pose.data(), f.truth.pose.data() + kDofCount);
  auto& joints3 = j["joints3"] = nlohmann::json::array();
  auto& joints2 = j["joints2"] = nlohmann::json::array();
  for (int i = 0; i < kJointCount; ++i) {
    joints3.push_back({f.truth.joints3[i].x(), f.truth.joints3[i].y(), f.truth.joints3[i].z()});
    joints2.push_back({f.truth.joints2[i].x(), f.truth.joints2[i].y()});
  }
  return j;
}

int runSimulate(const SimulateArgs& a) {
  Result<Garment> garment = eval::loadGarment(a.garment.empty() ? eval::defaultGarmentPath() : a.garment);
  if (!garment) {
    std::cerr << "chromocap simulate: " << garment.message() << "\n";
    return 2;
  }
  Result<poses::Sequence> seq = a.sim.sequence(a.sequence);
  if (!seq) {
    std::cerr << "chromocap simulate: " << seq.message() << "\n";
    return 2;
  }
  std::error_code ec;
  std::filesystem::create_directories(a.output, ec);
  if (ec) {
    std::cerr << "chromocap simulate: " << a.output << ": " << ec.message() << "\n";
    return 1;
  }
  const HandModel model = HandModel::create(a.handLength);
  sim::FrameSimulator simulator(model, *garment, a.sim.config());
  std::ostringstream truth;
  for (int i = 0; i < seq->frameCount(); ++i) {
    const sim::SimulatedFrame frame = simulator.render(*seq, i);
    char name[64];
    std::snprintf(name, sizeof name, "/frame-%05d.png", i);
    if (Status s = platform::writePng(a.output + name, frame.image.view()); !s) {
      std::cerr << "chromocap simulate: " << s.message() << "\n";
      return 1;
    }
    truth << truthJson(frame).dump() << "\n";
  }
  if (Status s = eval::writeTextFile(a.output + "/truth.jsonl", truth.str()); !s) {
    std::cerr << "chromocap simulate: " << s.message() << "\n";
    return 1;
  }
  std::cout << "wrote " << seq->frameCount() << " frames and truth.jsonl to " << a.output << "\n";
  return 0;
}

}  // namespace

void addSimulateCommand(CLI::App& app, int& exitCode) {
  auto args = std::make_shared<SimulateArgs>();
  CLI::App* cmd = app.add_subcommand("simulate", "Render a synthetic glove sequence (PNG frames + truth.jsonl)");
  cmd->add_option("-o,--output", args->output, "Output folder")->required();
  cmd->add_option("--sequence", args->sequence, "rigid | open-close | jiggle | alphabet | medley")->capture_default_str();
  cmd->add_option("--garment", args->garment, "Garment file (default: deploy/garments/glove20.garment)");
  cmd->add_option("--hand-length", args->handLength, "Hand length in mm")->capture_default_str();
  args->sim.addTo(*cmd);
  cmd->callback([args, &exitCode] { exitCode = runSimulate(*args); });
}

}  // namespace chromocap::cli
