#include "tracker/pose_render.h"

namespace chromocap::tracking {

PoseRender::PoseRender(const HandModel& model, const CameraIntrinsics& camera)
    : model_(model),
      camera_(camera),
      rasterizer_(camera.width, camera.height, static_cast<int>(model.mesh().vertices.size())),
      patchIds_(camera.width, camera.height),
      triangles_(camera.width, camera.height),
      depth_(camera.width, camera.height) {
  model_.pose(HandModel::neutralPose(), posed_);  // sizes the posed mesh once
}

int PoseRender::render(const HandPose& q) {
  model_.pose(q, posed_);
  RenderTargets targets;
  targets.patchIds = patchIds_.view();
  targets.triangles = triangles_.view();
  targets.depth = depth_.view();
  if (rasterizer_.render(model_.mesh(), posed_, camera_, targets) != RenderStatus::kOk) return 0;
  return rasterizer_.stats().pixelsCovered;
}

}  // namespace chromocap::tracking
