// Figure 4-5 of the thesis: how close the database's nearest neighbours come to a query as the
// database grows. For random natural poses at random orientations (rendered without noise, as
// §4.1.1's synthetic test poses), the RMS vertex distance (mm) to the pose-space nearest entry
// and to the image-space nearest entry (the one the tracker would retrieve).
#pragma once

#include "chromocap/database.h"
#include "chromocap/garment.h"
#include "chromocap/hand_model.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace chromocap::eval {

struct CoveragePoint {
  std::size_t size = 0;        // entries: the first `size` of the database
  double poseNnMm = 0;         // mean RMS vertex distance to the pose nearest neighbour
  double imageNnMm = 0;        // ... to the image nearest neighbour (Hausdorff-like distance)
  double imageNnPx = 0;        // mean image distance of that neighbour, tiny pixels
};

struct CoverageOptions {
  std::vector<std::size_t> sizes;  // ascending, each <= database size
  int queries = 100;
  std::uint64_t seed = 4005;       // query poses and orientations (distinct from the builder's)
  int threads = 0;
};

// Prefixes of a database built by tools/dbbuild are themselves low-dispersion samples
// (articulations in farthest-point order, each with its block of orientations), so one
// database serves every size.
std::vector<CoveragePoint> databaseCoverage(
    const HandModel& model, const Garment& garment, const DatabaseView& database,
    const CoverageOptions& options,
    const std::function<void(std::size_t done, std::size_t total)>& progress = {});

}  // namespace chromocap::eval
