// One camera view of the body tracker (body_tracker.h): its classifier, white balance,
// lookup and buffers, and the per-view stages.
#pragma once

#include "body/body_ik.h"
#include "chromocap/body_model.h"
#include "chromocap/body_rig.h"
#include "chromocap/colour_classifier.h"
#include "chromocap/database.h"
#include "chromocap/garment.h"
#include "chromocap/hamming_lookup.h"
#include "chromocap/image.h"
#include "chromocap/lookup.h"
#include "chromocap/mean_shift_crop.h"
#include "chromocap/rasterizer.h"
#include "chromocap/tiny_image.h"
#include "chromocap/white_balance_tracker.h"

#include <array>
#include <memory>
#include <optional>

namespace chromocap::body {

struct ViewSettings {
  bool whiteBalance = true;
  float regionMargin = 0.3f;
  int minPatchPixels = 12;
};

class BodyView {
 public:
  BodyView(int index, const BodyModel& model, const Garment& garment, const ColourModel& colours,
           WhiteBalanceTracker whiteBalance, std::unique_ptr<HammingLookup> lookup,
           const DatabaseView& database, const StereoRig& rig, const ViewSettings& settings,
           Rasterizer& rasterizer, PosedMesh& posed);

  // The region and its classification (first), then the crop and lookup of those ids: the
  // view's estimate in the stage frame, or nothing when the shirt is not found.
  void classify(const RgbImageView& frame);
  std::optional<BodyPose> estimate();
  // Renders `q` (stage frame) in the region and appends this view's constraints. The render is
  // skipped when finish() already rendered q over this region (the next frame's first
  // hypothesis starts from the last final pose): the rasterizer's viewport renders are exact,
  // so the maps inside the region are the same bits either way.
  int addConstraints(const BodyPose& q, BodyConstraint* out, int capacity);
  // Renders the final pose over the old and the next region together, updates the white
  // balance (old region) and sets the next frame's region.
  void finish(const RgbImageView& frame, const BodyPose& q);
  void reset() { tracking_ = false; expectedPixels_ = 0; rendered_.reset(); }

  const Crop& crop() const { return crop_; }
  const ImageRegion& region() const { return region_; }
  const Mat3f& whiteBalance() const { return whiteBalance_.whiteBalance(); }

 private:
  // Poses the model in this view's camera (posed_), then renders it into patches_ /
  // triangles_ over `viewport`.
  void pose(const BodyPose& stagePose);
  void render(const ImageRegion& viewport);

  int index_;
  const BodyModel& model_;
  CameraIntrinsics camera_;
  Eigen::Isometry3f stageToCamera_;
  Eigen::Isometry3f cameraToStage_;
  ViewSettings settings_;
  ColourClassifier classifier_;
  WhiteBalanceTracker whiteBalance_;
  WhiteBalanceQ12 fixedW_{};
  std::unique_ptr<HammingLookup> lookup_;
  DatabaseView database_;
  Rasterizer& rasterizer_;
  PosedMesh& posed_;  // this view's own
  std::array<std::array<std::uint8_t, 2>, kColourCount + 1> patchesOfColour_{};
  Image<std::uint8_t> ids_, patches_;
  Image<std::int32_t> triangles_;
  TinyImage tiny_;
  std::array<Neighbour, kBlendNeighbours> neighbours_{};
  ImageRegion region_{};
  Crop crop_{};
  bool tracking_ = false;
  int expectedPixels_ = 0;
  std::optional<BodyPose> rendered_;  // the pose the maps hold over renderedRegion_
  ImageRegion renderedRegion_{};
};

}  // namespace chromocap::body
