#include "body/body_view.h"

#include "chromocap/tiny_normalise.h"
#include "tracker/place_in_camera.h"

#include <algorithm>
#include <cmath>

namespace chromocap::body {

BodyView::BodyView(int index, const BodyModel& model, const Garment& garment, const ColourModel& colours,
                   WhiteBalanceTracker whiteBalance, std::unique_ptr<HammingLookup> lookup,
                   const DatabaseView& database, const StereoRig& rig, const ViewSettings& settings,
                   Rasterizer& rasterizer, PosedMesh& posed)
    : index_(index),
      model_(model),
      camera_(rig.cameras[static_cast<std::size_t>(index)]),
      stageToCamera_(rig.stageToCamera[static_cast<std::size_t>(index)]),
      cameraToStage_(stageToCamera_.inverse()),
      settings_(settings),
      classifier_(colours, std::max(camera_.width, 64)),
      whiteBalance_(std::move(whiteBalance)),
      fixedW_(whiteBalance_.whiteBalanceQ12()),
      lookup_(std::move(lookup)),
      database_(database),
      rasterizer_(rasterizer),
      posed_(posed),
      ids_(camera_.width, camera_.height),
      patches_(camera_.width, camera_.height),
      triangles_(camera_.width, camera_.height) {
  std::array<int, kColourCount + 1> n{};
  for (int p = 1; p <= kPatchCount; ++p) {
    const std::uint8_t c = garment.patchColour[static_cast<std::size_t>(p - 1)];
    patchesOfColour_[c][static_cast<std::size_t>(n[c]++)] = static_cast<std::uint8_t>(p);
  }
  region_ = ImageRegion::whole(camera_.width, camera_.height);
}

void BodyView::classify(const RgbImageView& frame) {
  if (!tracking_) region_ = ImageRegion::whole(camera_.width, camera_.height);
  const IdImageView ids = subView(ids_.view(), region_);
  if (settings_.whiteBalance) {
    whiteBalance_.classify(classifier_, frame, region_, {}, expectedPixels_, ids);
  } else {
    classifier_.classifyRegion(frame, region_, fixedW_, {}, ids);
  }
}

std::optional<BodyPose> BodyView::estimate() {
  const IdImageView ids = subView(ids_.view(), region_);
  Crop local;
  if (!meanShiftCrop(ConstIdImageView(ids), {}, local)) {
    tracking_ = false;
    return std::nullopt;
  }
  normaliseToTiny(ConstIdImageView(ids), local, tiny_);
  const std::size_t found = lookup_->search(tiny_, neighbours_);
  if (found == 0) return std::nullopt;
  crop_ = {local.centreX + static_cast<float>(region_.x0), local.centreY + static_cast<float>(region_.y0),
           local.halfSize};
  const BlendedEstimate blended = blendNeighbours(database_, {neighbours_.data(), found});
  const BodyPose inCamera = tracking::placeInCamera(blended, crop_, camera_, database_.metadata().referenceDepthMm);
  return transformBodyPose(inCamera, cameraToStage_);
}

void BodyView::pose(const BodyPose& stagePose) {
  model_.pose(transformBodyPose(stagePose, stageToCamera_), posed_);
}

void BodyView::render(const ImageRegion& viewport) {
  RenderTargets t;
  t.patchIds = patches_.view();
  t.triangles = triangles_.view();
  RenderOptions o;
  o.viewport = viewport;
  rasterizer_.render(model_.mesh(), posed_, camera_, t, o);
}

namespace {

bool inside(const ImageRegion& inner, const ImageRegion& outer) {
  return inner.x0 >= outer.x0 && inner.y0 >= outer.y0 && inner.x1 <= outer.x1 && inner.y1 <= outer.y1;
}

ImageRegion bounding(const ImageRegion& a, const ImageRegion& b) {
  return {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
}

}  // namespace

int BodyView::addConstraints(const BodyPose& q, BodyConstraint* out, int capacity) {
  if (!(rendered_ && *rendered_ == q && inside(region_, renderedRegion_))) {
    pose(q);
    render(region_);
    rendered_ = q;
    renderedRegion_ = region_;
  }
  // Predicted centroids per patch.
  std::array<Vec2f, kPatchCount + 1> predicted;  // Eigen vectors are not zeroed by {}
  predicted.fill(Vec2f::Zero());
  std::array<int, kPatchCount + 1> predictedCount{};
  for (int y = region_.y0; y < region_.y1; ++y) {
    const std::uint8_t* row = patches_.view().row(y);
    for (int x = region_.x0; x < region_.x1; ++x) {
      if (row[x] == kBackground) continue;
      predicted[row[x]] += Vec2f(static_cast<float>(x), static_cast<float>(y));
      ++predictedCount[row[x]];
    }
  }
  for (int p = 1; p <= kPatchCount; ++p)
    if (predictedCount[static_cast<std::size_t>(p)] > 0)
      predicted[static_cast<std::size_t>(p)] /= static_cast<float>(predictedCount[static_cast<std::size_t>(p)]);
  // Observed: each pixel to the nearer predicted patch of its colour, if near enough.
  std::array<Vec2f, kPatchCount + 1> observed;
  observed.fill(Vec2f::Zero());
  std::array<int, kPatchCount + 1> observedCount{};
  std::array<float, kPatchCount + 1> reach2{};
  for (int p = 1; p <= kPatchCount; ++p) {
    const float r = std::max(40.0f, 2.5f * std::sqrt(static_cast<float>(predictedCount[static_cast<std::size_t>(p)])));
    reach2[static_cast<std::size_t>(p)] = r * r;
  }
  for (int y = region_.y0; y < region_.y1; ++y) {
    const std::uint8_t* row = ids_.view().row(y);
    for (int x = region_.x0; x < region_.x1; ++x) {
      const std::uint8_t c = row[x];
      if (c == kBackground) continue;
      const Vec2f px(static_cast<float>(x), static_cast<float>(y));
      int best = 0;
      float bestD = 0;
      for (std::uint8_t p : patchesOfColour_[c]) {
        if (predictedCount[p] == 0) continue;
        const float d = (px - predicted[p]).squaredNorm();
        if (d < reach2[p] && (best == 0 || d < bestD)) best = p, bestD = d;
      }
      if (best == 0) continue;
      observed[static_cast<std::size_t>(best)] += px;
      ++observedCount[static_cast<std::size_t>(best)];
    }
  }
  // The visible pixel nearest each predicted centroid names the constraint's triangle.
  std::array<float, kPatchCount + 1> nearest;
  nearest.fill(1e30f);
  std::array<std::int32_t, kPatchCount + 1> triangle;
  triangle.fill(kNoTriangle);
  for (int y = region_.y0; y < region_.y1; ++y) {
    const std::uint8_t* row = patches_.view().row(y);
    const std::int32_t* tri = triangles_.view().row(y);
    for (int x = region_.x0; x < region_.x1; ++x) {
      const std::uint8_t p = row[x];
      if (p == kBackground) continue;
      const float d = (Vec2f(static_cast<float>(x), static_cast<float>(y)) - predicted[p]).squaredNorm();
      if (d < nearest[p]) nearest[p] = d, triangle[p] = tri[x];
    }
  }
  int n = 0;
  const Mesh& mesh = model_.mesh();
  for (int p = 1; p <= kPatchCount && n < capacity; ++p) {
    const auto k = static_cast<std::size_t>(p);
    if (observedCount[k] < settings_.minPatchPixels || predictedCount[k] < settings_.minPatchPixels ||
        triangle[k] == kNoTriangle)
      continue;
    const std::uint32_t vertex = mesh.triangles[static_cast<std::size_t>(triangle[k])][0];
    const Vec2f vertexPixel = camera_.project(posed_.vertices[vertex].cast<double>()).cast<float>();
    out[n].view = static_cast<std::uint8_t>(index_);
    out[n].vertex = vertex;
    out[n].target = observed[k] / static_cast<float>(observedCount[k]) + (vertexPixel - predicted[k]);
    ++n;
  }
  return n;
}

void BodyView::finish(const RgbImageView& frame, const BodyPose& q) {
  pose(q);
  // The next region: the posed body's box in this view (all of it, not only the old region).
  float x0 = 1e9f, y0 = 1e9f, x1 = -1e9f, y1 = -1e9f;
  for (const Vec3f& v : posed_.vertices) {
    if (v.z() < 100.0f) continue;
    const Vec2f p = camera_.project(v.cast<double>()).cast<float>();
    x0 = std::min(x0, p.x()), y0 = std::min(y0, p.y()), x1 = std::max(x1, p.x()), y1 = std::max(y1, p.y());
  }
  ImageRegion next{};
  if (x1 >= x0) {
    const float mx = settings_.regionMargin * (x1 - x0), my = settings_.regionMargin * (y1 - y0);
    next = ImageRegion{static_cast<int>(std::floor(x0 - mx)), static_cast<int>(std::floor(y0 - my)),
                       static_cast<int>(std::ceil(x1 + mx)) + 1, static_cast<int>(std::ceil(y1 + my)) + 1}
               .clippedTo(camera_.width, camera_.height);
  }
  // One render for this frame's white balance (the old region) and the next frame's first
  // constraints (the next region, if the next start is q).
  const ImageRegion viewport = next.empty() ? region_ : bounding(region_, next);
  render(viewport);
  rendered_ = q;
  renderedRegion_ = viewport;
  int covered = 0;  // the body's pixels in the old region (the rasterizer's count is the viewport's)
  for (int y = region_.y0; y < region_.y1; ++y) {
    const std::int32_t* tri = triangles_.view().row(y);
    for (int x = region_.x0; x < region_.x1; ++x) covered += tri[x] != kNoTriangle;
  }
  if (settings_.whiteBalance && covered > 0)
    whiteBalance_.update(frame, region_, patches_.view(), subView(ConstIdImageView(ids_.view()), region_));
  expectedPixels_ = covered;
  if (x1 < x0) {
    tracking_ = false;
    return;
  }
  region_ = next;
  tracking_ = !region_.empty();
}

}  // namespace chromocap::body
