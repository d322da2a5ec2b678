// §4.3 correspondences between the predicted render and the observed patch-id map.
#include "chromocap/ik_correspondences.h"

#include "chromocap/rasterizer.h"
#include "chromocap/ik_patch_shape.h"
#include "ik/pixel_round.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

namespace chromocap {
namespace {

template <typename T>
bool fitsCamera(const ImageView<T>& v, const CameraIntrinsics& c) {
  return !v.empty() && v.width == c.width && v.height == c.height;
}

struct PatchStats {
  std::array<Vec2f, kPatchCount> centroid{};
  std::array<std::uint32_t, kPatchCount> count{};
};

void patchStats(ConstIdImageView ids, const ImageRegion& region, PatchStats& out) {
  computeIdCentroids(subView(ids, region), kPatchCount, out.centroid, out.count);
  const Vec2f offset(static_cast<float>(region.x0), static_cast<float>(region.y0));
  for (Vec2f& c : out.centroid) c += offset;
}

struct Best {
  std::int32_t vertex = -1;
  float distance = std::numeric_limits<float>::infinity();
  void offer(std::int32_t v, float d) {
    if (d < distance) vertex = v, distance = d;
  }
};

}  // namespace

Status CorrespondenceConfig::validate() const {
  if (minPixels < 1) return Status::error("ik.min_patch_pixels: must be at least 1");
  if (!(halfWeightPixels > 0.0f)) return Status::error("ik.half_weight_pixels: must be positive");
  if (!(depthToleranceMm >= 0.0f))
    return Status::error("ik.depth_tolerance_mm: must be zero or positive");
  if (!(areaRatioPower >= 0.0f && areaRatioPower <= 8.0f))
    return Status::error("ik.area_ratio_power: must be 0..8");
  if (!(shapeWeight >= 0.0f && shapeWeight <= 1.0f))
    return Status::error("ik.shape_weight: must be 0..1");
  if (shapeMinPixels < 3) return Status::error("ik.shape_min_pixels: must be at least 3");
  if (!(shapeMinAreaRatio >= 0.0f && shapeMinAreaRatio <= 1.0f))
    return Status::error("ik.shape_min_area_ratio: must be 0..1");
  if (!(shapeMaxRoundness >= 0.0f && shapeMaxRoundness <= 1.0f))
    return Status::error("ik.shape_max_roundness: must be 0..1");
  return Status::ok();
}

const char* toString(CorrespondenceStatus status) {
  switch (status) {
    case CorrespondenceStatus::kOk: return "ok";
    case CorrespondenceStatus::kBadView: return "a map is missing or not the camera's size";
    case CorrespondenceStatus::kMeshMismatch: return "posed mesh does not match the mesh";
  }
  return "unknown";
}

Result<CorrespondenceBuilder> CorrespondenceBuilder::create(const Mesh& mesh,
                                                            const CameraIntrinsics& camera,
                                                            const CorrespondenceConfig& config) {
  if (Status s = config.validate(); !s) return s;
  if (camera.width <= 0 || camera.height <= 0)
    return Status::error("camera: width and height must be positive");
  if (mesh.triangles.size() != mesh.trianglePatch.size() || mesh.vertices.empty())
    return Status::error("mesh: empty, or triangle and patch counts differ");
  return CorrespondenceBuilder(mesh, camera, config);
}

CorrespondenceBuilder::CorrespondenceBuilder(const Mesh& mesh, const CameraIntrinsics& camera,
                                             const CorrespondenceConfig& config)
    : mesh_(&mesh),
      camera_(camera),
      config_(config),
      triangleStamp_(mesh.triangles.size(), 0),
      visible_(mesh.triangles.size(), 0),
      vertexStamp_(mesh.vertices.size(), 0),
      pixel_(mesh.vertices.size(), Vec2f::Zero()),
      depthOk_(mesh.vertices.size(), 0) {}

void CorrespondenceBuilder::nextStamp() {
  if (++stamp_ == 0) {  // wrapped after 2^32 builds: forget every old mark
    std::fill(triangleStamp_.begin(), triangleStamp_.end(), 0u);
    std::fill(vertexStamp_.begin(), vertexStamp_.end(), 0u);
    stamp_ = 1;
  }
  visibleCount_ = 0;
}

void CorrespondenceBuilder::markVisibleTriangles(ImageView<const std::int32_t> triangles,
                                                 const ImageRegion& region) {
  const auto triangleCount = static_cast<std::int32_t>(triangleStamp_.size());
  for (int y = region.y0; y < region.y1; ++y) {
    const std::int32_t* row = triangles.row(y);
    for (int x = region.x0; x < region.x1; ++x) {
      const std::int32_t t = row[x];
      if (t < 0 || t >= triangleCount) continue;
      std::uint32_t& mark = triangleStamp_[static_cast<std::size_t>(t)];
      if (mark == stamp_) continue;
      mark = stamp_;
      visible_[visibleCount_++] = t;
    }
  }
}

bool CorrespondenceBuilder::vertexVisible(const PredictedRender& predicted,
                                          const ImageRegion& region, std::uint32_t v) {
  if (vertexStamp_[v] == stamp_) return depthOk_[v] != 0;
  vertexStamp_[v] = stamp_;
  const Vec3f& p = predicted.posed->vertices[v];
  bool ok = false;
  if (p.z() >= kNearPlaneMm) {
    const Vec2d px = camera_.project(p.cast<double>());
    pixel_[v] = px.cast<float>();
    const int x = ik::roundToPixel(px.x()), y = ik::roundToPixel(px.y());
    if (region.contains(x, y)) {
      const float d = predicted.depth.at(x, y);
      ok = d > 0.0f && p.z() <= d + config_.depthToleranceMm;
    }
  } else {
    pixel_[v] = Vec2f(std::numeric_limits<float>::infinity(), 0.0f);
  }
  depthOk_[v] = ok ? 1 : 0;
  return ok;
}

void CorrespondenceBuilder::addShapePoints(ConstIdImageView observed, ConstIdImageView predicted,
                                           const ImageRegion& region, const ActiveMask& active,
                                           PointCounts& points, PatchPoints& want,
                                           PatchPoints& seenAt) {
  computePatchEllipses(observed, region, seenShape_);
  computePatchEllipses(predicted, region, renderedShape_);
  const auto minPixels = static_cast<std::uint32_t>(config_.shapeMinPixels);
  for (int p = 1; p <= kPatchCount; ++p) {
    const auto pi = static_cast<std::size_t>(p);
    const PatchEllipse& o = seenShape_[pi - 1];
    const PatchEllipse& e = renderedShape_[pi - 1];
    if (!active[pi] || std::min(o.count, e.count) < minPixels) continue;
    const float areaRatio = static_cast<float>(std::min(o.count, e.count)) /
                            static_cast<float>(std::max(o.count, e.count));
    // A near-round ellipse has no axis to speak of; areas far apart are different parts of the
    // patch (a sliver against the whole), whose axes say nothing about each other.
    if (areaRatio < config_.shapeMinAreaRatio || o.roundness() > config_.shapeMaxRoundness ||
        e.roundness() > config_.shapeMaxRoundness)
      continue;
    const std::array<Vec2f, 4> predictedEnds = axisEnds(e, e);
    const std::array<Vec2f, 4> observedEnds = axisEnds(o, e);
    for (std::size_t k = 0; k < 4; ++k) {
      want[pi][k + 1] = predictedEnds[k];
      seenAt[pi][k + 1] = observedEnds[k];
    }
    points[pi] = 5;
  }
}

CorrespondenceStatus CorrespondenceBuilder::build(const PredictedRender& predicted,
                                                  ConstIdImageView observed,
                                                  const ImageRegion& region, IkConstraintSet& out) {
  out.count = 0;
  if (!fitsCamera(predicted.patchIds, camera_) || !fitsCamera(predicted.triangles, camera_) ||
      !fitsCamera(predicted.depth, camera_) || !fitsCamera(observed, camera_) ||
      predicted.posed == nullptr)
    return CorrespondenceStatus::kBadView;
  if (predicted.posed->vertices.size() != mesh_->vertices.size())
    return CorrespondenceStatus::kMeshMismatch;
  const ImageRegion r = region.clippedTo(camera_.width, camera_.height);
  if (r.empty()) return CorrespondenceStatus::kOk;

  PatchStats seen, rendered;
  patchStats(observed, r, seen);
  patchStats(predicted.patchIds, r, rendered);
  std::array<bool, kPatchCount + 1> active{};
  bool any = false;
  const auto minPixels = static_cast<std::uint32_t>(config_.minPixels);
  for (int p = 1; p <= kPatchCount; ++p) {
    const auto i = static_cast<std::size_t>(p - 1);
    active[static_cast<std::size_t>(p)] = seen.count[i] >= minPixels && rendered.count[i] >= minPixels;
    any = any || active[static_cast<std::size_t>(p)];
  }
  if (!any) return CorrespondenceStatus::kOk;

  // Per patch the points whose nearest visible vertex is wanted: its predicted centroid, and
  // (patch shape) the predicted ellipse's axis ends with the observed ones they pair with.
  std::array<std::array<Vec2f, 5>, kPatchCount + 1> want{}, seenAt{};
  std::array<int, kPatchCount + 1> points{};
  for (int p = 1; p <= kPatchCount; ++p) {
    const auto pi = static_cast<std::size_t>(p);
    points[pi] = active[pi] ? 1 : 0;
    want[pi][0] = rendered.centroid[pi - 1];
    seenAt[pi][0] = seen.centroid[pi - 1];
  }
  if (config_.shapeWeight > 0.0f) addShapePoints(observed, predicted.patchIds, r, active, points, want, seenAt);

  nextStamp();
  markVisibleTriangles(predicted.triangles, r);
  std::array<std::array<Best, 5>, kPatchCount + 1> strict{}, loose{};
  for (std::size_t k = 0; k < visibleCount_; ++k) {
    const auto t = static_cast<std::size_t>(visible_[k]);
    const std::uint8_t patch = mesh_->trianglePatch[t];
    if (patch > kPatchCount || !active[patch]) continue;
    for (const std::uint32_t v : mesh_->triangles[t]) {
      const bool depthOk = vertexVisible(predicted, r, v);
      for (int j = 0; j < points[patch]; ++j) {
        const auto ji = static_cast<std::size_t>(j);
        const float d = (pixel_[v] - want[patch][ji]).squaredNorm();
        if (!std::isfinite(d)) continue;
        loose[patch][ji].offer(static_cast<std::int32_t>(v), d);
        if (depthOk) strict[patch][ji].offer(static_cast<std::int32_t>(v), d);
      }
    }
  }
  for (int p = 1; p <= kPatchCount; ++p) {
    const auto pi = static_cast<std::size_t>(p);
    if (!active[pi]) continue;
    const auto i = static_cast<std::size_t>(p - 1);
    const auto m = static_cast<float>(std::min(seen.count[i], rendered.count[i]));
    const auto larger = static_cast<float>(std::max(seen.count[i], rendered.count[i]));
    float weight = m / (m + config_.halfWeightPixels);
    if (config_.areaRatioPower > 0.0f) weight *= std::pow(m / larger, config_.areaRatioPower);
    for (int j = 0; j < points[pi]; ++j) {
      const auto ji = static_cast<std::size_t>(j);
      const std::int32_t v = strict[pi][ji].vertex >= 0 ? strict[pi][ji].vertex : loose[pi][ji].vertex;
      // The patch's share of its weight for this point: all of it without shape points.
      const float share = points[pi] == 1 ? 1.0f
                          : j == 0        ? 1.0f - config_.shapeWeight
                                          : 0.25f * config_.shapeWeight;
      if (v < 0 || !(share > 0.0f)) continue;
      IkConstraint& c = out.items[static_cast<std::size_t>(out.count++)];
      c.vertex = v;
      c.observed = seenAt[pi][ji];
      c.predicted = want[pi][ji];
      c.offset = config_.keepVertexOffset ? Vec2f(pixel_[static_cast<std::size_t>(v)] - c.predicted)
                                          : Vec2f::Zero();
      c.weight = weight * share;
      c.patch = static_cast<std::uint8_t>(p);
      c.point = static_cast<std::uint8_t>(j);
    }
  }
  return CorrespondenceStatus::kOk;
}

}  // namespace chromocap
