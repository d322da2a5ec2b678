// The Figure 3-5 study on our data: database retrieval error against the number of patches
// on the glove (§3.2).
//
// Our mesh's patch layout is fixed at twenty patches, so gloves with fewer patches are made by
// MERGING patches into anatomical groups, each group one colour: 1 (a uniformly coloured
// glove: the silhouette only), 2 (fingers | palm), 3 (fingers | back | palm side), 5 (thumb |
// index + middle | ring + little | back | palm side), 7 (each finger | back | palm side), 9
// (each finger | back distal | back proximal + wrist | palm distal | palm proximal + wrist),
// and 20: the real glove, twenty patches in ten colours. The tiny image holds at most ten
// colour ids (tiny_normalise.h), so there is nothing between 9 distinct patches and the
// 20-patch, 10-colour glove; the thesis went up to 75 patches.
//
// Retrieval: the same database poses (natural poses at sampled orientations, as the database
// builder makes them) and held-out queries (another seed) are rendered once; for each glove
// the patch ids are recoloured, cropped and normalised exactly as the database does, and each
// query's nearest database entry under the Hausdorff-like tiny distance (§4.1.3) is retrieved.
// The error is the RMS distance (mm) between the query's and the retrieved pose's vertices,
// wrist at the origin, global rotation included (dbbuild::vertexSignature).
#pragma once

#include "chromocap/garment.h"
#include "chromocap/hand_model.h"
#include "chromocap/status.h"
#include "orientation_sampler.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace chromocap::garment {

// patch (0-based) -> group colour 1..n for the merged gloves above; n = 20 gives the glove's
// own colours. Other n are refused.
Result<std::array<std::uint8_t, kPatchCount>> mergedPatchColours(int patchCount, const Garment& glove);
std::vector<int> studyPatchCounts();  // 1, 2, 3, 5, 7, 9, 20

struct PatchStudyOptions {
  int databaseSize = 3000;
  int queries = 300;
  std::uint64_t seed = 35;
  std::vector<int> patchCounts = studyPatchCounts();
  dbbuild::OrientationEnvelope orientations;
};

struct PatchStudyPoint {
  int patches = 0;
  int colours = 0;
  double meanErrorMm = 0.0;
  double medianErrorMm = 0.0;
};

using StudyProgress = std::function<void(const char* stage, int done, int total)>;
Result<std::vector<PatchStudyPoint>> runPatchStudy(const HandModel& model, const Garment& glove,
                                                   const PatchStudyOptions& options,
                                                   const StudyProgress& progress = {});

}  // namespace chromocap::garment
