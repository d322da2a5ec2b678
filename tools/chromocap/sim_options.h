// Options shared by the commands that simulate frames (simulate, track sim:, evaluate).
#pragma once

#include "sim/frame_simulator.h"

#include <CLI/CLI.hpp>

#include <map>
#include <string>

namespace chromocap::cli {

struct SimOptions {
  std::uint64_t seed = 1;
  int frames = 90;
  std::string background = "desk";
  bool distractors = false;
  int occluders = 0;
  int blur = 1;
  float noise = 2.0f;

  void addTo(CLI::App& command) {
    command.add_option("--seed", seed, "Simulation seed")->capture_default_str();
    command.add_option("--frames", frames, "Frames per sequence")->capture_default_str();
    command.add_option("--background", background, "plain | desk | clutter | colourful")
        ->check(CLI::IsMember({"plain", "desk", "clutter", "colourful"}))->capture_default_str();
    command.add_flag("--distractors", distractors, "Add glove-coloured distractors (Figure 5-3)");
    command.add_option("--occluders", occluders, "Objects occluding the hand")->capture_default_str();
    command.add_option("--blur", blur, "Motion-blur sub-frame samples (1: none)")->capture_default_str();
    command.add_option("--noise", noise, "Sensor noise sigma, 8-bit units")->capture_default_str();
  }

  sim::SimulationConfig config() const {
    static const std::map<std::string, sim::BackgroundKind> kinds = {
        {"plain", sim::BackgroundKind::Plain}, {"desk", sim::BackgroundKind::Desk},
        {"clutter", sim::BackgroundKind::Clutter}, {"colourful", sim::BackgroundKind::Colourful}};
    sim::SimulationConfig c;
    c.seed = seed;
    c.background = kinds.at(background);
    c.distractors = distractors;
    c.occluders = occluders;
    c.motionBlurSamples = blur;
    c.noiseSigma = noise;
    return c;
  }
};

}  // namespace chromocap::cli
