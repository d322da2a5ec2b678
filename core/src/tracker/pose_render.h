// Rasterizes a pose estimate for the stages that compare it with the image (§5.3.2: "rasterize
// the blended pose q_b to obtain an id map r_b"; §5.3.5 does the same with the final pose):
// patch ids, triangle ids and depth of the whole frame, and the posed mesh. Buffers are
// frame-sized and allocated once.
#pragma once

#include "chromocap/camera.h"
#include "chromocap/hand_model.h"
#include "chromocap/ik_correspondences.h"
#include "chromocap/image.h"
#include "chromocap/rasterizer.h"

#include <cstdint>

namespace chromocap::tracking {

class PoseRender {
 public:
  PoseRender(const HandModel& model, const CameraIntrinsics& camera);

  // Renders q. Returns the number of glove pixels (0: nothing of the glove is in view).
  int render(const HandPose& q);

  ConstIdImageView patchIds() const { return patchIds_.view(); }
  PredictedRender predicted() const { return {&posed_, patchIds_.view(), triangles_.view(), depth_.view()}; }

 private:
  const HandModel& model_;
  CameraIntrinsics camera_;
  Rasterizer rasterizer_;
  PosedMesh posed_;
  Image<std::uint8_t> patchIds_;
  Image<std::int32_t> triangles_;
  Image<float> depth_;
};

}  // namespace chromocap::tracking
