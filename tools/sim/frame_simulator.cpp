#include "sim/frame_simulator.h"

#include <vector>

namespace chromocap::sim {

namespace {

constexpr double kPoseFps = 30.0;  // frame clock of renderPose()

}  // namespace

void exposureTimes(int frameIndex, double fps, float exposureFraction, std::span<double> times) {
  const double centre = frameIndex / fps;
  const double exposure = static_cast<double>(exposureFraction) / fps;
  const auto n = static_cast<double>(times.size());
  for (std::size_t s = 0; s < times.size(); ++s) {
    times[s] = centre + exposure * ((static_cast<double>(s) + 0.5) / n - 0.5);
  }
}

FrameSimulator::FrameSimulator(const HandModel& model, const Garment& garment, SimulationConfig config)
    : model_(model),
      garment_(garment),
      formation_(config, linearPalette(garment_)),
      rasterizer_(formation_.config().camera.width, formation_.config().camera.height,
                  static_cast<int>(model.mesh().vertices.size())),
      projected_(model.mesh().vertices.size()),
      patchIds_(formation_.config().camera.width, formation_.config().camera.height),
      triangles_(formation_.config().camera.width, formation_.config().camera.height) {
  model_.pose(HandModel::neutralPose(), posed_);  // sizes the posed buffers once
  garmentAlbedo(garment_, albedo_, 0, colourOfPatch_);
}

SimulatedFrame FrameSimulator::renderPose(const HandPose& pose, int frameIndex) {
  return renderExposure(std::span<const HandPose>(&pose, 1), pose, frameIndex, frameIndex / kPoseFps);
}

void FrameSimulator::rasterize(const HandPose& pose, const Vec2f& pixelOffset) {
  model_.pose(pose, posed_);
  CameraIntrinsics cam = config().camera;
  cam.cx += pixelOffset.x();
  cam.cy += pixelOffset.y();
  projectVertices(posed_.vertices, cam, projected_);
  rasterizer_.render(model_.mesh(), posed_, cam, {patchIds_.view(), triangles_.view(), {}});
}

SimulatedFrame FrameSimulator::renderExposure(std::span<const HandPose> samples, const HandPose& sharp,
                                              int frameIndex, double timeSeconds) {
  const CameraIntrinsics& cam = config().camera;
  SimulatedFrame frame;
  frame.index = frameIndex;
  frame.timeSeconds = timeSeconds;
  GroundTruth& truth = frame.truth;
  truth.pose = sharp;
  model_.forwardKinematics(sharp, truth.joints3);
  for (int j = 0; j < kJointCount; ++j) {
    const Vec3f& p = truth.joints3[static_cast<std::size_t>(j)];
    truth.joints2[static_cast<std::size_t>(j)] = cam.project(p.cast<double>()).cast<float>();
  }

  // The sharp pose decides the ground truth and where distractors and occluders go.
  rasterize(sharp, Vec2f::Zero());
  truth.patchIds = patchIds_;
  const PixelRect hand = idBounds(patchIds_);
  formation_.beginExposure(hand);
  truth.distractorContact = formation_.distractorWithin(truth.patchIds, kContactPixels);

  // Sub-frames x sub-pixel jitters: the scene plus, at each sample's hand pixels,
  // (hand - scene) / samples. Jittering the image by sub-pixel offsets anti-aliases the edges.
  const std::span<const HandPose> poses = samples.empty() ? std::span<const HandPose>(&sharp, 1) : samples;
  const int jitters = config().antialiasing;
  const float weight = 1.0f / static_cast<float>(poses.size() * static_cast<std::size_t>(jitters));
  for (const HandPose& q : poses) {
    for (int j = 0; j < jitters; ++j) {
      rasterize(q, jitterOffset(j, jitters));
      formation_.addShadedMesh(model_.mesh(), posed_, projected_, triangles_, albedo_, weight);
    }
  }

  formation_.finishExposure(hand, frameIndex, frame.image);
  truth.colourIds = Image<std::uint8_t>(cam.width, cam.height);
  for (int y = 0; y < cam.height; ++y) {
    for (int x = 0; x < cam.width; ++x) {
      std::uint8_t& id = truth.patchIds.at(x, y);
      if (formation_.occluded().at(x, y)) id = kBackground;
      truth.colourIds.at(x, y) = id <= kPatchCount ? colourOfPatch_[id] : kBackground;
    }
  }
  return frame;
}

}  // namespace chromocap::sim
