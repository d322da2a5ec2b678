// Silhouette constraints for the §4.3 IK: outline samples of the predicted render paired with
// the observed glove mask's outline along their normals (ik_silhouette.h).
//
// Each constraint is point-to-line (IkConstraint::normal = n): only the gap along the normal
// counts, so the outline may slide along itself as the hand turns. A 2-D point target instead
// held every sample's place along the outline and, on rendered fists 15 deg off, left twice
// the rotation error of the centroids alone (3.0 -> 6.9 deg; point-to-line: 2.1 deg,
// ik_silhouette_test).
#include "chromocap/ik_silhouette.h"

#include "chromocap/rasterizer.h"
#include "ik/pixel_round.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace chromocap {
namespace {

template <typename T>
bool fitsCamera(const ImageView<T>& v, const CameraIntrinsics& c) {
  return !v.empty() && v.width == c.width && v.height == c.height;
}

// The region less its border band, where the mask ends because the region does.
ImageRegion inner(const ImageRegion& r) {
  const int b = SilhouetteBuilder::kBorderPx;
  return {r.x0 + b, r.y0 + b, r.x1 - b, r.y1 - b};
}

bool onOutline(ConstIdImageView ids, int x, int y) {
  return ids.at(x, y) != 0 &&
         (ids.at(x - 1, y) == 0 || ids.at(x + 1, y) == 0 || ids.at(x, y - 1) == 0 || ids.at(x, y + 1) == 0);
}

// Away from the predicted glove pixels of the 5x5 window: -sum over glove pixels of (d - b).
// Zero (a window the mask fills symmetrically, e.g. a one-pixel line) gives false.
bool outwardNormal(ConstIdImageView ids, int x, int y, Vec2f& n) {
  int sx = 0, sy = 0;
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx)
      if (ids.at(x + dx, y + dy) != 0) sx -= dx, sy -= dy;
  if (sx == 0 && sy == 0) return false;
  n = Vec2f(static_cast<float>(sx), static_cast<float>(sy)).normalized();
  return true;
}

// The observed mask at b + s n, rounded to a pixel; outside `r`: none (-1).
int maskAt(ConstIdImageView observed, const ImageRegion& r, const Vec2f& b, const Vec2f& n, int s) {
  const int x = ik::roundToPixel(b.x() + static_cast<float>(s) * n.x());
  const int y = ik::roundToPixel(b.y() + static_cast<float>(s) * n.y());
  if (!r.contains(x, y)) return -1;
  return observed.at(x, y) != 0 ? 1 : 0;
}

// The observed outline along the normal: a glove pixel at s followed outward by two background
// pixels, all inside r. The smallest |s| up to `range` (ties: outward first); none: false.
bool observedOutline(ConstIdImageView observed, const ImageRegion& r, const Vec2f& b, const Vec2f& n,
                     int range, int& found) {
  for (int k = 0; k <= 2 * range; ++k) {
    const int s = (k % 2 == 1) ? (k + 1) / 2 : -(k / 2);
    if (maskAt(observed, r, b, n, s) == 1 && maskAt(observed, r, b, n, s + 1) == 0 &&
        maskAt(observed, r, b, n, s + 2) == 0) {
      found = s;
      return true;
    }
  }
  return false;
}

// Sample t of the ray from c along d: round(c + t d).
void raySample(const Vec2f& c, const Vec2f& d, int t, int& x, int& y) {
  x = ik::roundToPixel(c.x() + static_cast<float>(t) * d.x());
  y = ik::roundToPixel(c.y() + static_cast<float>(t) * d.y());
}

// The ray's outermost exit from the glove, samples t = 0..reach: the glove sample followed
// outward by a background one, the last such; none when the region, not the glove, ends the
// mask (the last sample inside `in` is glove, and a later one is outside), or no sample is
// glove. Each coordinate of the samples is monotone in t, so the samples inside the rectangle
// are a prefix 0..tEnd, found by bisection, and the exit is found marching inward from tEnd:
// the same answer as a march outward from the centroid, reading only the samples beyond the
// outline.
bool rayOutermostExit(ConstIdImageView ids, const ImageRegion& in, const Vec2f& c, const Vec2f& d,
                      int reach, int& x, int& y) {
  const auto inside = [&](int s) {
    raySample(c, d, s, x, y);
    return in.contains(x, y);
  };
  if (!inside(0)) return false;
  int tEnd = reach;
  const bool cut = !inside(reach);
  if (cut) {
    int lo = 0, hi = reach;  // inside at lo, outside at hi
    while (hi - lo > 1) {
      const int mid = lo + (hi - lo) / 2;
      (inside(mid) ? lo : hi) = mid;
    }
    tEnd = lo;
  }
  const auto glove = [&](int s) {
    raySample(c, d, s, x, y);
    return ids.at(x, y) != 0;
  };
  int t = tEnd;
  if (glove(t)) {
    if (cut) return false;
    while (t >= 0 && glove(t)) --t;  // a glove run to the ray's end has no exit after it
  }
  while (t >= 0 && !glove(t)) --t;
  if (t < 0) return false;
  raySample(c, d, t, x, y);
  return true;
}

}  // namespace

Status SilhouetteConfig::validate() const {
  if (!(weight >= 0.0f && weight <= 1.0f)) return Status::error("silhouette.weight: must be 0..1");
  if (points < 1 || points > kMaxSilhouettePoints)
    return Status::error("silhouette.points: " + std::to_string(points) + " is outside 1.." +
                         std::to_string(kMaxSilhouettePoints));
  if (!(maxDistancePx >= 1.0f && maxDistancePx <= 64.0f))
    return Status::error("silhouette.max_distance_px: must be 1..64");
  if (!(depthToleranceMm >= 0.0f))
    return Status::error("silhouette.depth_tolerance_mm: must be zero or positive");
  return Status::ok();
}

Result<SilhouetteBuilder> SilhouetteBuilder::create(const Mesh& mesh, const CameraIntrinsics& camera,
                                                    const SilhouetteConfig& config) {
  if (Status s = config.validate(); !s) return s;
  if (camera.width <= 0 || camera.height <= 0)
    return Status::error("camera: width and height must be positive");
  if (mesh.triangles.size() != mesh.trianglePatch.size() || mesh.vertices.empty())
    return Status::error("mesh: empty, or triangle and patch counts differ");
  return SilhouetteBuilder(mesh, camera, config);
}

bool SilhouetteBuilder::makeConstraint(const PredictedRender& predicted, ConstIdImageView observed,
                                       const ImageRegion& r, const Vec2f& b, const Vec2f& n,
                                       IkConstraint& c) const {
  const int range = static_cast<int>(config_.maxDistancePx);
  int s = 0;
  if (!observedOutline(observed, r, b, n, range, s)) return false;
  const int x = static_cast<int>(b.x()), y = static_cast<int>(b.y());
  const std::int32_t t = predicted.triangles.at(x, y);
  if (t < 0 || t >= static_cast<std::int32_t>(mesh_->triangles.size())) return false;
  // The owning triangle's visible vertex nearest b.
  std::int32_t best = -1;
  float bestDistance = std::numeric_limits<float>::infinity();
  Vec2f bestPixel = Vec2f::Zero();
  for (const std::uint32_t v : mesh_->triangles[static_cast<std::size_t>(t)]) {
    const Vec3f& p = predicted.posed->vertices[v];
    if (p.z() < kNearPlaneMm) continue;
    const Vec2f px = camera_.project(p.cast<double>()).cast<float>();
    const int vx = ik::roundToPixel(px.x()), vy = ik::roundToPixel(px.y());
    if (!r.contains(vx, vy)) continue;
    const float depth = predicted.depth.at(vx, vy);
    if (!(depth > 0.0f && p.z() <= depth + config_.depthToleranceMm)) continue;
    const float d = (px - b).squaredNorm();
    if (d < bestDistance) best = static_cast<std::int32_t>(v), bestDistance = d, bestPixel = px;
  }
  if (best < 0) return false;
  float w = config_.weight;
  if (config_.smoothCap) {
    const float u = static_cast<float>(s) / config_.maxDistancePx;
    w *= (1.0f - u * u) * (1.0f - u * u);
    if (!(w > 0.0f)) return false;
  }
  c.vertex = best;
  c.predicted = b;
  c.observed = b + static_cast<float>(s) * n;
  c.offset = bestPixel - b;
  c.weight = w;
  c.patch = mesh_->trianglePatch[static_cast<std::size_t>(t)];
  c.normal = n;
  return true;
}

int SilhouetteBuilder::build(const PredictedRender& predicted, ConstIdImageView observed,
                             const ImageRegion& region, std::span<IkConstraint> out) const {
  if (!fitsCamera(predicted.patchIds, camera_) || !fitsCamera(predicted.triangles, camera_) ||
      !fitsCamera(predicted.depth, camera_) || !fitsCamera(observed, camera_) ||
      predicted.posed == nullptr || predicted.posed->vertices.size() != mesh_->vertices.size())
    return 0;
  const ImageRegion r = region.clippedTo(camera_.width, camera_.height);
  const ImageRegion in = inner(r);
  const int capacity = std::min(config_.points, static_cast<int>(out.size()));
  if (in.empty() || capacity <= 0) return 0;
  const ConstIdImageView ids = predicted.patchIds;

  int count = 0;
  const auto emit = [&](int x, int y) {
    if (count >= capacity) return;
    Vec2f n;
    if (!outwardNormal(ids, x, y, n)) return;
    const Vec2f b(static_cast<float>(x), static_cast<float>(y));
    IkConstraint c;
    if (makeConstraint(predicted, observed, r, b, n, c)) out[static_cast<std::size_t>(count++)] = c;
  };

  if (config_.sampling == SilhouetteSampling::kRays) {
    // The predicted mask's centroid, then per ray the outermost glove pixel followed by a
    // background one, both inside the inner region (a mask the region cuts gives none there).
    double sx = 0.0, sy = 0.0;
    int area = 0;
    for (int y = in.y0; y < in.y1; ++y)
      for (int x = in.x0; x < in.x1; ++x)
        if (ids.at(x, y) != 0) sx += x, sy += y, ++area;
    if (area == 0) return 0;
    const Vec2f c(static_cast<float>(sx / area), static_cast<float>(sy / area));
    const int reach = in.width() + in.height();
    for (int i = 0; i < config_.points && count < capacity; ++i) {
      const double a = 2.0 * 3.14159265358979323846 * (i + 0.5) / config_.points;
      const Vec2f d(static_cast<float>(std::cos(a)), static_cast<float>(std::sin(a)));
      int x = 0, y = 0;
      if (rayOutermostExit(ids, in, c, d, reach, x, y)) emit(x, y);
    }
        return count;
  }

  int outline = 0;
  for (int y = in.y0; y < in.y1; ++y)
    for (int x = in.x0; x < in.x1; ++x) outline += onOutline(ids, x, y) ? 1 : 0;
  if (outline == 0) return 0;
  // Every stride-th outline pixel, from the middle of the first stride: `capacity` samples
  // spread over the outline (fewer when the outline is shorter).
  const int stride = std::max(1, outline / capacity);
  int k = 0;
  for (int y = in.y0; y < in.y1 && count < capacity; ++y) {
    for (int x = in.x0; x < in.x1 && count < capacity; ++x) {
      if (!onOutline(ids, x, y)) continue;
      if ((k++ % stride) != stride / 2) continue;
      emit(x, y);
    }
  }
  return count;
}

}  // namespace chromocap
