// The frame simulators' settings (frame_simulator.h states the image formation they drive):
// camera, lights, noise, blur, background, distractors, occluders, seed.
#pragma once

#include "chromocap/camera.h"
#include "chromocap/status.h"
#include "chromocap/types.h"
#include "sim/scene_2d.h"

#include <cstdint>
#include <vector>

namespace chromocap::sim {

struct Light {
  Vec3f direction = Vec3f(0, 0, -1);  // camera frame, from the surface toward the light
  Vec3f colour{1, 1, 1};
  float intensity = 1.0f;
};

// One key light above and to the left of the camera.
inline Light defaultKeyLight() { return {Vec3f(-0.3f, -0.6f, -1.0f).normalized(), {1, 1, 1}, 0.75f}; }

struct SimulationConfig {
  using Background = BackgroundKind;

  CameraIntrinsics camera;                          // 640x480 default
  std::vector<Light> lights{defaultKeyLight()};     // mixed lights = several colours
  Vec3f ambient{0.25f, 0.25f, 0.25f};
  float noiseSigma = 2.0f;      // sensor read noise, 8-bit units (standard deviation)
  float shotNoise = 0.02f;      // signal-dependent noise: variance added per 8-bit unit of value
  int motionBlurSamples = 1;    // sub-frame poses averaged over the exposure
  float exposureFraction = 0.5f;  // of the frame period
  int antialiasing = 1;         // sub-pixel jittered renders per sub-frame (4: smooth glove edges)
  Background background = Background::Desk;
  bool distractors = false;     // a Rubik's-cube-like block and a striped mousepad, glove colours
  DistractorPlacement distractorPlacement = DistractorPlacement::kStatic;  // scene_2d.h
  int occluders = 0;            // objects in front of the hand (alternately a pen and a mug)
  std::uint64_t seed = 1;
};

// Names the first invalid field, e.g. "SimulationConfig.motionBlurSamples must be 1..64 (got 0)".
Status validate(const SimulationConfig& config);

// Out-of-range values clamped (validate() names them instead).
SimulationConfig sanitised(SimulationConfig c);

}  // namespace chromocap::sim
