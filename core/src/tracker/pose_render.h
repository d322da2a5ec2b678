// Rasterizes a pose estimate for the stages that compare it with the image (§5.3.2: "rasterize
// the blended pose q_b to obtain an id map r_b"; §5.3.5 does the same with the final pose):
// patch ids, triangle ids and depth, and the posed mesh.
//
// Only the region the tracker classified is rendered (Rasterizer's viewport): every stage that
// reads a render — the §5.3.3 refinement, the §4.3 correspondences, the §5.3.5 update — reads
// inside that region alone. Inside the region the maps are bit-identical to a whole-frame render;
// outside it they are background (the previous region is cleared), as if the glove ended at the
// region's border. Buffers are frame-sized and allocated once.
//
// Back faces are culled, which halves the triangles set up. It changes no pixel: every segment
// of the glove (the palm slab, each phalanx capsule) is a closed surface with outward faces and
// the camera is outside all of them, so the nearest surface along any ray is where the ray
// enters a segment, a front face (a back face can only tie a front face on a silhouette edge
// they share). pose_render_test checks the maps against unculled renders of random poses.
#pragma once

#include "chromocap/camera.h"
#include "chromocap/hand_model.h"
#include "chromocap/ik_correspondences.h"
#include "chromocap/image.h"
#include "chromocap/rasterizer.h"

#include <cstdint>

namespace chromocap::tracking {

enum class RenderMaps {
  kAll,       // patch ids, triangles and depth: what predicted() hands to the IK
  kPatchIds,  // patch ids only (§5.3.5 needs no more); triangles and depth keep the last kAll
};

class PoseRender {
 public:
  PoseRender(const HandModel& model, const CameraIntrinsics& camera);

  // Renders q inside `region` (clipped to the frame). Returns the glove pixels inside the region
  // (0: nothing of the glove is in it).
  int render(const HandPose& q, const ImageRegion& region, RenderMaps maps = RenderMaps::kAll);

  ConstIdImageView patchIds() const { return patchIds_.view(); }
  // The maps and posed mesh of the last render, which must have been a kAll one.
  PredictedRender predicted() const { return {&posed_, patchIds_.view(), triangles_.view(), depth_.view()}; }

 private:
  const HandModel& model_;
  CameraIntrinsics camera_;
  Rasterizer rasterizer_;
  PosedMesh posed_;
  Image<std::uint8_t> patchIds_;
  Image<std::int32_t> triangles_;
  Image<float> depth_;
  ImageRegion patchIdsWritten_;  // outside these the maps are background
  ImageRegion geometryWritten_;  // triangles_ and depth_
};

}  // namespace chromocap::tracking
