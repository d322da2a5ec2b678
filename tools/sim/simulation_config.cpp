// SimulationConfig's checks: validate() names a bad field, sanitised() clamps it.
#include "sim/simulation_config.h"

#include <algorithm>
#include <string>

namespace chromocap::sim {

namespace {
constexpr int kMaxBlurSamples = 64;
}  // namespace

Status validate(const SimulationConfig& c) {
  const auto fail = [](const std::string& field, const std::string& rule, const std::string& got) {
    return Status::error("SimulationConfig." + field + " must be " + rule + " (got " + got + ")");
  };
  if (c.camera.width <= 0 || c.camera.height <= 0) {
    return fail("camera", "at least 1x1 pixels",
                std::to_string(c.camera.width) + "x" + std::to_string(c.camera.height));
  }
  if (!(c.camera.fx > 0.0) || !(c.camera.fy > 0.0)) return fail("camera.fx/fy", "positive", std::to_string(c.camera.fx));
  if (c.motionBlurSamples < 1 || c.motionBlurSamples > kMaxBlurSamples) {
    return fail("motionBlurSamples", "1..64", std::to_string(c.motionBlurSamples));
  }
  if (c.antialiasing < 1 || c.antialiasing > kMaxBlurSamples) {
    return fail("antialiasing", "1..64", std::to_string(c.antialiasing));
  }
  if (!(c.exposureFraction >= 0.0f && c.exposureFraction <= 1.0f)) {
    return fail("exposureFraction", "in [0, 1]", std::to_string(c.exposureFraction));
  }
  if (!(c.noiseSigma >= 0.0f)) return fail("noiseSigma", ">= 0", std::to_string(c.noiseSigma));
  if (!(c.shotNoise >= 0.0f)) return fail("shotNoise", ">= 0", std::to_string(c.shotNoise));
  if (c.occluders < 0) return fail("occluders", ">= 0", std::to_string(c.occluders));
  for (std::size_t i = 0; i < c.lights.size(); ++i) {
    const Light& l = c.lights[i];
    if (!(l.direction.norm() > 0.0f)) return fail("lights[" + std::to_string(i) + "].direction", "non-zero", "zero");
    if (!(l.intensity >= 0.0f)) return fail("lights[" + std::to_string(i) + "].intensity", ">= 0", std::to_string(l.intensity));
  }
  return Status::ok();
}

SimulationConfig sanitised(SimulationConfig c) {
  c.motionBlurSamples = std::clamp(c.motionBlurSamples, 1, kMaxBlurSamples);
  c.antialiasing = std::clamp(c.antialiasing, 1, kMaxBlurSamples);
  c.exposureFraction = std::clamp(c.exposureFraction, 0.0f, 1.0f);
  c.noiseSigma = std::max(c.noiseSigma, 0.0f);
  c.shotNoise = std::max(c.shotNoise, 0.0f);
  c.occluders = std::max(c.occluders, 0);
  for (Light& l : c.lights) {
    l.direction = l.direction.norm() > 0.0f ? l.direction.normalized() : Vec3f(0, 0, -1);
  }
  return c;
}

}  // namespace chromocap::sim
