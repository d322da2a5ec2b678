// Renders one database entry (§4.1): the posed garment (the glove on the hand model, or the
// shirt on the body model of ch. 6) at the reference position, its id map normalised to a tiny
// image by the same code path that normalises camera queries, and the per-patch centroids and
// image geometry the tracker needs. The hand's and the body's databases share this recipe; only
// the model differs (the body's pose rides in the hand's 26-float record, body_model.h).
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

// Places the model so that the mean of its posed vertices lies on the optical axis at
// `referenceDepthMm` (the convention Tracker::placeInCamera() inverts). Returns the pose with
// its translation set. Model: HandModel or BodyModel.
template <class Model>
HandPose placeAtReference(const Model& model, const HandPose& q, float referenceDepthMm,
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

// The model-independent half of an entry: rasterises a posed mesh and makes the tiny image,
// the centroids and the geometry. One per thread: owns its rasterizer and buffers.
class EntryImager {
 public:
  EntryImager(const Garment& garment, const CameraIntrinsics& camera, int vertexCount,
              float referenceDepthMm, const MeanShiftParams& crop);

  // `posed` is the model at entry.pose (placed at the reference; its translation is the root,
  // the wrist or the pelvis). Fills entry.tiny, .centroids and .geometry; fails when the
  // rasterizer does or the garment is too small to crop.
  Status image(const Mesh& mesh, const PosedMesh& posed, DatabaseEntry& entry);

  const Image<std::uint8_t>& patchIds() const { return patchIds_; }
  const Image<std::uint8_t>& colourIds() const { return colourIds_; }

 private:
  CameraIntrinsics camera_;
  float referenceDepth_;
  MeanShiftParams cropParams_;
  std::array<std::uint8_t, kPatchCount + 1> patchToColour_{};
  Rasterizer rasterizer_;
  Image<std::uint8_t> patchIds_;
  Image<std::uint8_t> colourIds_;
};

// One renderer per thread. Model: HandModel (EntryRenderer) or BodyModel (BodyEntryRenderer);
// the model must outlive the renderer.
template <class Model>
class ModelEntryRenderer {
 public:
  ModelEntryRenderer(const Model& model, const Garment& garment, const CameraIntrinsics& camera,
                     float referenceDepthMm, const MeanShiftParams& crop = {})
      : model_(model),
        referenceDepth_(referenceDepthMm),
        imager_(garment, camera, static_cast<int>(model.mesh().vertices.size()), referenceDepthMm, crop) {}

  // q: articulation + orientation (translation ignored). Fails when the garment is not visible
  // enough to crop (never for sane orientations at the reference depth).
  Result<DatabaseEntry> render(const HandPose& q) {
    DatabaseEntry entry;
    entry.pose = placeAtReference(model_, q, referenceDepth_, posed_);
    model_.pose(entry.pose, posed_);
    if (Status s = imager_.image(model_.mesh(), posed_, entry); !s) return s;
    return entry;
  }

  const Image<std::uint8_t>& patchIds() const { return imager_.patchIds(); }
  const Image<std::uint8_t>& colourIds() const { return imager_.colourIds(); }

 private:
  const Model& model_;
  float referenceDepth_;
  EntryImager imager_;
  PosedMesh posed_;
};

using EntryRenderer = ModelEntryRenderer<HandModel>;

}  // namespace chromocap::dbbuild
