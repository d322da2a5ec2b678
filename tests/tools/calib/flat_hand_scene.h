// Simulated frames of §6.1.1's hand-size calibration: a hand of known length lying flat, palm
// down, on a known desk plane seen obliquely (as `chromocap calibrate simulate`'s desk), its
// palm joints (hand_size.h's palmHeightMm) exactly 10 mm above the desk.
#pragma once

#include "hand_size.h"
#include "planar_render.h"
#include "sim/frame_simulator.h"

#include "chromocap/garment.h"
#include "chromocap/hand_model.h"
#include "chromocap/profile.h"

#include <vector>

namespace chromocap::testing {

// 45 degrees below the camera, 550 mm away at its centre (calibrate_simulate.cpp's desk).
inline DeskPlane flatHandDesk() { return calib::targetPose(Vec2d(150, 100), 550.0, -0.8, 0.1, 0.05); }

// The wrist over desk point (150, 40) mm, the palm 10 mm above the desk.
inline HandPose flatHandPose(const HandModel& model, const DeskPlane& desk) {
  return calib::flatHandOnDesk(model, desk, Vec2d(150, 40), 10.0);
}

// `count` frames (independent sensor noise) of a `lengthMm` hand flat on the desk.
inline std::vector<RgbImage> flatHandFrames(float lengthMm, const Garment& garment, int count) {
  const HandModel model = HandModel::create(lengthMm);
  sim::SimulationConfig config;
  config.background = sim::BackgroundKind::Desk;
  config.antialiasing = 2;
  config.seed = 5;
  sim::FrameSimulator simulator(model, garment, config);
  const HandPose q = flatHandPose(model, flatHandDesk());
  std::vector<RgbImage> frames;
  for (int i = 0; i < count; ++i) frames.push_back(simulator.renderPose(q, i).image);
  return frames;
}

}  // namespace chromocap::testing
