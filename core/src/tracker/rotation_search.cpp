#include "tracker/rotation_search.h"

#include "chromocap/pose_math.h"

#include <Eigen/Geometry>

#include <algorithm>

namespace chromocap::tracking {
namespace {

Mat3f rotationOf(const HandPose& q) { return poseRotation(q).toRotationMatrix(); }

Mat3f axisTurn(int axis, float angle) { return Eigen::AngleAxisf(angle, Vec3f::Unit(axis)).toRotationMatrix(); }

}  // namespace

RotationSearch::RotationSearch(const HandModel& model, const CameraIntrinsics& camera,
                               const Garment& garment, const RotationSearchConfig& config)
    : model_(model),
      config_(config),
      small_(camera.scaled(std::max(1, camera.width / config.downscale),
                           std::max(1, camera.height / config.downscale))),
      rasterizer_(small_.width, small_.height, static_cast<int>(model.mesh().vertices.size())),
      patchIds_(small_.width, small_.height) {
  model_.pose(HandModel::neutralPose(), base_);  // sizes both posed meshes once
  moved_ = base_;
  for (int p = 0; p < kPatchCount; ++p)
    patchColour_[static_cast<std::size_t>(p + 1)] = garment.patchColour[static_cast<std::size_t>(p)];
}

HandPose RotationSearch::turned(const HandPose& q, const Mat3f& turn) const {
  HandPose out = q;
  setPoseRotation(out, (Eigen::Quaternionf(turn) * poseRotation(q)).normalized());
  const Vec3f t = q.segment<3>(dof::kTx);
  out.segment<3>(dof::kTx) = centre_ + turn * (t - centre_);
  return out;
}

int RotationSearch::cost(const Mat3f& turn, ConstIdImageView observed) {
  for (std::size_t i = 0; i < base_.vertices.size(); ++i)
    moved_.vertices[i] = centre_ + turn * (base_.vertices[i] - centre_);
  RenderTargets targets;
  targets.patchIds = patchIds_.view();
  RenderOptions options;
  options.viewport = view_;
  options.cullBackFaces = true;  // exact for the glove's closed segments (pose_render.h)
  if (rasterizer_.render(model_.mesh(), moved_, small_, targets, options) != RenderStatus::kOk)
    return view_.width() * view_.height();
  // Pixel (x, y) of the small map covers frame pixels d x .. d x + d - 1: its observed colour
  // is the one at the middle of that block.
  const int d = config_.downscale, half = d / 2;
  int mismatches = 0;
  for (int y = view_.y0; y < view_.y1; ++y) {
    const std::uint8_t* rendered = patchIds_.view().row(y);
    const std::uint8_t* seen = observed.row(std::min(d * y + half, observed.height - 1));
    for (int x = view_.x0; x < view_.x1; ++x)
      mismatches += patchColour_[rendered[x]] != seen[std::min(d * x + half, observed.width - 1)];
  }
  return mismatches;
}

const HandPose& RotationSearch::search(const HandPose& prior, const std::optional<HandPose>& previous,
                                       ConstIdImageView observedColours, const ImageRegion& region) {
  best_ = prior;
  bestCandidate_ = 0;
  const int d = config_.downscale;
  view_ = ImageRegion{region.x0 / d, region.y0 / d, (region.x1 + d - 1) / d, (region.y1 + d - 1) / d}
              .clippedTo(small_.width, small_.height);
  if (view_.empty()) return best_;
  model_.pose(prior, base_);
  centre_ = Vec3f::Zero();
  for (const Vec3f& v : base_.vertices) centre_ += v;
  centre_ /= static_cast<float>(base_.vertices.size());

  Mat3f bestTurn = Mat3f::Identity();
  priorCost_ = bestCost_ = cost(bestTurn, observedColours);
  int candidate = 1;
  if (previous) {  // §4.3.1: the rotation the hand had a frame ago
    const Mat3f turn = rotationOf(*previous) * rotationOf(prior).transpose();
    const int c = cost(turn, observedColours);
    if (c < bestCost_) bestCost_ = c, bestTurn = turn, bestCandidate_ = candidate;
  }
  ++candidate;
  float step = config_.stepDeg * 3.14159265f / 180.0f;
  for (int level = 0; level < config_.levels; ++level, step *= 0.5f) {
    const Mat3f centreTurn = bestTurn;  // this round's steps are about the best so far
    for (int axis = 0; axis < 3; ++axis)
      for (const float sign : {1.0f, -1.0f}) {
        const Mat3f turn = axisTurn(axis, sign * step) * centreTurn;
        const int c = cost(turn, observedColours);
        if (c < bestCost_) bestCost_ = c, bestTurn = turn, bestCandidate_ = candidate;
        ++candidate;
      }
  }
  if (bestCandidate_ != 0) best_ = turned(prior, bestTurn);
  return best_;
}

}  // namespace chromocap::tracking
