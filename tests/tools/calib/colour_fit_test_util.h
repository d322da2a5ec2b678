// Simulated photographs of the glove for the colour-fitting tests and the docs figures.
#pragma once

#include "pose_library.h"
#include "sim/frame_simulator.h"

#include "chromocap/garment.h"
#include "chromocap/hand_model.h"

#include <string>

namespace chromocap::calib::testing {

struct Illuminant {
  std::string name;
  Vec3f colour;  // linear RGB of key light and ambient
};

// Warm tungsten (about 2800 K), neutral daylight, cool LED (about 6500 K, blue-heavy): the light
// colours the user's room may have.
inline Illuminant tungsten() { return {"tungsten", Vec3f(1.0f, 0.72f, 0.42f)}; }
inline Illuminant neutral() { return {"neutral", Vec3f(1.0f, 1.0f, 1.0f)}; }
inline Illuminant coolLed() { return {"cool-led", Vec3f(0.78f, 0.92f, 1.15f)}; }

inline const HandModel& handModel() {
  static const HandModel m = HandModel::create();
  return m;
}

// The open hand held up in the middle of the view, palm to the camera (or the back with `back`),
// turned a little so the side patches show too.
inline HandPose openHand(bool back) {
  HandPose q = HandModel::neutralPose();
  if (const poses::NamedPose* open = poses::findPose("spread")) q.tail<kDofCount - 6>() = open->pose.tail<kDofCount - 6>();
  q[dof::kTz] = 520.0f;
  if (back) q[dof::kRy] = std::numbers::pi_v<float>;
  q[dof::kRx] += 0.15f;
  return q;
}

inline sim::SimulationConfig scene(const Illuminant& light, sim::BackgroundKind background, bool clutter,
                                   std::uint64_t seed) {
  sim::SimulationConfig c;
  c.lights = {sim::defaultKeyLight()};
  c.lights[0].colour = light.colour;
  c.ambient = 0.25f * light.colour;
  c.background = background;
  c.distractors = clutter;
  c.occluders = clutter ? 1 : 0;
  c.antialiasing = 2;
  c.seed = seed;
  return c;
}

}  // namespace chromocap::calib::testing
