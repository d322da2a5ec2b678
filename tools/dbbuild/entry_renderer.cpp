#include "entry_renderer.h"

#include "chromocap/tiny_normalise.h"

#include <algorithm>
#include <cstring>

namespace chromocap::dbbuild {

HandPose placeAtReference(const HandModel& model, const HandPose& q, float referenceDepthMm,
                          PosedMesh& scratch) {
  HandPose placed = q;
  placed.head<3>().setZero();
  model.pose(placed, scratch);
  Vec3f centre = Vec3f::Zero();
  for (const Vec3f& v : scratch.vertices) centre += v;
  centre /= static_cast<float>(scratch.vertices.size());
  placed.head<3>() = Vec3f(0.0f, 0.0f, referenceDepthMm) - centre;
  return placed;
}

EntryRenderer::EntryRenderer(const HandModel& model, const Garment& garment,
                             const CameraIntrinsics& camera, float referenceDepthMm,
                             const MeanShiftParams& crop)
    : model_(model),
      camera_(camera),
      referenceDepth_(referenceDepthMm),
      cropParams_(crop),
      rasterizer_(camera.width, camera.height,
                  static_cast<int>(model.mesh().vertices.size())),
      patchIds_(camera.width, camera.height),
      colourIds_(camera.width, camera.height) {
  for (int p = 1; p <= kPatchCount; ++p)
    patchToColour_[static_cast<std::size_t>(p)] = garment.patchColour[static_cast<std::size_t>(p - 1)];
}

Result<DatabaseEntry> EntryRenderer::render(const HandPose& q) {
  DatabaseEntry entry;
  entry.pose = placeAtReference(model_, q, referenceDepth_, posed_);
  model_.pose(entry.pose, posed_);
  RenderTargets targets;
  targets.patchIds = patchIds_.view();
  const RenderStatus status = rasterizer_.render(model_.mesh(), posed_, camera_, targets);
  if (status != RenderStatus::kOk)
    return Status::error(std::string("rendering a database entry failed: ") + toString(status));
  std::memcpy(colourIds_.data(), patchIds_.data(),
              static_cast<std::size_t>(camera_.width) * static_cast<std::size_t>(camera_.height));
  remapIds(colourIds_.view(), patchToColour_);

  Crop crop;
  if (!meanShiftCrop(colourIds_.view(), cropParams_, crop))
    return Status::error("a database entry's glove is too small to crop");
  normaliseToTiny(colourIds_.view(), crop, entry.tiny);

  // Patch centroids, moved from render pixels into tiny pixels.
  const PatchCentroids image = computePatchCentroids(patchIds_.view());
  entry.centroids = image;
  // A centroid outside the crop (a patch cut by the crop's edge) is stored as not visible.
  for (std::size_t p = 0; p < kPatchCount; ++p) {
    if (image.pixelCount[p] == 0) continue;
    const Vec2f tiny = imageToTiny(crop, image.position[p]);
    const bool inside = tiny.x() >= 0.0f && tiny.y() >= 0.0f && tiny.x() < kTinySize - 0.25f &&
                        tiny.y() < kTinySize - 0.25f;
    entry.centroids.position[p] = inside ? tiny : Vec2f::Zero();
    if (!inside) entry.centroids.pixelCount[p] = 0;
  }

  const Vec3f wrist = entry.pose.head<3>();
  const Vec2f wristPixel = camera_.project(wrist.cast<double>()).cast<float>();
  entry.geometry.wristTiny = imageToTiny(crop, wristPixel);
  entry.geometry.cropHalfSize = crop.halfSize;
  entry.geometry.wristDepthOffsetMm = wrist.z() - referenceDepth_;
  return entry;
}

}  // namespace chromocap::dbbuild
