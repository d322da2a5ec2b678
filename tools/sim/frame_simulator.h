// The photometric frame simulator: renders the posed glove into an RGB camera frame with
// ground truth (host-side; not part of the embedded core). §6.1.1: a 640x480 camera; §5.1 /
// Figure 5-3: cluttered, colourful backgrounds with glove-coloured distractors.
//
// Image formation, in linear light:
//   hand pixel        albedo(patch) * (ambient + sum_l colour_l * intensity_l * max(0, n . L_l))
//                     with n interpolated from the posed vertex normals, albedo from the
//                     garment's sRGB colour converted to linear;
//   background pixel  reflectance * (ambient + sum_l colour_l * intensity_l * max(0, -L_l.z)),
//                     i.e. the flat scene faces the camera and sees the same lights;
//   motion blur       the mean over `motionBlurSamples` poses spread over the exposure, each
//                     rendered `antialiasing` times with sub-pixel jitter;
//   occluders         painted last, opaque, in front of everything;
// then sRGB-encoded to 8 bits with Gaussian noise of variance noiseSigma^2 + shotNoise * value
// (value in 8-bit units), rounded and clipped.
//
// Determinism: a frame depends only on the model, garment, config (including seed), the poses
// and the frame index. Noise streams are derived from (seed, frame index) with our own PRNG.
#pragma once

#include "chromocap/camera.h"
#include "chromocap/garment.h"
#include "chromocap/hand_model.h"
#include "chromocap/image.h"
#include "chromocap/rasterizer.h"
#include "chromocap/status.h"
#include "chromocap/types.h"
#include "sim/image_formation.h"
#include "sim/simulation_config.h"

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace chromocap::sim {

// Ground truth of the sharp (centre-of-exposure) pose. Occluded pixels are background in both
// id maps.
struct GroundTruth {
  HandPose pose = HandPose::Zero();
  Joints3 joints3{};                 // mm, camera frame
  Joints2 joints2{};                 // px, camera.project(joints3), distortion included
  Image<std::uint8_t> patchIds;      // 0 or 1..kPatchCount
  Image<std::uint8_t> colourIds;     // 0 or 1..kColourCount (the garment's patch colours)
  // A distractor lies under the sharp pose's glove pixels or within kContactPixels of them.
  bool distractorContact = false;
};

inline constexpr int kContactPixels = 3;

struct SimulatedFrame {
  RgbImage image;
  GroundTruth truth;
  int index = 0;
  double timeSeconds = 0.0;
};

// Sub-frame sample times of frame `frameIndex`: `samples` times centred on frameIndex / fps,
// evenly spread over exposureFraction / fps.
void exposureTimes(int frameIndex, double fps, float exposureFraction, std::span<double> times);

class FrameSimulator {
 public:
  // `config` should pass validate(); out-of-range values are clamped.
  FrameSimulator(const HandModel& model, const Garment& garment, SimulationConfig config);

  // Frame `frameIndex` of a sequence (anything with `HandPose at(double seconds) const` and
  // `double fps() const`, e.g. tools/poses' Sequence), blurred over the exposure.
  template <typename SequenceLike>
  SimulatedFrame render(const SequenceLike& seq, int frameIndex) {
    const double fps = static_cast<double>(seq.fps());
    std::vector<double> times(static_cast<std::size_t>(config().motionBlurSamples));
    exposureTimes(frameIndex, fps, config().exposureFraction, times);
    std::vector<HandPose> poses;
    for (double t : times) poses.push_back(seq.at(t));
    const double centre = frameIndex / fps;
    return renderExposure(poses, seq.at(centre), frameIndex, centre);
  }

  // A single pose, no blur. The frame time is frameIndex / 30 s.
  SimulatedFrame renderPose(const HandPose& pose, int frameIndex);

  // The general case: the mean of `samples` (sub-frame poses over the exposure; at least one)
  // with ground truth from `sharp`.
  SimulatedFrame renderExposure(std::span<const HandPose> samples, const HandPose& sharp,
                                int frameIndex, double timeSeconds);

  const SimulationConfig& config() const { return formation_.config(); }
  // The static background's reflectance (without distractors), for tests and tools.
  const LinearImage& backgroundReflectance() const { return formation_.backgroundReflectance(); }
  // The garment albedo of each patch in linear light (index 0 unused).
  const std::array<Vec3f, kPatchCount + 1>& patchAlbedo() const { return albedo_; }
  // Irradiance on a camera-facing surface with normal n under the configured lights.
  Vec3f irradiance(const Vec3f& normal) const { return formation_.irradiance(normal); }

 private:
  void rasterize(const HandPose& pose, const Vec2f& pixelOffset);

  HandModel model_;
  Garment garment_;
  ImageFormation formation_;  // the config, scene, shading, occluders and encoding
  Rasterizer rasterizer_;
  PosedMesh posed_;
  std::vector<Vec2f> projected_;
  Image<std::uint8_t> patchIds_;
  Image<std::int32_t> triangles_;
  std::array<Vec3f, kPatchCount + 1> albedo_{};
  std::array<std::uint8_t, kPatchCount + 1> colourOfPatch_{};
};

}  // namespace chromocap::sim
