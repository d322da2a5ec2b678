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

RotationGroup otherRotationGroup(const DatabaseView& database, std::span<const Neighbour> neighbours,
                                 float clusterRad, std::span<Neighbour> out, std::span<const float> weights) {
  if (neighbours.size() < 2 || out.empty()) return {};
  const HandPose first = database.pose(neighbours[0].index);
  std::size_t second = neighbours.size();  // the first neighbour past clusterRad from the first
  for (std::size_t i = 1; i < neighbours.size() && second == neighbours.size(); ++i)
    if (rotationAngle(database.pose(neighbours[i].index), first) > clusterRad) second = i;
  if (second == neighbours.size()) return {};
  const bool weighed = weights.size() == neighbours.size();
  const HandPose other = database.pose(neighbours[second].index);
  RotationGroup g;
  float inGroup = 0.0f, total = 0.0f;
  for (std::size_t i = 0; i < neighbours.size(); ++i) {
    if (weighed) total += weights[i];
    if (i < second) continue;
    const HandPose q = database.pose(neighbours[i].index);
    if (i != second && !(rotationAngle(q, other) < rotationAngle(q, first))) continue;
    if (weighed) inGroup += weights[i];
    if (g.count < out.size()) out[g.count++] = neighbours[i];
  }
  g.weightShare = total > 0.0f ? inGroup / total : 0.0f;
  return g;
}

HypothesisStage::HypothesisStage(const HandModel& model, const CameraIntrinsics& camera,
                                 const Garment& garment, const HypothesisConfig& config)
    : model_(model),
      camera_(camera),
      config_(config),
      keptPatches_(camera.width, camera.height, kBackground),
      keptColours_(camera.width, camera.height, kBackground) {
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
                             std::span<const float> weights, const Crop& crop, float referenceDepthMm, float handScale,
                             const std::optional<HandPose>& previous, const HandPose& blended,
                             const HandPose& searched) {
  int n = 0;
  auto add = [&](const HandPose& q, HypothesisSource s) {
    poses_[static_cast<std::size_t>(n)] = q;
    sources_[static_cast<std::size_t>(n++)] = s;
  };
  if (config_.otherCluster) {
    const RotationGroup g = otherRotationGroup(database, neighbours, config_.clusterDeg * kPi / 180.0f, group_,
                                               config_.clusterShare > 0.0f ? weights : std::span<const float>{});
    if (g.count > 0 && (config_.clusterShare <= 0.0f || g.weightShare > config_.clusterShare)) {
      const BlendedEstimate e = blendNeighbours(database, std::span<const Neighbour>(group_).first(g.count));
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

void HypothesisStage::keepRefined(ConstIdImageView patches, ConstIdImageView regionColours,
                                  const ImageRegion& region) {
  const ImageRegion r = region.clippedTo(std::min(patches.width, keptPatches_.width()),
                                         std::min(patches.height, keptPatches_.height()));
  const ImageView<std::uint8_t> kept = keptPatches_.view();
  for (int y = keptWritten_.y0; y < keptWritten_.y1; ++y)
    std::fill(kept.row(y) + keptWritten_.x0, kept.row(y) + keptWritten_.x1, kBackground);
  for (int y = r.y0; y < r.y1; ++y) std::copy(patches.row(y) + r.x0, patches.row(y) + r.x1, kept.row(y) + r.x0);
  keptWritten_ = r;
  const ImageView<std::uint8_t> colours = keptColours_.view();
  keptColoursWidth_ = std::min(regionColours.width, colours.width);
  keptColoursHeight_ = std::min(regionColours.height, colours.height);
  for (int y = 0; y < keptColoursHeight_; ++y)
    std::copy(regionColours.row(y), regionColours.row(y) + keptColoursWidth_, colours.row(y));
}

bool HypothesisStage::replaces(int candidate, int kept, int glovePixels) const {
  return static_cast<float>(candidate - kept) > config_.margin * static_cast<float>(glovePixels);
}

}  // namespace chromocap::tracking
