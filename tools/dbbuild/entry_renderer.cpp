#include "entry_renderer.h"

#include "chromocap/tiny_normalise.h"

#include <cstring>
#include <string>

namespace chromocap::dbbuild {

EntryImager::EntryImager(const Garment& garment, const CameraIntrinsics& camera, int vertexCount,
                         float referenceDepthMm, const MeanShiftParams& crop)
    : camera_(camera),
      referenceDepth_(referenceDepthMm),
      cropParams_(crop),
      rasterizer_(camera.width, camera.height, vertexCount),
      patchIds_(camera.width, camera.height),
      colourIds_(camera.width, camera.height) {
  for (int p = 1; p <= kPatchCount; ++p)
    patchToColour_[static_cast<std::size_t>(p)] = garment.patchColour[static_cast<std::size_t>(p - 1)];
}

Status EntryImager::image(const Mesh& mesh, const PosedMesh& posed, DatabaseEntry& entry) {
  RenderTargets targets;
  targets.patchIds = patchIds_.view();
  const RenderStatus status = rasterizer_.render(mesh, posed, camera_, targets);
  if (status != RenderStatus::kOk)
    return Status::error(std::string("rendering a database entry failed: ") + toString(status));
  std::memcpy(colourIds_.data(), patchIds_.data(),
              static_cast<std::size_t>(camera_.width) * static_cast<std::size_t>(camera_.height));
  remapIds(colourIds_.view(), patchToColour_);

  Crop crop;
  if (!meanShiftCrop(colourIds_.view(), cropParams_, crop))
    return Status::error("a database entry's garment is too small to crop");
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

  // The root (the hand's wrist, the body's pelvis) in the tiny image and its depth offset.
  const Vec3f root = entry.pose.head<3>();
  const Vec2f rootPixel = camera_.project(root.cast<double>()).cast<float>();
  entry.geometry.wristTiny = imageToTiny(crop, rootPixel);
  entry.geometry.cropHalfSize = crop.halfSize;
  entry.geometry.wristDepthOffsetMm = root.z() - referenceDepth_;
  return Status::ok();
}

}  // namespace chromocap::dbbuild
