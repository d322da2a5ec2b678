// §5.3.3 pose-assisted colour classification: the rasterized blended pose r_b as a prior.
//
// For a pixel (x, y) of the region and colour k, d_xy(r_b, k) is the distance to the nearest
// pixel that r_b predicts to have colour k. The refined id is
//   argmin_k ||W I_xy - mu_k||_Sigma_k + C d_xy(r_b, k)   if that sum is < T, else background,
// with C = priorGain / s (s the crop scale in pixels; the thesis' C = 6/s) and T = 5. A colour
// r_b does not predict anywhere in the region has d = infinity and is never chosen. Each
// colour covers two patches: the classifier also labels a pixel with the patch of that nearest
// predicted pixel, which gives the image-side patch centroids of the IK (§5.3.4).
//
// Choices, and what they cost (bench/colour_bench.cpp, docs/COLOUR.md):
// - d is computed on a grid of square cells of c = ceil(max(w, h) / maxGridSide) pixels
//   (a 200x200 region with the default 64: 4-pixel cells, 50x50): a cell is a site of colour k
//   when any predicted pixel in it has colour k, and a pixel's d is c times its cell's distance
//   to the nearest site cell (exact Euclidean between cells, integer; 0 inside a site cell).
//   Since C d moves the score by C c per cell (0.12 sigma for 4-pixel cells of a 200-pixel
//   crop), the grid is far finer than the prior needs.
// - The ten Mahalanobis distances come from a table over the 32^3 RGB bins of the white-
//   balanced pixel (320 KiB, distances in 1/16 sigma, saturating at 15.9), built once from the
//   model (~3 ms): one read of ten adjacent bytes per pixel, 0.37 ms per 200x200 region against
//   1.25 ms for the ten quadratic forms in float; the table's quantisation is the one the plain
//   classifier already has (the covariance includes it, colour_model.h).
// - Whole refinement of a 200x200 region: 0.54 ms on one core of the development machine.
// - Pixels farther than T / C from every predicted pixel (in whole cells, with the rounding
//   bounded) cannot score below T; they are set to background without being looked at. The
//   output is the same bits; the cost follows the predicted hand, not the region (§5.3.3's
//   prior is what makes this exact).
// - Scores are integers in 1/16 sigma: a colour whose Mahalanobis distance alone reaches the
//   best score so far is skipped before its prior is looked up; ties keep the lower colour id.
//   A second table (64 KiB) holds per bin the colours whose distance alone is below T, so a
//   pixel no colour can claim (most of a region) costs its white balance and one read.
// No allocation per call; bit-identical on every architecture.
#pragma once

#include "chromocap/colour_model.h"
#include "chromocap/garment.h"
#include "chromocap/image.h"
#include "chromocap/labelled_distance.h"
#include "chromocap/status.h"
#include "chromocap/types.h"
#include "chromocap/white_balance.h"

#include <array>
#include <cstdint>
#include <vector>

namespace chromocap {

struct PoseAssistedConfig {
  float priorGain = 6.0f;   // C = priorGain / s (§5.3.3)
  float threshold = 5.0f;   // T (§5.3.3), Mahalanobis units
  int maxGridSide = 64;     // cells along the region's longer side for d_xy (4..180)
};

// Checks every field; the message names the first bad one.
Status validatePoseAssistedConfig(const PoseAssistedConfig& config);

struct PoseAssistedInput {
  RgbImageView frame;
  ImageRegion region;             // inside the frame
  WhiteBalanceQ12 whiteBalance;
  ConstIdImageView predicted;     // r_b: patch ids (0, 1..kPatchCount) the frame's size
  float cropScale = 1.0f;         // s, pixels (> 0)
  ConstIdImageView foreground{};  // optional §5.3.1 background mask, the frame's size; 0 = background
};

// Both views have the region's size (pixel (0, 0) is (region.x0, region.y0)).
struct PoseAssistedOutput {
  IdImageView colours;  // refined colour ids r~ (0, 1..kColourCount)
  IdImageView patches;  // the patch of each classified pixel's nearest predicted pixel of its colour, else 0
};

struct PoseAssistedStats {
  int classified = 0;  // pixels given a colour
  int cellSize = 0;    // pixels per grid cell side
  int gridWidth = 0, gridHeight = 0;
  int predictedColours = 0;  // colours r_b predicts inside the region
};

class PoseAssistedClassifier {
 public:
  // The model must pass validateColourModel and the garment's patchColour must hold colour
  // ids 1..kColourCount (parseGarment guarantees both for files); the config is validated.
  static Result<PoseAssistedClassifier> create(const ColourModel& model, const Garment& garment,
                                               const PoseAssistedConfig& config = {});

  // Classifies input.region into `out`. No allocation.
  PoseAssistedStats classify(const PoseAssistedInput& input, const PoseAssistedOutput& out);

  const PoseAssistedConfig& config() const { return config_; }
  // The ten quantised Mahalanobis distances (1/16 sigma) of an already white-balanced pixel.
  const std::uint8_t* distances(const std::uint8_t* balancedRgb) const;

 private:
  PoseAssistedClassifier(const ColourModel& model, const Garment& garment, const PoseAssistedConfig& config);
  void buildSites(const PoseAssistedInput& input, int cell, int gw, int gh);
  ImageRegion reachable(std::uint64_t gain, int limit, int cell, int width, int height) const;

  PoseAssistedConfig config_;
  std::array<std::uint8_t, kPatchCount + 1> patchColour_{};  // patch id -> colour id, [0] = 0
  std::vector<std::uint8_t> distanceLut_;  // 32^3 bins x kColourCount, 1/16 sigma
  std::vector<std::uint16_t> candidates_;  // per bin: bit k - 1 when colour k's distance is < T
  std::vector<std::uint32_t> sqrtQ8_;      // floor(256 sqrt(i)) for every grid squared distance
  LabelledDistanceTransform transform_;
  std::vector<std::uint8_t> sites_;        // kColourCount grids: nearest-site patch labels in
  std::vector<std::uint16_t> squared_;     // kColourCount grids of squared cell distances
  std::vector<std::uint8_t> labels_;       // kColourCount grids of nearest-site patches
  std::array<bool, kColourCount> present_{};
  ImageRegion siteCells_{0, 0, -1, -1};  // inclusive bounds (cells) of every colour's sites; x1 < 0: none
};

}  // namespace chromocap
