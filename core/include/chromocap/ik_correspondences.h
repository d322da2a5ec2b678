// §4.3 correspondences (Figure 4-7; §5.3.4 Figure 5-8): the predicted pose is rasterized and
// each patch seen in both that render and the observed patch-id map yields one constraint:
// the visible mesh vertex of the patch nearest the patch's predicted centroid, to be moved
// onto the patch's observed centroid.
//
// Visibility: a vertex is a candidate for patch p when it belongs to a triangle of patch p
// that owns at least one pixel of the render's triangle-id map inside the region (the
// triangle is on the visible surface), and the depth buffer at the vertex's own pixel is not
// nearer than the vertex by more than `depthToleranceMm` (the vertex itself is not hidden
// behind another part of the hand, which a partly covered triangle does not rule out). When
// no vertex of a patch passes the depth test (a patch a few pixels wide whose vertices all
// fall on its silhouette), the nearest vertex of its visible triangles is used instead.
// Nearest is measured in the image, between the vertex's projection and the predicted centroid.
// With `shapeWeight` above 0 a patch can also give four constraints at the ends of its pixel
// ellipse's axes, paired the same way (the vertex nearest the predicted end).
#pragma once

#include "chromocap/camera.h"
#include "chromocap/ik_constraint.h"
#include "chromocap/ik_patch_shape.h"
#include "chromocap/image.h"
#include "chromocap/mesh.h"
#include "chromocap/status.h"
#include "chromocap/types.h"

#include <array>

#include <cstdint>
#include <vector>

namespace chromocap {

struct CorrespondenceConfig {
  int minPixels = 8;               // a patch with fewer pixels in either map gives no constraint
  float halfWeightPixels = 40.0f;  // weight = m / (m + this), m = min(observed, predicted) count
  float depthToleranceMm = 2.0f;   // see the visibility rule above
  // Set each constraint's offset to the vertex's projection minus the predicted centroid (the
  // solver then moves the vertex by the centroid's displacement); false: offset 0, as §4.3.
  // On by default: on rendered scenes it cut the joint error after one solve from 10.3 to
  // 6.1 mm (ik_correspondences_test, docs/IK.md).
  bool keepVertexOffset = true;
  // A patch seen as a sliver of its predicted area (a curled finger's patch in a fist, half
  // hidden by the palm), or predicted as a sliver of what is seen, pairs two centroids of
  // different parts of the patch: the weight above is multiplied by (smaller / larger of the
  // two pixel counts) to this power, so such a pair pulls weakly instead of fully. 0: off.
  float areaRatioPower = 0.0f;
  // Patch shape (docs/IK.md "Patch shape"): s in [0, 1]. Above 0, a patch with at least
  // `shapeMinPixels` in both maps, whose two pixel counts are within `shapeMinAreaRatio` of
  // each other and whose two ellipses are both elongated (roundness() at most
  // `shapeMaxRoundness`), adds four constraints at its ellipse's axis ends (ik_patch_shape.h),
  // each paired like the centroid with the patch's visible vertex nearest the predicted end
  // (and its offset kept likewise). They carry s/4 of the patch's weight each and the
  // centroid keeps 1 - s (none at s = 1), so a patch's total pull is unchanged. 0: off.
  float shapeWeight = 0.0f;
  int shapeMinPixels = 40;
  float shapeMinAreaRatio = 0.6f;
  float shapeMaxRoundness = 0.5f;
  Status validate() const;         // names the offending field
};

// The rasterized predicted pose (Rasterizer::render with all three targets) and its posed mesh.
struct PredictedRender {
  const PosedMesh* posed = nullptr;
  ConstIdImageView patchIds{};
  ImageView<const std::int32_t> triangles{};
  ImageView<const float> depth{};
};

enum class CorrespondenceStatus {
  kOk,
  kBadView,       // a map is missing or its size differs from the camera's
  kMeshMismatch,  // the posed mesh's vertex count differs from the mesh
};
const char* toString(CorrespondenceStatus status);

class CorrespondenceBuilder {
 public:
  // Sizes all scratch for `mesh`, which must outlive the builder (and be the mesh rendered).
  static Result<CorrespondenceBuilder> create(const Mesh& mesh, const CameraIntrinsics& camera,
                                              const CorrespondenceConfig& config = {});

  // All maps are full camera frames; only pixels inside `region` (clipped to the frame) are
  // read, in both maps. Centroids are in frame pixels. In patch order, per patch its centroid
  // and then (shapeWeight) its four axis ends. Allocation-free.
  CorrespondenceStatus build(const PredictedRender& predicted, ConstIdImageView observed,
                             const ImageRegion& region, IkConstraintSet& out);

  const CorrespondenceConfig& config() const { return config_; }

 private:
  CorrespondenceBuilder(const Mesh& mesh, const CameraIntrinsics& camera,
                        const CorrespondenceConfig& config);
  void nextStamp();
  void markVisibleTriangles(ImageView<const std::int32_t> triangles, const ImageRegion& region);
  // Projects vertex v once per build and records whether it passes the depth test.
  bool vertexVisible(const PredictedRender& predicted, const ImageRegion& region, std::uint32_t v);
  using ActiveMask = std::array<bool, kPatchCount + 1>;
  using PointCounts = std::array<int, kPatchCount + 1>;
  using PatchPoints = std::array<std::array<Vec2f, 5>, kPatchCount + 1>;
  // Patch shape: per qualifying patch, points[p] = 5 and want / seenAt [p][1..4] = the
  // predicted and observed axis ends.
  void addShapePoints(ConstIdImageView observed, ConstIdImageView predicted,
                      const ImageRegion& region, const ActiveMask& active, PointCounts& points,
                      PatchPoints& want, PatchPoints& seenAt);

  const Mesh* mesh_;
  CameraIntrinsics camera_;
  CorrespondenceConfig config_;
  std::uint32_t stamp_ = 0;
  std::vector<std::uint32_t> triangleStamp_;  // == stamp_: visible in this build
  std::vector<std::int32_t> visible_;         // this build's visible triangles
  std::size_t visibleCount_ = 0;
  std::vector<std::uint32_t> vertexStamp_;    // == stamp_: pixel_ and depthOk_ are this build's
  std::vector<Vec2f> pixel_;
  std::vector<std::uint8_t> depthOk_;
  std::array<PatchEllipse, kPatchCount> seenShape_{}, renderedShape_{};
};

}  // namespace chromocap
