#include "hand_images.h"

#include "entry_renderer.h"
#include "natural_poses.h"

#include "chromocap/camera.h"
#include "chromocap/garment.h"
#include "chromocap/mean_shift_crop.h"
#include "chromocap/pose_math.h"
#include "chromocap/tiny_normalise.h"

#include <cmath>

namespace chromocap::garment {

Result<std::vector<TinyPatchImage>> renderHandImages(const HandModel& model,
                                                     const HandImageOptions& options) {
  if (options.count < 1) return Result<std::vector<TinyPatchImage>>::error("need at least one hand image");
  if (Status s = options.orientations.validate(); !s) return s;
  const CameraIntrinsics camera;
  constexpr float kReferenceDepthMm = 700.0f;  // as dbbuild::BuildOptions
  dbbuild::EntryRenderer renderer(model, defaultGlove(), camera, kReferenceDepthMm);
  const std::vector<HandPose> poses =
      dbbuild::naturalPoseCollection(model, static_cast<std::size_t>(options.count), options.seed);
  std::vector<TinyPatchImage> images;
  images.reserve(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    HandPose q = poses[i];
    setPoseRotation(q, dbbuild::sampleOrientation(options.orientations, options.seed * 1000003u + i));
    if (!renderer.render(q)) continue;  // a glove too small to crop: not an image of a hand
    Crop crop;
    if (!meanShiftCrop(renderer.colourIds().view(), MeanShiftParams{}, crop)) continue;
    const Image<std::uint8_t>& ids = renderer.patchIds();
    TinyPatchImage tiny{};
    for (int y = 0; y < kTinySize; ++y)
      for (int x = 0; x < kTinySize; ++x) {
        const Vec2f p = tinyToImage(crop, Vec2f(float(x), float(y)));
        const int px = static_cast<int>(std::lround(p.x())), py = static_cast<int>(std::lround(p.y()));
        const bool inside = px >= 0 && py >= 0 && px < ids.width() && py < ids.height();
        tiny[static_cast<std::size_t>(y * kTinySize + x)] = inside ? ids.at(px, py) : kBackground;
      }
    images.push_back(tiny);
  }
  if (images.empty()) return Result<std::vector<TinyPatchImage>>::error("no hand image could be rendered");
  return images;
}

}  // namespace chromocap::garment
