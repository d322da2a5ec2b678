// Rasterised 40 x 40 hand images of patch ids (§3.3: "N synthetic rasterized 40 x 40
// hand-images that span common hand poses"), from the database builder's natural poses and
// orientations, cropped as the database crops them (§4.1.2).
#pragma once

#include "chromocap/hand_model.h"
#include "chromocap/status.h"
#include "chromocap/tiny_image.h"
#include "orientation_sampler.h"

#include <array>
#include <cstdint>
#include <vector>

namespace chromocap::garment {

// Patch ids 0 (background) or 1..kPatchCount, row-major kTinySize x kTinySize.
using TinyPatchImage = std::array<std::uint8_t, kTinyPixels>;

struct HandImageOptions {
  int count = 2000;
  std::uint64_t seed = 33;
  dbbuild::OrientationEnvelope orientations;
};

// Each image: pose i of naturalPoseCollection at orientation i of the envelope, rendered at
// the database's reference depth by dbbuild::EntryRenderer, cropped by meanShiftCrop on the
// colour ids, and the patch id at each tiny pixel's centre.
Result<std::vector<TinyPatchImage>> renderHandImages(const HandModel& model,
                                                     const HandImageOptions& options);

}  // namespace chromocap::garment
