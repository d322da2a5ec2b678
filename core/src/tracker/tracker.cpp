// Tracker::track(): the stages of Figure 5-6 in order; each stage's code is in its own file
// (pipeline.h lists them).
#include "chromocap/tracker.h"

#include "chromocap/tiny_distance.h"
#include "chromocap/tiny_normalise.h"
#include "tracker/pipeline.h"
#include "tracker/place_in_camera.h"

#include <cmath>
#include <string>

namespace chromocap {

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
  if (Status s = validateColourModel(colours); !s) return Status::error("colour model: " + s.message());
  auto pipeline = std::unique_ptr<Pipeline>(new Pipeline{
      tracking::SearchRegion(camera.width, camera.height,
                             {config.regionMargin, config.regionMinHalfSize, config.fullSearchInterval}),
      tracking::RegionClassifier(colours, camera.width, camera.height, config.colourThreshold,
                                 config.denoise),
      nullptr, nullptr});
  const bool wantHamming = config.lookup == LookupMethod::Hamming ||
                           (config.lookup == LookupMethod::Auto && database.hasCodes());
  if (wantHamming) {
    // Never fall back silently: brute force is ~100x slower on a large database (§4.2).
    Result<std::unique_ptr<HammingLookup>> h =
        HammingLookup::create(database, static_cast<std::size_t>(config.rerank));
    if (!h) return Status::error("tracker.lookup = hamming: " + h.message());
    pipeline->hamming = std::move(h.value());
  } else {
    pipeline->bruteForce = std::make_unique<BruteForceLookup>(database);
  }
  return std::unique_ptr<Tracker>(
      new Tracker(config, database, model, camera, clock, std::move(pipeline)));
}

Tracker::Tracker(const TrackerConfig& config, const DatabaseView& database,
                 const HandModel& model, const CameraIntrinsics& camera, const Clock* clock,
                 std::unique_ptr<Pipeline> pipeline)
    : config_(config),
      database_(database),
      model_(model),
      camera_(camera),
      clock_(clock),
      p_(std::move(pipeline)) {}

Tracker::~Tracker() = default;

void Tracker::setWhiteBalance(const Mat3f& w) { p_->classify.classifier().setWhiteBalance(w); }
ConstIdImageView Tracker::classified() const { return p_->classify.ids(); }
LookupMethod Tracker::lookupMethod() const {
  return p_->hamming ? LookupMethod::Hamming : LookupMethod::BruteForce;
}

void Tracker::reset() {
  p_->region.lost();
  p_->classify.clear();
}

std::uint64_t Tracker::now() const { return clock_ ? clock_->nowNs() : 0; }

TrackedPose Tracker::notFound(const Frame& frame, TrackStatus why) {
  diagnostics_.status = why;
  if (why != TrackStatus::kFrameSize) p_->region.lost();
  TrackedPose out;
  out.frame = frame.sequence;
  out.timestampNs = frame.timestampNs;
  return out;  // found = false, every other field zero: never a stale pose
}

TrackedPose Tracker::track(const Frame& frame) {
  const std::uint64_t t0 = now();
  diagnostics_.status = TrackStatus::kOk;
  diagnostics_.cropFound = false;
  diagnostics_.neighbourCount = 0;
  diagnostics_.glovePixels = 0;
  StageTimes& times = diagnostics_.times;
  times = {};
  if (frame.image.width != camera_.width || frame.image.height != camera_.height)
    return notFound(frame, TrackStatus::kFrameSize);

  // Region, classification and crop. A region that lost the glove is retried on the whole
  // frame at once, so a fast hand costs no frame.
  const ImageRegion whole = ImageRegion::whole(camera_.width, camera_.height);
  ImageRegion region = config_.stages.region ? p_->region.next() : whole;
  Crop crop;
  std::uint64_t tc = t0;
  for (;;) {
    diagnostics_.region = region;
    diagnostics_.fullFrame = region == whole;
    diagnostics_.glovePixels = p_->classify.classify(frame.image, region);
    const std::uint64_t t1 = now();
    times.classify += t1 - tc;
    diagnostics_.cropFound = diagnostics_.glovePixels >= config_.minGlovePixels &&
                             meanShiftCrop(subView(p_->classify.ids(), region), config_.crop, crop);
    tc = now();
    times.crop += tc - t1;
    if (diagnostics_.cropFound || diagnostics_.fullFrame) break;
    region = whole;
  }
  if (!diagnostics_.cropFound) return notFound(frame, TrackStatus::kNoGlove);
  crop.centreX += static_cast<float>(region.x0);
  crop.centreY += static_cast<float>(region.y0);
  diagnostics_.crop = crop;
  const std::uint64_t t2 = tc;

  normaliseToTiny(p_->classify.ids(), crop, diagnostics_.query);
  const std::uint64_t t3 = now();
  times.normalise = t3 - t2;

  const std::size_t k = p_->search(
      diagnostics_.query,
      std::span<Neighbour>(diagnostics_.neighbours.data(), static_cast<std::size_t>(config_.neighbours)));
  diagnostics_.neighbourCount = static_cast<int>(k);
  const std::uint64_t t4 = now();
  times.lookup = t4 - t3;
  if (k == 0) return notFound(frame, TrackStatus::kNoGlove);

  const std::size_t blended = config_.stages.blend ? k : 1;
  const BlendedEstimate estimate = blendNeighbours(
      database_, std::span<const Neighbour>(diagnostics_.neighbours.data(), blended));
  TrackedPose out;
  out.frame = frame.sequence;
  out.timestampNs = frame.timestampNs;
  out.found = true;
  out.pose = model_.clampToLimits(
      tracking::placeInCamera(estimate, crop, camera_, database_.metadata().referenceDepthMm));
  model_.forwardKinematics(out.pose, out.joints3);
  for (int j = 0; j < kJointCount; ++j)
    out.joints2[static_cast<std::size_t>(j)] =
        camera_.project(out.joints3[static_cast<std::size_t>(j)].cast<double>()).cast<float>();
  out.box = {crop.centreX - crop.halfSize, crop.centreY - crop.halfSize, 2.0f * crop.halfSize,
             2.0f * crop.halfSize};
  const float bestPx = tinyDistanceToPixels(diagnostics_.neighbours[0].distance);
  out.confidence = std::exp(-bestPx / config_.confidenceScalePx);
  p_->region.found(crop);
  const std::uint64_t t5 = now();
  times.blend = t5 - t4;
  times.total = t5 - t0;
  return out;
}

}  // namespace chromocap
