// §4.1.4 Eq. 4.1 blend of the k nearest neighbours, with their weights re-weighted by the
// previous frame's pose q_h when the tracker has one (§4.3.1 brought before the blend,
// temporal_blend.h): a neighbour whose rotation or fingers disagree with the last frame no
// longer drags the prior q_p of §4.3. The first frame, and the first after a loss (no q_h), use
// Eq. 4.1's weights alone.
#pragma once

#include "chromocap/camera.h"
#include "chromocap/ik_covariances.h"
#include "chromocap/lookup.h"
#include "chromocap/mean_shift_crop.h"
#include "chromocap/temporal_blend.h"

#include <array>
#include <optional>
#include <span>

namespace chromocap::tracking {

class BlendStage {
 public:
  // gain: g of temporal_blend.h (0: Eq. 4.1 alone); the covariances' P and Q give (P + Q)⁻¹.
  BlendStage(const IkCovariances& covariances, double gain);

  // Blends `neighbours` (best first). With `previous` and gain > 0 each neighbour's pose, turned
  // onto the crop's ray as placeInCamera turns the blend, is compared with q_h. Allocation-free.
  BlendedEstimate blend(const DatabaseView& database, std::span<const Neighbour> neighbours,
                        const Crop& crop, const CameraIntrinsics& camera,
                        const std::optional<HandPose>& previous);
  // The weights of the last blend, one per neighbour (sum 1).
  std::span<const float> weights() const { return std::span<const float>(weights_).first(count_); }

 private:
  TemporalBlendInformation information_;
  double gain_;
  std::array<float, kMaxNeighbours> weights_{};
  std::array<HandPose, kMaxNeighbours> placed_;
  std::size_t count_ = 0;
};

}  // namespace chromocap::tracking
