// A rendered IK scene: the observed patch-id map of a true pose and the full render (patch
// ids, triangles, depth) of a predicted pose, as the tracker will have them.
#pragma once

#include "chromocap/hand_model.h"
#include "chromocap/ik_correspondences.h"
#include "chromocap/rasterizer.h"

#include <gtest/gtest.h>

namespace chromocap::iktest {

struct RenderMaps {
  explicit RenderMaps(const CameraIntrinsics& c)
      : ids(c.width, c.height), triangles(c.width, c.height), depth(c.width, c.height) {}
  RenderTargets targets() { return {ids.view(), triangles.view(), depth.view()}; }
  Image<std::uint8_t> ids;
  Image<std::int32_t> triangles;
  Image<float> depth;
  PosedMesh posed;

  void render(Rasterizer& r, const HandModel& m, const CameraIntrinsics& c, const HandPose& q) {
    m.pose(q, posed);
    ASSERT_EQ(r.render(m.mesh(), posed, c, targets()), RenderStatus::kOk);
  }
  PredictedRender predicted() const {
    return {&posed, ids.view(), triangles.view(), depth.view()};
  }
};

}  // namespace chromocap::iktest
