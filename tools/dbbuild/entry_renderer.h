// Renders one database entry (§4.1): the posed glove at the reference position, its id map
// normalised to a tiny image by the same code path that normalises camera queries, and the
// per-patch centroids and image geometry the tracker needs.
#pragma once

#include "chromocap/camera.h"
#include "chromocap/database.h"
#include "chromocap/garment.h"
#include "chromocap/hand_model.h"
#include "chromocap/image.h"
#include "chromocap/mean_shift_crop.h"
#include "chromocap/mesh.h"
#include "chromocap/rasterizer.h"
#include "chromocap/status.h"

#include <array>
#include <cstdint>

namespace chromocap::dbbuild {

// Places the hand so that the mean of its posed vertices lies on the optical axis at
// `referenceDepthMm` (the convention Tracker::placeInCamera() inverts). Returns the pose with
// its translation set.
HandPose placeAtReference(const HandModel& model, const HandPose& q, float referenceDepthMm,
                          PosedMesh& scratch);

// One renderer per thread: owns its rasterizer and buffers.
class EntryRenderer {
 public:
  EntryRenderer(const HandModel& model, const Garment& garment, const CameraIntrinsics& camera,
                float referenceDepthMm, const MeanShiftParams& crop = {});

  // q: articulation + orientation (translation ignored). Fails when the glove is not visible
  // enough to crop (never for sane orientations at the reference depth).
  Result<DatabaseEntry> render(const HandPose& q);

  const Image<std::uint8_t>& patchIds() const { return patchIds_; }
  const Image<std::uint8_t>& colourIds() const { return colourIds_; }

 private:
  const HandModel& model_;
  CameraIntrinsics camera_;
  float referenceDepth_;
  MeanShiftParams cropParams_;
  std::array<std::uint8_t, kPatchCount + 1> patchToColour_{};
  Rasterizer rasterizer_;
  PosedMesh posed_;
  Image<std::uint8_t> patchIds_;
  Image<std::uint8_t> colourIds_;
};

}  // namespace chromocap::dbbuild
