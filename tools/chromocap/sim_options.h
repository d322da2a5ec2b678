// Options shared by the commands that simulate frames (simulate, track sim:, evaluate).
#pragma once

#include "assets.h"
#include "pose_file.h"
#include "sequence.h"
#include "sim/frame_simulator.h"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <map>
#include <string>

namespace chromocap::cli {

struct SimOptions {
  std::uint64_t seed = 1;
  std::uint64_t sequenceSeed = 0;  // 0: the simulation seed
  int frames = 90;
  std::string background = "desk";
  bool distractors = false;
  bool distractorsFollowHand = false;
  int occluders = 0;
  int blur = 1;
  float noise = 2.0f;
  std::string lighting = "neutral";
  std::string poses;  // a pose file (tools/poses/pose_file.h) instead of a built-in sequence

  void addTo(CLI::App& command) {
    command.add_option("--seed", seed, "Simulation seed")->capture_default_str();
    command.add_option("--sequence-seed", sequenceSeed,
                       "Seed of the built-in sequences' motion (default: the simulation seed)");
    command.add_option("--frames", frames, "Frames per sequence")->capture_default_str();
    command.add_option("--background", background, "plain | desk | clutter | colourful")
        ->check(CLI::IsMember({"plain", "desk", "clutter", "colourful"}))->capture_default_str();
    command.add_flag("--distractors", distractors,
                     "Add glove-coloured distractors (Figure 5-3), placed once per sequence");
    command.add_flag("--distractors-follow-hand", distractorsFollowHand,
                     "With --distractors: place them anew every frame clear of the hand (the old\n"
                     "simulator: they jump to spots against a moving hand)");
    command.add_option("--occluders", occluders, "Objects occluding the hand")->capture_default_str();
    command.add_option("--blur", blur, "Motion-blur sub-frame samples (1: none)")->capture_default_str();
    command.add_option("--noise", noise, "Sensor noise sigma, 8-bit units")->capture_default_str();
    command.add_option("--lighting", lighting,
                       "neutral | warm (tungsten) | cool (daylight LED) | mixed (warm key + cool fill)")
        ->check(CLI::IsMember({"neutral", "warm", "cool", "mixed"}))->capture_default_str();
    command.add_option("--poses", poses,
                       "Your own motion: a chromocap-poses text file (20 finger angles in degrees per\n"
                       "line, optionally tx ty tz rx ry rz; see tools/poses/pose_file.h)");
  }

  sim::SimulationConfig config() const {
    static const std::map<std::string, sim::BackgroundKind> kinds = {
        {"plain", sim::BackgroundKind::Plain}, {"desk", sim::BackgroundKind::Desk},
        {"clutter", sim::BackgroundKind::Clutter}, {"colourful", sim::BackgroundKind::Colourful}};
    sim::SimulationConfig c;
    c.seed = seed;
    c.background = kinds.at(background);
    c.distractors = distractors;
    c.distractorPlacement =
        distractorsFollowHand ? sim::DistractorPlacement::kFollowHand : sim::DistractorPlacement::kStatic;
    c.occluders = occluders;
    c.motionBlurSamples = blur;
    c.noiseSigma = noise;
    // Illuminant colours relative to the colour model's white (linear RGB).
    const Vec3f warm(1.0f, 0.78f, 0.5f), cool(0.78f, 0.9f, 1.1f);
    if (lighting == "warm") c.lights[0].colour = warm;
    if (lighting == "cool") c.lights[0].colour = cool;
    if (lighting == "mixed") {
      c.lights[0].colour = warm;
      c.lights.push_back({Vec3f(0.6f, -0.2f, -1.0f).normalized(), cool, 0.45f});
    }
    return c;
  }

  // The sequence to simulate: `name` (a built-in one), or the --poses file when given.
  Result<poses::Sequence> sequence(const std::string& name) const {
    const std::uint64_t motionSeed = sequenceSeed != 0 ? sequenceSeed : seed;
    if (poses.empty()) return poses::Sequence::make(name, frames, motionSeed);
    Result<std::string> text = eval::readTextFile(poses);
    if (!text) return text.status();
    Result<poses::PoseFile> file = poses::parsePoseFile(*text, poses);
    if (!file) return file.status();
    if (file->clampedValues > 0)
      std::fprintf(stderr, "%s: %d finger angles were outside the hand model's joint limits and were clamped\n",
                   poses.c_str(), file->clampedValues);
    return poses::Sequence::fromPoses(std::filesystem::path(poses).stem().string(), *file, motionSeed);
  }
};

}  // namespace chromocap::cli
