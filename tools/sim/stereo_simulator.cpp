// The simulator's stereo rig (stereo_simulator.h).
#include "sim/stereo_simulator.h"

#include <algorithm>
#include <string>

namespace chromocap::sim {

SimulationConfig secondCameraConfig(const SimulationConfig& first, const StereoCamera& rig) {
  SimulationConfig c = first;
  c.camera = rig.camera;
  for (Light& l : c.lights) l.direction = (rig.rotation.cast<float>() * l.direction).normalized();
  c.seed = first.seed * 0x9E3779B97F4A7C15ull + 0x2545F4914F6CDD1Dull;  // its own noise stream
  return c;
}

StereoFrameSimulator::StereoFrameSimulator(const HandModel& model, const Garment& garment,
                                           const SimulationConfig& first, const StereoCamera& rig,
                                           double offsetSeconds)
    : first_(model, garment, first),
      second_(model, garment, secondCameraConfig(first, rig)),
      rig_(rig),
      offset_(std::clamp(offsetSeconds, -0.1, 0.1)) {}

Status validateStereoOffset(double offsetMs) {
  if (!(offsetMs >= 0.0 && offsetMs <= kMaxStereoOffsetMs))
    return Status::error("stereo offset: " + std::to_string(offsetMs) + " ms is outside 0.." +
                         std::to_string(static_cast<int>(kMaxStereoOffsetMs)) +
                         " ms (§6.1.2's unsynchronised webcams)");
  return Status::ok();
}

}  // namespace chromocap::sim
