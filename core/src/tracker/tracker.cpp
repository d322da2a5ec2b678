#include "chromocap/tracker.h"

#include "chromocap/pose_math.h"
#include "chromocap/tiny_distance.h"
#include "chromocap/tiny_normalise.h"

#include <Eigen/Geometry>

#include <cmath>
#include <string>

namespace chromocap {

Status TrackerConfig::validate() const {
  if (neighbours < 1 || neighbours > static_cast<int>(kMaxNeighbours))
    return Status::error("tracker.neighbours: " + std::to_string(neighbours) + " is outside 1.." +
                         std::to_string(kMaxNeighbours));
  if (!(colourThreshold > 0.0f))
    return Status::error("tracker.colour_threshold: must be positive");
  if (minGlovePixels < crop.minPixels)
    return Status::error("tracker.min_glove_pixels: must be at least crop.min_pixels (" +
                         std::to_string(crop.minPixels) + ")");
  if (rerank < 1 || rerank > static_cast<int>(kHammingMaxK))
    return Status::error("tracker.rerank: " + std::to_string(rerank) + " is outside 1.." +
                         std::to_string(kHammingMaxK));
  if (!(confidenceScalePx > 0.0f))
    return Status::error("tracker.confidence_scale_px: must be positive");
  return Status::ok();
}

Result<std::unique_ptr<Tracker>> Tracker::create(const TrackerConfig& config,
                                                 const DatabaseView& database,
                                                 const HandModel& model,
                                                 const ColourModel& colours,
                                                 const CameraIntrinsics& camera,
                                                 const Clock* clock) {
  if (Status s = config.validate(); !s) return s;
  if (database.size() == 0) return Status::error(database.sourceName() + ": database is empty");
  if (std::abs(database.metadata().handLengthMm - model.handLengthMm()) > 0.5f)
    return Status::error(database.sourceName() + ": built for a " +
                         std::to_string(database.metadata().handLengthMm) +
                         " mm hand but the hand model is " +
                         std::to_string(model.handLengthMm()) + " mm");
  if (camera.width <= 0 || camera.height <= 0)
    return Status::error("camera: width and height must be positive");
  std::unique_ptr<HammingLookup> hamming;
  const bool wantHamming = config.lookup == LookupMethod::Hamming ||
                           (config.lookup == LookupMethod::Auto && database.hasCodes());
  if (wantHamming) {
    // Never fall back silently: brute force is ~100x slower on a large database (§4.2).
    Result<std::unique_ptr<HammingLookup>> h =
        HammingLookup::create(database, static_cast<std::size_t>(config.rerank));
    if (!h) return Status::error("tracker.lookup = hamming: " + h.message());
    hamming = std::move(h.value());
  }
  return std::unique_ptr<Tracker>(
      new Tracker(config, database, model, colours, camera, clock, std::move(hamming)));
}

Tracker::Tracker(const TrackerConfig& config, const DatabaseView& database,
                 const HandModel& model, const ColourModel& colours,
                 const CameraIntrinsics& camera, const Clock* clock,
                 std::unique_ptr<HammingLookup> hamming)
    : config_(config),
      database_(database),
      model_(model),
      camera_(camera),
      clock_(clock),
      classifier_(colours),
      bruteForce_(hamming ? nullptr : std::make_unique<BruteForceLookup>(database)),
      hamming_(std::move(hamming)),
      raw_(camera.width, camera.height),
      ids_(camera.width, camera.height) {
  classifier_.setThreshold(config.colourThreshold);
}

std::size_t Tracker::search(const TinyImage& query, std::span<Neighbour> out) {
  return hamming_ ? hamming_->search(query, out) : bruteForce_->search(query, out);
}

std::uint64_t Tracker::now() const { return clock_ ? clock_->nowNs() : 0; }

TrackedPose Tracker::notFound(const Frame& frame) const {
  TrackedPose out;
  out.frame = frame.sequence;
  out.timestampNs = frame.timestampNs;
  return out;  // found = false, zero pose: never a stale one
}

// The database renders every entry with the hand's centre on the optical axis at the reference
// depth (tools/dbbuild). A query crop of half-size h therefore sees the hand's centre at about
// referenceDepth * h0 / h, where h0 is the entry's crop half-size; the wrist sits
// wristDepthOffset behind that, on the ray through its pixel. The entry's orientation is
// relative to a hand seen along the optical axis, so it is turned by the rotation that takes
// the optical axis onto the ray through the crop centre.
HandPose Tracker::placeInCamera(const BlendedEstimate& blended) const {
  const Crop& crop = diagnostics_.crop;
  const EntryGeometry& g = blended.geometry;
  HandPose q = blended.pose;
  const float centreDepth =
      database_.metadata().referenceDepthMm * g.cropHalfSize / std::max(crop.halfSize, 1.0f);
  const float wristDepth = centreDepth + g.wristDepthOffsetMm;
  const Vec2f wristPixel = tinyToImage(crop, g.wristTiny);
  const Vec3d wristRay = camera_.unproject(wristPixel.cast<double>());
  const Vec3d wrist = wristRay * (wristDepth / wristRay.z());
  const Vec3d centreRay = camera_.unproject(Vec2d(crop.centreX, crop.centreY));
  const Eigen::Quaternionf toRay =
      Eigen::Quaternionf::FromTwoVectors(Vec3f::UnitZ(), centreRay.cast<float>());
  setPoseRotation(q, (toRay * poseRotation(q)).normalized());
  q[dof::kTx] = static_cast<float>(wrist.x());
  q[dof::kTy] = static_cast<float>(wrist.y());
  q[dof::kTz] = static_cast<float>(wrist.z());
  return q;
}

TrackedPose Tracker::track(const Frame& frame) {
  const std::uint64_t t0 = now();
  diagnostics_.cropFound = false;
  diagnostics_.neighbourCount = 0;
  diagnostics_.glovePixels = 0;
  StageTimes& times = diagnostics_.times;
  times = {};
  if (frame.image.width != camera_.width || frame.image.height != camera_.height)
    return notFound(frame);

  classifier_.classify(frame.image, config_.denoise ? raw_.view() : ids_.view());
  if (config_.denoise) denoiseIds(raw_.view(), ids_.view());
  int glove = 0;
  for (int y = 0; y < ids_.height(); ++y)
    for (int x = 0; x < ids_.width(); ++x) glove += ids_.at(x, y) != kBackground;
  diagnostics_.glovePixels = glove;
  const std::uint64_t t1 = now();
  times.classify = t1 - t0;
  if (glove < config_.minGlovePixels) return notFound(frame);

  diagnostics_.cropFound = meanShiftCrop(ids_.view(), config_.crop, diagnostics_.crop);
  const std::uint64_t t2 = now();
  times.crop = t2 - t1;
  if (!diagnostics_.cropFound) return notFound(frame);

  normaliseToTiny(ids_.view(), diagnostics_.crop, diagnostics_.query);
  const std::uint64_t t3 = now();
  times.normalise = t3 - t2;

  const std::size_t k = search(
      diagnostics_.query,
      std::span<Neighbour>(diagnostics_.neighbours.data(), static_cast<std::size_t>(config_.neighbours)));
  diagnostics_.neighbourCount = static_cast<int>(k);
  const std::uint64_t t4 = now();
  times.lookup = t4 - t3;
  if (k == 0) return notFound(frame);

  const BlendedEstimate blended = blendNeighbours(
      database_, std::span<const Neighbour>(diagnostics_.neighbours.data(), k));
  TrackedPose out;
  out.frame = frame.sequence;
  out.timestampNs = frame.timestampNs;
  out.found = true;
  out.pose = model_.clampToLimits(placeInCamera(blended));
  model_.forwardKinematics(out.pose, out.joints3);
  for (int j = 0; j < kJointCount; ++j)
    out.joints2[static_cast<std::size_t>(j)] =
        camera_.project(out.joints3[static_cast<std::size_t>(j)].cast<double>()).cast<float>();
  const float bestPx = tinyDistanceToPixels(diagnostics_.neighbours[0].distance);
  out.confidence = std::exp(-bestPx / config_.confidenceScalePx);
  const std::uint64_t t5 = now();
  times.blend = t5 - t4;
  times.total = t5 - t0;
  return out;
}

}  // namespace chromocap
