// Silhouette constraints for the §4.3 IK (docs/IK.md "Silhouette constraints"): the patch
// centroids leave the hand free to turn where few patches show (a fist, an edge-on palm), but
// the glove's outline does not. The thesis' IK uses centroids alone; this term is ours.
//
// Per build: the predicted render's outline pixels inside the region (a glove pixel with a
// background 4-neighbour, at least kBorderPx from the region's edge, where the region and not
// the glove ends the mask) are counted, and `points` of them are taken evenly in scan order.
// At each one, b, the outward normal n is the direction away from the predicted glove pixels
// of the 5x5 window around b. Along the line b + s n, s = 0, +1, -1, ..., +-maxDistancePx, the
// nearest s where the observed glove mask (any observed patch id) ends outward — a glove pixel
// followed by two background pixels, all inside the region — is the observed outline. None
// within the range: no constraint, so a glove-coloured object touching the hand, or a patch the
// classifier missed, pulls by at most maxDistancePx per point and nothing beyond it (the
// robust cap). The constraint's vertex is the vertex of the triangle that owns b whose
// projection is nearest b and which passes the correspondence builder's depth test; as with the
// centroids' vertex offset, the solver moves it by the outline's displacement s n
// (observed = b + s n, offset = projection(vertex) - b, predicted = b). Every silhouette
// constraint has weight `weight` (it scales R^-1 as a centroid's weight does).
#pragma once

#include "chromocap/camera.h"
#include "chromocap/ik_constraint.h"
#include "chromocap/ik_correspondences.h"
#include "chromocap/image.h"
#include "chromocap/mesh.h"
#include "chromocap/status.h"

#include <span>

namespace chromocap {

inline constexpr int kMaxSilhouettePoints = 128;

// Where the outline samples are taken. kScanOrder: every k-th outline pixel in scan order
// (the set shifts whenever the outline's pixel count changes, so it is re-drawn every frame).
// kRays: the outermost outline crossing of each of `points` rays at fixed image angles from
// the predicted mask's centroid; each sample moves with the outline, frame to frame.
enum class SilhouetteSampling { kScanOrder, kRays };

struct SilhouetteConfig {
  float weight = 0.0f;          // each constraint's weight, 0..1; 0: the term is off
  int points = 64;              // outline samples per build, 1..kMaxSilhouettePoints
  float maxDistancePx = 8.0f;   // the robust cap: farther outlines give no constraint, 1..64
  float depthToleranceMm = 2.0f;  // the vertex's depth test, as CorrespondenceConfig's
  SilhouetteSampling sampling = SilhouetteSampling::kScanOrder;
  // true: a constraint at gap s has weight * (1 - (s / maxDistancePx)^2)^2 (Tukey's biweight),
  // falling smoothly to 0 at the cap; false: weight up to the cap, 0 beyond.
  bool smoothCap = false;
  bool enabled() const { return weight > 0.0f; }
  Status validate() const;      // names the offending field
};

class SilhouetteBuilder {
 public:
  static constexpr int kBorderPx = 3;

  // `mesh` must outlive the builder and be the mesh rendered. Fails on a bad config (named).
  static Result<SilhouetteBuilder> create(const Mesh& mesh, const CameraIntrinsics& camera,
                                          const SilhouetteConfig& config);

  // Writes at most min(config.points, out.size()) constraints to the front of `out` and returns
  // their count. Maps are full camera frames (as CorrespondenceBuilder::build); only pixels
  // inside `region` are read. A bad view or mesh gives 0. Allocation-free.
  int build(const PredictedRender& predicted, ConstIdImageView observed, const ImageRegion& region,
            std::span<IkConstraint> out) const;

  const SilhouetteConfig& config() const { return config_; }

 private:
  SilhouetteBuilder(const Mesh& mesh, const CameraIntrinsics& camera, const SilhouetteConfig& config)
      : mesh_(&mesh), camera_(camera), config_(config) {}

  // The constraint at outline pixel b with outward normal n; false: none (no observed outline
  // within the cap, or no visible vertex).
  bool makeConstraint(const PredictedRender& predicted, ConstIdImageView observed,
                      const ImageRegion& r, const Vec2f& b, const Vec2f& n, IkConstraint& c) const;

  const Mesh* mesh_;
  CameraIntrinsics camera_;
  SilhouetteConfig config_;
};

}  // namespace chromocap
