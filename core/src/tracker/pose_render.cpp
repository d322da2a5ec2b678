#include "tracker/pose_render.h"

#include <algorithm>

namespace chromocap::tracking {
namespace {

// Sets the pixels of `old` that lie outside `next` to `value` (the render writes all of `next`).
template <typename T>
void clearOutside(Image<T>& image, const ImageRegion& old, const ImageRegion& next, T value) {
  for (int y = old.y0; y < old.y1; ++y) {
    T* row = &image.at(0, y);
    if (y < next.y0 || y >= next.y1 || next.empty()) {
      std::fill(row + old.x0, row + old.x1, value);
      continue;
    }
    std::fill(row + old.x0, row + std::clamp(next.x0, old.x0, old.x1), value);
    std::fill(row + std::clamp(next.x1, old.x0, old.x1), row + old.x1, value);
  }
}

}  // namespace

PoseRender::PoseRender(const HandModel& model, const CameraIntrinsics& camera)
    : model_(model),
      camera_(camera),
      rasterizer_(camera.width, camera.height, static_cast<int>(model.mesh().vertices.size())),
      patchIds_(camera.width, camera.height),
      triangles_(camera.width, camera.height, kNoTriangle),
      depth_(camera.width, camera.height) {
  model_.pose(HandModel::neutralPose(), posed_);  // sizes the posed mesh once
}

int PoseRender::render(const HandPose& q, const ImageRegion& region, RenderMaps maps) {
  const ImageRegion r = region.clippedTo(camera_.width, camera_.height);
  const ImageRegion next = r.empty() ? ImageRegion{} : r;
  const bool all = maps == RenderMaps::kAll;
  clearOutside(patchIds_, patchIdsWritten_, next, kBackground);
  patchIdsWritten_ = next;
  if (all) {
    clearOutside(triangles_, geometryWritten_, next, kNoTriangle);
    clearOutside(depth_, geometryWritten_, next, 0.0f);
    geometryWritten_ = next;
  }
  if (next.empty()) return 0;
  model_.pose(q, posed_);
  RenderTargets targets;
  targets.patchIds = patchIds_.view();
  if (all) {
    targets.triangles = triangles_.view();
    targets.depth = depth_.view();
  }
  RenderOptions options;
  options.viewport = next;
  options.cullBackFaces = true;  // exact for the glove's closed segments (pose_render.h)
  if (rasterizer_.render(model_.mesh(), posed_, camera_, targets, options) != RenderStatus::kOk) return 0;
  return rasterizer_.stats().pixelsCovered;
}

}  // namespace chromocap::tracking
