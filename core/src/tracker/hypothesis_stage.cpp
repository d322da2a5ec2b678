#include "tracker/hypothesis_stage.h"

#include "chromocap/pose_math.h"
#include "tracker/place_in_camera.h"

#include <algorithm>
#include <cmath>

namespace chromocap::tracking {
namespace {

constexpr float kPi = 3.14159265f;

float rotationAngle(const HandPose& a, const HandPose& b) {
  return poseRotation(a).angularDistance(poseRotation(b));
}

}  // namespace

std::size_t otherRotationGroup(const DatabaseView& database, std::span<const Neighbour> neighbours,
                               float clusterRad, std::span<Neighbour> out) {
  if (neighbours.size() < 2 || out.empty()) return 0;
  const HandPose first = database.pose(neighbours[0].index);
  std::size_t second = neighbours.size();  // the first neighbour past clusterRad from the first
  for (std::size_t i = 1; i < neighbours.size() && second == neighbours.size(); ++i)
    if (rotationAngle(database.pose(neighbours[i].index), first) > clusterRad) second = i;
  if (second == neighbours.size()) return 0;
  const HandPose other = database.pose(neighbours[second].index);
  std::size_t n = 0;
  for (std::size_t i = second; i < neighbours.size() && n < out.size(); ++i) {
    const HandPose q = database.pose(neighbours[i].index);
    if (i == second || rotationAngle(q, other) < rotationAngle(q, first)) out[n++] = neighbours[i];
  }
  return n;
}

HypothesisStage::HypothesisStage(const HandModel& model, const CameraIntrinsics& camera,
                                 const Garment& garment, const HypothesisConfig& config)
    : model_(model), camera_(camera), config_(config) {
  for (int p = 0; p < kPatchCount; ++p)
    patchColour_[static_cast<std::size_t>(p + 1)] = garment.patchColour[static_cast<std::size_t>(p)];
  poses_.fill(HandPose::Zero());
}

// The wrist's pixel moved as the crop's centre moved, at the wrist's depth; rotation and
// fingers are q_h's. (The crop's size is not used for the depth: it changes with the fingers'
// spread as much as with the distance, and the IK's centroids set the depth.)
HandPose HypothesisStage::previousAtCrop(const HandPose& previous, const Crop& crop) const {
  HandPose q = previous;
  if (!lastCrop_) return q;
  const Vec3d wrist = previous.segment<3>(dof::kTx).cast<double>();
  if (!(wrist.z() > 0.0)) return q;
  const Vec2d pixel = camera_.project(wrist) +
                      Vec2d(crop.centreX - lastCrop_->centreX, crop.centreY - lastCrop_->centreY);
  const Vec3d ray = camera_.unproject(pixel);
  if (!(ray.z() > 0.0)) return q;
  q.segment<3>(dof::kTx) = (ray * (wrist.z() / ray.z())).cast<float>();
  return q;
}

int HypothesisStage::prepare(const DatabaseView& database, std::span<const Neighbour> neighbours,
                             const Crop& crop, float referenceDepthMm, float handScale,
                             const std::optional<HandPose>& previous, const HandPose& blended,
                             const HandPose& searched) {
  int n = 0;
  auto add = [&](const HandPose& q, HypothesisSource s) {
    poses_[static_cast<std::size_t>(n)] = q;
    sources_[static_cast<std::size_t>(n++)] = s;
  };
  if (config_.otherCluster) {
    const std::size_t m = otherRotationGroup(database, neighbours, config_.clusterDeg * kPi / 180.0f, group_);
    if (m > 0) {
      const BlendedEstimate e = blendNeighbours(database, std::span<const Neighbour>(group_).first(m));
      add(model_.clampToLimits(placeInCamera(e, crop, camera_, referenceDepthMm, handScale)),
          HypothesisSource::kOtherCluster);
    }
  }
  if (config_.previous && previous) add(previousAtCrop(*previous, crop), HypothesisSource::kPrevious);
  if (config_.rotationSearch && searched != blended) add(searched, HypothesisSource::kRotationSearch);
  return n;
}

int HypothesisStage::agreement(ConstIdImageView renderedPatches, ConstIdImageView observedColours,
                               const ImageRegion& region, int& glovePixels) const {
  const ImageRegion r = region.clippedTo(std::min(renderedPatches.width, observedColours.width),
                                         std::min(renderedPatches.height, observedColours.height));
  int score = 0, glove = 0;
  for (int y = r.y0; y < r.y1; ++y) {
    const std::uint8_t* rendered = renderedPatches.row(y);
    const std::uint8_t* seen = observedColours.row(y);
    for (int x = r.x0; x < r.x1; ++x) {
      const std::uint8_t a = patchColour_[rendered[x]];
      const std::uint8_t c = seen[x];
      glove += c != kBackground;
      score += (a | c) == 0 ? 0 : (a == c ? 1 : -1);
    }
  }
  glovePixels = glove;
  return score;
}

bool HypothesisStage::replaces(int candidate, int kept, int glovePixels) const {
  return static_cast<float>(candidate - kept) > config_.margin * static_cast<float>(glovePixels);
}

}  // namespace chromocap::tracking
