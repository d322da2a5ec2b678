// Fixed-point encoding of one entry's records (layouts in database_format.h).
#pragma once

#include "chromocap/database.h"

#include <cstddef>

namespace chromocap::detail {

// Encoders check ranges first and leave `out` untouched on failure; the message names the
// field. `out` points at one record of the section's record size. Tiny images: tiny_runs.h.
Status encodePose(const HandPose& pose, const EntryGeometry& geometry, std::byte* out);
Status encodeCentroids(const PatchCentroids& centroids, std::byte* out);

HandPose decodePose(const std::byte* record);
EntryGeometry decodeGeometry(const std::byte* record);
PatchCentroids decodeCentroids(const std::byte* record);

}  // namespace chromocap::detail
