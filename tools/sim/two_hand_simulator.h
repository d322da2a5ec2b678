// Two gloved hands in one frame (issue 11): the photometric model of frame_simulator.h applied
// to both hands at once, each with its own model (left, or the mirrored right), garment and
// pose, z-buffered against each other so that a hand in front hides the one behind, with
// ground truth per hand.
//
// The two meshes are rendered as one: hand 1's patch ids are offset by kPatchCount in the
// combined id map, so one depth test decides every pixel between and within the hands. The
// shading, lights, backgrounds, distractors, occluders and noise are FrameSimulator's own
// (image_formation.h, the same SimulationConfig); a frame depends only on the models, garments,
// config and the poses and frame index.
#pragma once

#include "sim/frame_simulator.h"

#include <array>
#include <span>
#include <vector>

namespace chromocap::sim {

struct SimulatedHand {
  const HandModel* model = nullptr;  // must outlive the simulator
  Garment garment;
};

struct TwoHandFrame {
  RgbImage image;
  // Per hand: pose, joints, and the pixels where that hand is seen (hidden by the other hand or
  // an occluder: background in its maps).
  std::array<GroundTruth, 2> truth;
  int index = 0;
  double timeSeconds = 0.0;
};

class TwoHandSimulator {
 public:
  TwoHandSimulator(std::array<SimulatedHand, 2> hands, SimulationConfig config);

  // Frame `frameIndex` of anything with `std::array<HandPose, 2> at(double) const` and
  // `fps()` (tools/poses' TwoHandSequence), blurred over the exposure.
  template <typename SequenceLike>
  TwoHandFrame render(const SequenceLike& seq, int frameIndex) {
    const double fps = static_cast<double>(seq.fps());
    std::vector<double> times(static_cast<std::size_t>(config().motionBlurSamples));
    exposureTimes(frameIndex, fps, config().exposureFraction, times);
    std::vector<std::array<HandPose, 2>> poses;
    for (double t : times) poses.push_back(seq.at(t));
    const double centre = frameIndex / fps;
    return renderExposure(poses, seq.at(centre), frameIndex, centre);
  }

  TwoHandFrame renderExposure(std::span<const std::array<HandPose, 2>> samples,
                              const std::array<HandPose, 2>& sharp, int frameIndex,
                              double timeSeconds);

  const SimulationConfig& config() const { return formation_.config(); }

 private:
  void rasterize(const std::array<HandPose, 2>& poses, const Vec2f& pixelOffset);

  std::array<SimulatedHand, 2> hands_;
  ImageFormation formation_;  // the config, scene, shading, occluders and encoding
  Mesh mesh_;                 // both hands; hand 1's triangles and patch ids offset
  std::size_t split_ = 0;     // first vertex of hand 1
  std::array<PosedMesh, 2> posedHand_;
  PosedMesh posed_;           // both, camera frame
  std::vector<Vec2f> projected_;
  Rasterizer rasterizer_;
  Image<std::uint8_t> patchIds_;     // 0, 1..20 hand 0, 21..40 hand 1
  Image<std::int32_t> triangles_;
  std::array<Vec3f, 2 * kPatchCount + 1> albedo_{};
  std::array<std::array<std::uint8_t, kPatchCount + 1>, 2> colourOfPatch_{};
};

}  // namespace chromocap::sim
