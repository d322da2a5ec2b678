#include "sim/two_hand_simulator.h"

#include <algorithm>
#include <utility>
#include <vector>

namespace chromocap::sim {
namespace {

Mesh combine(const Mesh& a, const Mesh& b) {
  Mesh m = a;
  const auto offset = static_cast<std::uint32_t>(a.vertices.size());
  m.vertices.insert(m.vertices.end(), b.vertices.begin(), b.vertices.end());
  m.normals.insert(m.normals.end(), b.normals.begin(), b.normals.end());
  m.vertexBone.insert(m.vertexBone.end(), b.vertexBone.begin(), b.vertexBone.end());
  for (const auto& t : b.triangles) m.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  for (std::uint8_t p : b.trianglePatch) m.trianglePatch.push_back(static_cast<std::uint8_t>(p + kPatchCount));
  return m;
}

}  // namespace

TwoHandSimulator::TwoHandSimulator(std::array<SimulatedHand, 2> hands, SimulationConfig config)
    : hands_(std::move(hands)),
      formation_(config, linearPalette(hands_[0].garment)),  // hand 0's colours for distractors
      mesh_(combine(hands_[0].model->mesh(), hands_[1].model->mesh())),
      split_(hands_[0].model->mesh().vertices.size()),
      projected_(mesh_.vertices.size()),
      rasterizer_(formation_.config().camera.width, formation_.config().camera.height,
                  static_cast<int>(mesh_.vertices.size())),
      patchIds_(formation_.config().camera.width, formation_.config().camera.height),
      triangles_(formation_.config().camera.width, formation_.config().camera.height) {
  posed_.vertices.resize(mesh_.vertices.size());
  posed_.normals.resize(mesh_.normals.size());
  for (std::size_t h = 0; h < 2; ++h)
    garmentAlbedo(hands_[h].garment, albedo_, h * kPatchCount, colourOfPatch_[h]);
}

void TwoHandSimulator::rasterize(const std::array<HandPose, 2>& poses, const Vec2f& pixelOffset) {
  for (int h = 0; h < 2; ++h) {
    const auto k = static_cast<std::size_t>(h);
    hands_[k].model->pose(poses[k], posedHand_[k]);
    std::copy(posedHand_[k].vertices.begin(), posedHand_[k].vertices.end(), posed_.vertices.begin() + static_cast<std::ptrdiff_t>(h ? split_ : 0));
    std::copy(posedHand_[k].normals.begin(), posedHand_[k].normals.end(), posed_.normals.begin() + static_cast<std::ptrdiff_t>(h ? split_ : 0));
  }
  CameraIntrinsics cam = config().camera;
  cam.cx += pixelOffset.x();
  cam.cy += pixelOffset.y();
  projectVertices(posed_.vertices, cam, projected_);
  rasterizer_.render(mesh_, posed_, cam, {patchIds_.view(), triangles_.view(), {}});
}

TwoHandFrame TwoHandSimulator::renderExposure(std::span<const std::array<HandPose, 2>> samples,
                                              const std::array<HandPose, 2>& sharp, int frameIndex,
                                              double timeSeconds) {
  const CameraIntrinsics& cam = config().camera;
  TwoHandFrame frame;
  frame.index = frameIndex;
  frame.timeSeconds = timeSeconds;
  for (int h = 0; h < 2; ++h) {
    GroundTruth& truth = frame.truth[static_cast<std::size_t>(h)];
    truth.pose = sharp[static_cast<std::size_t>(h)];
    hands_[static_cast<std::size_t>(h)].model->forwardKinematics(truth.pose, truth.joints3);
    for (int j = 0; j < kJointCount; ++j)
      truth.joints2[static_cast<std::size_t>(j)] =
          cam.project(truth.joints3[static_cast<std::size_t>(j)].cast<double>()).cast<float>();
  }

  rasterize(sharp, Vec2f::Zero());
  const Image<std::uint8_t> sharpIds = patchIds_;
  const PixelRect hands = idBounds(sharpIds);
  formation_.beginExposure(hands);

  const std::span<const std::array<HandPose, 2>> poses =
      samples.empty() ? std::span<const std::array<HandPose, 2>>(&sharp, 1) : samples;
  const int jitters = config().antialiasing;
  const float weight = 1.0f / static_cast<float>(poses.size() * static_cast<std::size_t>(jitters));
  for (const auto& q : poses)
    for (int j = 0; j < jitters; ++j) {
      rasterize(q, jitterOffset(j, jitters));
      formation_.addShadedMesh(mesh_, posed_, projected_, triangles_, albedo_, weight);
    }

  formation_.finishExposure(hands, frameIndex, frame.image);
  for (int h = 0; h < 2; ++h) {
    GroundTruth& truth = frame.truth[static_cast<std::size_t>(h)];
    truth.patchIds = Image<std::uint8_t>(cam.width, cam.height);
    truth.colourIds = Image<std::uint8_t>(cam.width, cam.height);
    const int lo = h * kPatchCount;
    for (int y = 0; y < cam.height; ++y)
      for (int x = 0; x < cam.width; ++x) {
        const int id = sharpIds.at(x, y);
        const bool mine = id > lo && id <= lo + kPatchCount && !formation_.occluded().at(x, y);
        const auto patch = static_cast<std::uint8_t>(mine ? id - lo : 0);
        truth.patchIds.at(x, y) = patch;
        truth.colourIds.at(x, y) = colourOfPatch_[static_cast<std::size_t>(h)][patch];
      }
  }
  return frame;
}

}  // namespace chromocap::sim
