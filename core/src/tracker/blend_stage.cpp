#include "tracker/blend_stage.h"

#include "chromocap/pose_math.h"
#include "tracker/place_in_camera.h"

#include <algorithm>

namespace chromocap::tracking {

BlendStage::BlendStage(const IkCovariances& covariances, double gain)
    : information_(temporalBlendInformation(covariances)), gain_(gain) {}

BlendedEstimate BlendStage::blend(const DatabaseView& database, std::span<const Neighbour> neighbours,
                                  const Crop& crop, const CameraIntrinsics& camera,
                                  const std::optional<HandPose>& previous) {
  count_ = std::min(neighbours.size(), kMaxNeighbours);
  const std::span<float> w = std::span<float>(weights_).first(count_);
  blendWeights(neighbours.first(count_), w);
  if (previous && gain_ > 0.0 && count_ > 1) {
    const Eigen::Quaternionf toRay = cropRayRotation(crop, camera);
    for (std::size_t i = 0; i < count_; ++i) {
      placed_[i] = database.pose(neighbours[i].index);
      setPoseRotation(placed_[i], (toRay * poseRotation(placed_[i])).normalized());
    }
    reweightByPrevious(std::span<const HandPose>(placed_).first(count_), *previous, information_, gain_, w);
  }
  return blendNeighbours(database, neighbours.first(count_), weights());
}

}  // namespace chromocap::tracking
