// The shirt in two cameras (ch. 6, §6.1.2): renders the posed upper body into both views of a
// StereoRig with ground truth (host-side, as frame_simulator.h for the glove). It reuses the
// core rasterizer, the glove simulator's backgrounds, sRGB encoding and noise model.
//
// Image formation (linear light): a shirt pixel is albedo(patch) * (ambient + sum over lights
// of colour * intensity * max(0, n . L)); the uncovered head and hands are skin-coloured; the
// background is the glove simulator's clutter, lit by the same lights. Then sRGB, Gaussian
// read + shot noise, 8 bits.
//
// Lighting (§6.3's mixed-light stress test): `lamp` adds a tungsten lamp whose intensity
// swells and fades with period lampPeriodSeconds, so the shirt's colours drift as in the
// thesis' basketball court; adaptive white balance (§5.3.5) is what keeps them classifiable.
//
// Unsynchronised webcams (§6.1.2, "off by as much as 30 ms"): view 1 shows the motion
// `view1DelaySeconds` later than view 0; the ground truth is view 0's instant.
#pragma once

#include "chromocap/body_model.h"
#include "chromocap/body_rig.h"
#include "chromocap/garment.h"
#include "chromocap/image.h"
#include "chromocap/rasterizer.h"
#include "sim/colour_space.h"
#include "sim/frame_simulator.h"
#include "sim/painter.h"

#include <array>
#include <cstdint>

namespace chromocap::sim {

// Two 640x480 cameras (f = 600 px) 2 m apart at head height, each turned toward a point 3 m in
// front of the rig's centre (the stage origin).
StereoRig standardStereoRig();

struct BodySimulationConfig {
  StereoRig rig = standardStereoRig();
  Light key{Vec3f(-0.2f, -0.7f, -1.0f).normalized(), {1, 1, 1}, 0.7f};
  Vec3f ambient{0.3f, 0.3f, 0.3f};
  bool lamp = false;                 // the tungsten lamp above
  Vec3f lampColour{1.0f, 0.62f, 0.32f};
  float lampIntensity = 0.9f;        // at its peak
  double lampPeriodSeconds = 6.0;
  float noiseSigma = 2.0f;
  float shotNoise = 0.02f;
  double view1DelaySeconds = 0.0;    // 0..0.05
  BackgroundKind background = BackgroundKind::Clutter;
  std::uint64_t seed = 1;
};

struct BodyViewTruth {
  BodyJoints2 joints2 = zeroJoints<BodyJoints2>();        // camera.project of the ground-truth joints
  Image<std::uint8_t> patchIds;   // 0 or 1..kPatchCount (skin is 0)
  Image<std::uint8_t> colourIds;  // 0 or 1..kColourCount
};

struct BodyFrame {
  std::array<RgbImage, kBodyViews> images;
  BodyPose pose = BodyPose::Zero();  // stage frame, view 0's instant
  BodyJoints3 joints3 = zeroJoints<BodyJoints3>();           // stage frame, mm
  std::array<BodyViewTruth, kBodyViews> views;
  int index = 0;
  double timeSeconds = 0.0;
};

class BodySimulator {
 public:
  BodySimulator(const BodyModel& model, const Garment& garment, BodySimulationConfig config);

  // Frame `index` of anything with `BodyPose at(double) const` and `double fps() const`.
  template <typename SequenceLike>
  BodyFrame render(const SequenceLike& seq, int index) {
    const double t = index / seq.fps();
    return renderPoses({seq.at(t), seq.at(t + config_.view1DelaySeconds)}, index, t);
  }
  // poses[v] is what view v sees (stage frame); the truth is poses[0].
  BodyFrame renderPoses(const std::array<BodyPose, kBodyViews>& poses, int index, double seconds);

  const BodySimulationConfig& config() const { return config_; }
  // The lights' irradiance on a surface of normal n (camera frame of view v) at time t.
  Vec3f irradiance(const Vec3f& n, double seconds) const;

 private:
  void renderView(int view, const BodyPose& stagePose, double seconds, RgbImage& out,
                  BodyViewTruth& truth, int index);

  const BodyModel& model_;
  BodySimulationConfig config_;
  Rasterizer rasterizer_;
  PosedMesh posed_;
  Image<std::uint8_t> patchIds_;
  Image<std::int32_t> triangles_;
  std::array<LinearImage, kBodyViews> background_;
  std::array<Vec3f, kPatchCount + 1> albedo_{};
  std::array<std::uint8_t, kPatchCount + 1> colourOfPatch_{};
  SrgbEncoder encoder_;
};

}  // namespace chromocap::sim
