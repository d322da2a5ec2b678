// Half-space rasterization with integer edge functions (after Pineda 1988 and the usual
// GPU practice): vertices snap to 1/256 pixel, edge functions are evaluated incrementally in
// 64-bit integers, and the top-left rule decides pixels whose centre lies exactly on an edge.
#include "chromocap/rasterizer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>

namespace chromocap {

namespace {

constexpr int kSubpixelBits = 8;
constexpr std::int64_t kOne = std::int64_t{1} << kSubpixelBits;
// Projected coordinates beyond this many pixels from the origin are not representable without
// risking overflow of the edge products; such triangles are dropped (|x| < 2^22 fixed).
constexpr double kGuardBandPx = 8192.0;

struct Fixed2 {
  std::int64_t x, y;
};

// Twice the signed area of (a, b, p); positive when p lies to the interior side of a->b for a
// triangle whose orient(a, b, c) is positive.
std::int64_t orient(Fixed2 a, Fixed2 b, Fixed2 p) {
  return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

// With y down and the interior on the positive side, a top edge is horizontal and runs toward
// +x, a left edge runs toward -y. Centres exactly on such an edge are inside; on the others
// they are outside (bias -1 turns `w >= 0` into `w > 0`).
std::int64_t fillBias(Fixed2 a, Fixed2 b) {
  const std::int64_t dx = b.x - a.x, dy = b.y - a.y;
  const bool topLeft = dy < 0 || (dy == 0 && dx > 0);
  return topLeft ? 0 : -1;
}

// std::lround (halves away from zero) for |v| < 2^62, inline: the truncation is exact, and so
// is v - trunc(v) (Sterbenz), so the result is lround's to the bit. libm's lround is a call.
std::int32_t roundToFixed(double v) {
  const auto i = static_cast<std::int64_t>(v);
  const double f = v - static_cast<double>(i);
  return static_cast<std::int32_t>(i + (f >= 0.5 ? 1 : 0) - (f <= -0.5 ? 1 : 0));
}

std::int64_t ceilToPixel(std::int64_t v) { return (v + kOne - 1) >> kSubpixelBits; }
std::int64_t floorToPixel(std::int64_t v) { return v >> kSubpixelBits; }

// The largest squared normalised radius we trust: twice the image corner's radius, and never
// past the radius where the radial distortion stops being monotonic (where it folds back, far
// off-screen points would project into the image).
double maxNormalisedRadius2(const CameraIntrinsics& c) {
  double corner2 = 0.0;
  for (double u : {-0.5, c.width - 0.5}) {
    for (double v : {-0.5, c.height - 0.5}) {
      const double x = (u - c.cx) / c.fx, y = (v - c.cy) / c.fy;
      corner2 = std::max(corner2, x * x + y * y);
    }
  }
  const double limit = 4.0 * corner2;
  const auto& d = c.distortion;
  constexpr int kSteps = 64;
  for (int i = 1; i <= kSteps; ++i) {
    const double r2 = limit * i / kSteps;
    const double slope = 1.0 + r2 * (3.0 * d[0] + r2 * (5.0 * d[1] + r2 * 7.0 * d[4]));
    if (slope <= 0.05) return limit * (i - 1) / kSteps;
  }
  return limit;
}

}  // namespace

const char* toString(RenderStatus status) {
  switch (status) {
    case RenderStatus::kOk: return "ok";
    case RenderStatus::kBadTarget: return "render target size differs from the camera's";
    case RenderStatus::kTooLarge: return "camera larger than the rasterizer's maximum size";
    case RenderStatus::kTooManyVertices: return "mesh has more vertices than the rasterizer's capacity";
    case RenderStatus::kMeshMismatch: return "posed mesh does not match the mesh";
  }
  return "unknown";
}

Rasterizer::Rasterizer(int maxWidth, int maxHeight, int maxVertices)
    : maxWidth_(std::max(maxWidth, 0)),
      maxHeight_(std::max(maxHeight, 0)),
      invDepth_(static_cast<std::size_t>(maxWidth_) * maxHeight_, 0.0f),
      winner_(static_cast<std::size_t>(maxWidth_) * maxHeight_, kNoTriangle),
      screen_(static_cast<std::size_t>(std::max(maxVertices, 0))) {}

RenderStatus Rasterizer::render(const Mesh& mesh, const PosedMesh& posed,
                                const CameraIntrinsics& camera, const RenderTargets& targets,
                                const RenderOptions& options) {
  if (camera.width <= 0 || camera.height <= 0 || camera.width > maxWidth_ ||
      camera.height > maxHeight_) {
    return RenderStatus::kTooLarge;
  }
  const auto fits = [&](const auto& view) {
    return view.empty() || (view.width == camera.width && view.height == camera.height &&
                            view.stride >= view.width);
  };
  if (!fits(targets.patchIds) || !fits(targets.triangles) || !fits(targets.depth)) {
    return RenderStatus::kBadTarget;
  }
  if (posed.vertices.size() != mesh.vertices.size() ||
      mesh.trianglePatch.size() != mesh.triangles.size()) {
    return RenderStatus::kMeshMismatch;
  }
  if (mesh.vertices.size() > screen_.size()) return RenderStatus::kTooManyVertices;

  clearDirty();
  width_ = camera.width;
  height_ = camera.height;
  stats_ = {};
  const ImageRegion view = options.viewport.empty()
                               ? ImageRegion::whole(width_, height_)
                               : options.viewport.clippedTo(width_, height_);
  if (view.empty()) return RenderStatus::kOk;  // nothing of the frame asked for: nothing written
  view_ = {view.x0, view.y0, view.x1 - 1, view.y1 - 1};
  projectVertices(posed, camera);
  const auto count = static_cast<std::int32_t>(mesh.triangles.size());
  for (std::int32_t t = 0; t < count; ++t) {
    const auto& tri = mesh.triangles[static_cast<std::size_t>(t)];
    if (tri[0] >= posed.vertices.size() || tri[1] >= posed.vertices.size() ||
        tri[2] >= posed.vertices.size()) {
      continue;  // a malformed mesh draws what it can rather than reading out of bounds
    }
    drawTriangle(t, tri, options.cullBackFaces);
  }
  resolveTargets(mesh, targets);
  return RenderStatus::kOk;
}

void Rasterizer::clearDirty() {
  for (int y = dirty_.y0; y <= dirty_.y1; ++y) {
    const std::size_t row = static_cast<std::size_t>(y) * width_;
    std::fill(invDepth_.begin() + row + dirty_.x0, invDepth_.begin() + row + dirty_.x1 + 1, 0.0f);
    std::fill(winner_.begin() + row + dirty_.x0, winner_.begin() + row + dirty_.x1 + 1,
              kNoTriangle);
  }
  dirty_ = {};
}

void Rasterizer::projectVertices(const PosedMesh& posed, const CameraIntrinsics& camera) {
  const double limit2 = maxNormalisedRadius2(camera);
  for (std::size_t i = 0; i < posed.vertices.size(); ++i) {
    const Vec3d p = posed.vertices[i].cast<double>();
    ScreenVertex& s = screen_[i];
    s = {};
    if (!(p.z() >= kNearPlaneMm) || !std::isfinite(p.x()) || !std::isfinite(p.y()) ||
        !std::isfinite(p.z())) {
      continue;  // invZ stays 0: near-plane (or garbage) vertex
    }
    const double nx = p.x() / p.z(), ny = p.y() / p.z();
    if (nx * nx + ny * ny > limit2) continue;
    const Vec2d pixel = camera.project(p);
    if (std::abs(pixel.x()) > kGuardBandPx || std::abs(pixel.y()) > kGuardBandPx) continue;
    s.x = roundToFixed(pixel.x() * kOne);
    s.y = roundToFixed(pixel.y() * kOne);
    s.invZ = static_cast<float>(1.0 / p.z());
  }
}

void Rasterizer::drawTriangle(std::int32_t index, const std::array<std::uint32_t, 3>& triangle,
                              bool cullBackFaces) {
  const ScreenVertex& sa = screen_[triangle[0]];
  ScreenVertex const* sb = &screen_[triangle[1]];
  ScreenVertex const* sc = &screen_[triangle[2]];
  if (sa.invZ == 0.0f || sb->invZ == 0.0f || sc->invZ == 0.0f) return;
  Fixed2 a{sa.x, sa.y}, b{sb->x, sb->y}, c{sc->x, sc->y};
  std::int64_t area = orient(a, b, c);
  if (area == 0) return;
  // Counter-clockwise seen from outside (mesh.h) is negative here, with y down.
  if (area > 0 && cullBackFaces) return;
  if (area < 0) {
    std::swap(b, c);
    std::swap(sb, sc);
    area = -area;
  }

  // The bounding box clipped to the frame (where a whole-frame render starts each row's 1/z
  // steps), then to the viewport.
  const std::int64_t frameX0 = std::max<std::int64_t>(ceilToPixel(std::min({a.x, b.x, c.x})), 0);
  const std::int64_t x0 = std::max<std::int64_t>(frameX0, view_.x0);
  const std::int64_t y0 = std::max<std::int64_t>(ceilToPixel(std::min({a.y, b.y, c.y})), view_.y0);
  const std::int64_t x1 = std::min<std::int64_t>(floorToPixel(std::max({a.x, b.x, c.x})), view_.x1);
  const std::int64_t y1 = std::min<std::int64_t>(floorToPixel(std::max({a.y, b.y, c.y})), view_.y1);
  ++stats_.trianglesDrawn;
  if (x0 > x1 || y0 > y1) return;

  // Edge functions at the first pixel centre, with the fill-rule bias folded in.
  const Fixed2 p{x0 * kOne, y0 * kOne};
  std::int64_t w0Row = orient(b, c, p) + fillBias(b, c);
  std::int64_t w1Row = orient(c, a, p) + fillBias(c, a);
  std::int64_t w2Row = orient(a, b, p) + fillBias(a, b);
  const std::int64_t w0dx = -(c.y - b.y) * kOne, w0dy = (c.x - b.x) * kOne;
  const std::int64_t w1dx = -(a.y - c.y) * kOne, w1dy = (a.x - c.x) * kOne;
  const std::int64_t w2dx = -(b.y - a.y) * kOne, w2dy = (b.x - a.x) * kOne;

  // 1/z is affine in screen space: 1/z = za + (zb - za) * w1 / area + (zc - za) * w2 / area.
  const double invArea = 1.0 / static_cast<double>(area);
  const double db = (sb->invZ - sa.invZ) * invArea, dc = (sc->invZ - sa.invZ) * invArea;
  const auto zAt = [&](std::int64_t w1, std::int64_t w2) {
    return sa.invZ + db * static_cast<double>(w1) + dc * static_cast<double>(w2);
  };
  // Stepped in double: float steps drift by ~1e-7 relative per pixel across wide triangles.
  const double zdx = db * static_cast<double>(w1dx) + dc * static_cast<double>(w2dx);
  // A viewport that cuts the triangle's left side: each row's 1/z still starts at the frame's
  // first column and takes the skipped steps, so every pixel gets the whole-frame value.
  const std::int64_t skipped = x0 - frameX0;
  const std::int64_t w1Skip = skipped * w1dx, w2Skip = skipped * w2dx;

  bool any = false;
  for (std::int64_t y = y0; y <= y1; ++y) {
    std::int64_t w0 = w0Row, w1 = w1Row, w2 = w2Row;
    double z = zAt(w1Row - w1Skip - fillBias(c, a), w2Row - w2Skip - fillBias(a, b));
    for (std::int64_t k = 0; k < skipped; ++k) z += zdx;
    const std::size_t row = static_cast<std::size_t>(y) * width_;
    for (std::int64_t x = x0; x <= x1; ++x) {
      if ((w0 | w1 | w2) >= 0) {
        const std::size_t i = row + static_cast<std::size_t>(x);
        const auto zf = static_cast<float>(z);
        if (zf > invDepth_[i]) {
          invDepth_[i] = zf;
          winner_[i] = index;
        }
        any = true;
      }
      w0 += w0dx;
      w1 += w1dx;
      w2 += w2dx;
      z += zdx;
    }
    w0Row += w0dy;
    w1Row += w1dy;
    w2Row += w2dy;
  }
  if (any) {
    markDirty({static_cast<int>(x0), static_cast<int>(y0), static_cast<int>(x1), static_cast<int>(y1)});
  }
}

void Rasterizer::markDirty(const Rect& drawn) {
  if (dirty_.x1 < dirty_.x0) {
    dirty_ = drawn;
    return;
  }
  dirty_.x0 = std::min(dirty_.x0, drawn.x0);
  dirty_.y0 = std::min(dirty_.y0, drawn.y0);
  dirty_.x1 = std::max(dirty_.x1, drawn.x1);
  dirty_.y1 = std::max(dirty_.y1, drawn.y1);
}

void Rasterizer::resolveTargets(const Mesh& mesh, const RenderTargets& targets) {
  // Every drawn pixel lies in the viewport, so the dirty rectangle does too.
  const int x0 = view_.x0, n = view_.x1 - view_.x0 + 1;
  for (int y = view_.y0; y <= view_.y1; ++y) {
    std::uint8_t* ids = targets.patchIds.empty() ? nullptr : targets.patchIds.row(y);
    std::int32_t* tris = targets.triangles.empty() ? nullptr : targets.triangles.row(y);
    float* depth = targets.depth.empty() ? nullptr : targets.depth.row(y);
    if (ids) std::fill_n(ids + x0, n, kBackground);
    if (tris) std::fill_n(tris + x0, n, kNoTriangle);
    if (depth) std::fill_n(depth + x0, n, 0.0f);
    if (y < dirty_.y0 || y > dirty_.y1) continue;
    const std::size_t row = static_cast<std::size_t>(y) * width_;
    for (int x = dirty_.x0; x <= dirty_.x1; ++x) {
      const std::int32_t t = winner_[row + static_cast<std::size_t>(x)];
      if (t == kNoTriangle) continue;
      ++stats_.pixelsCovered;
      if (ids) ids[x] = mesh.trianglePatch[static_cast<std::size_t>(t)];
      if (tris) tris[x] = t;
      if (depth) depth[x] = 1.0f / invDepth_[row + static_cast<std::size_t>(x)];
    }
  }
}

}  // namespace chromocap
