#include "tracker/rotation_search.h"

#include "chromocap/pose_math.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace chromocap::tracking {
namespace {

constexpr float kPi = 3.14159265f;
// A neighbour's rotation this close to an earlier candidate's renders nearly the same pixels.
constexpr float kDuplicateTurnRad = 2.0f * kPi / 180.0f;
// A rotation patch counts as visible (searchBelowPatches) with this many full-resolution
// pixels: CorrespondenceConfig's default halfWeightPixels, where its centroid constraint gets
// half its weight.
constexpr int kVisiblePatchPixels = 40;

Mat3f rotationOf(const HandPose& q) { return poseRotation(q).toRotationMatrix(); }

Mat3f axisTurn(int axis, float angle) { return Eigen::AngleAxisf(angle, Vec3f::Unit(axis)).toRotationMatrix(); }

float turnAngle(const Mat3f& a, const Mat3f& b) { return Eigen::AngleAxisf(a * b.transpose()).angle(); }

}  // namespace

std::array<bool, kPatchCount + 1> rotationPatches(const Mesh& mesh) {
  std::array<int, kPatchCount + 1> vertices{}, onPalm{};
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const std::uint8_t p = mesh.trianglePatch[t];
    for (const std::uint32_t v : mesh.triangles[t]) {
      ++vertices[p];
      onPalm[p] += mesh.vertexBone[v] == kPalmBone;
    }
  }
  std::array<bool, kPatchCount + 1> out{};
  for (int p = 1; p <= kPatchCount; ++p) {
    const auto i = static_cast<std::size_t>(p);
    out[i] = vertices[i] > 0 && onPalm[i] == vertices[i];
  }
  return out;
}

namespace {

// The triangles of the patches marked in `keep`, over their own vertices only; `index` gets
// each kept vertex's index in `mesh`.
Mesh subMesh(const Mesh& mesh, const std::array<bool, kPatchCount + 1>& keep, std::vector<std::uint32_t>& index) {
  Mesh out;
  std::vector<std::int64_t> to(mesh.vertices.size(), -1);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (!keep[mesh.trianglePatch[t]]) continue;
    std::array<std::uint32_t, 3> tri{};
    for (std::size_t k = 0; k < 3; ++k) {
      const std::uint32_t v = mesh.triangles[t][k];
      if (to[v] < 0) {
        to[v] = static_cast<std::int64_t>(out.vertices.size());
        index.push_back(v);
        out.vertices.push_back(mesh.vertices[v]);
        out.normals.push_back(mesh.normals[v]);
        out.vertexBone.push_back(mesh.vertexBone[v]);
      }
      tri[k] = static_cast<std::uint32_t>(to[v]);
    }
    out.triangles.push_back(tri);
    out.trianglePatch.push_back(mesh.trianglePatch[t]);
  }
  return out;
}

}  // namespace

RotationSearch::RotationSearch(const HandModel& model, const CameraIntrinsics& camera,
                               const Garment& garment, const RotationSearchConfig& config)
    : model_(model),
      config_(config),
      small_(camera.scaled(std::max(1, camera.width / config.downscale),
                           std::max(1, camera.height / config.downscale))),
      rasterizer_(small_.width, small_.height, static_cast<int>(model.mesh().vertices.size())),
      patchIds_(small_.width, small_.height),
      rotationPatch_(rotationPatches(model.mesh())) {
  model_.pose(HandModel::neutralPose(), base_);  // sizes both posed meshes once
  moved_ = base_;
  std::array<int, kColourCount + 1> wearers{}, rotationWearers{};
  for (int p = 0; p < kPatchCount; ++p) {
    const std::uint8_t c = garment.patchColour[static_cast<std::size_t>(p)];
    patchColour_[static_cast<std::size_t>(p + 1)] = c;
    ++wearers[c];
    rotationWearers[c] += rotationPatch_[static_cast<std::size_t>(p + 1)];
  }
  for (int c = 1; c <= kColourCount; ++c) {
    const auto i = static_cast<std::size_t>(c);
    fingerColour_[i] = wearers[i] > 0 && rotationWearers[i] == 0;
    palmColour_[i] = wearers[i] > 0 && rotationWearers[i] == wearers[i];
  }
  if (config_.score == RotationScore::kRotationPatches) {
    palmMesh_ = subMesh(model.mesh(), rotationPatch_, palmVertex_);
    palmBase_.vertices.resize(palmVertex_.size());
    palmMoved_.vertices.resize(palmVertex_.size());
    palmMoved_.normals.resize(palmVertex_.size());
  }
}

void RotationSearch::setNeighbours(const DatabaseView& database, std::span<const Neighbour> neighbours,
                                   const HandPose& blend, const HandPose& placed) {
  neighbourTurnCount_ = 0;
  if (config_.neighbourCandidates == 0) return;
  // placeInCamera turns the database's orientation R into C R (place_in_camera.h), so a
  // neighbour's R_i is seen in the camera as C R_i, a turn of C R_i (C R_b)^T from the prior.
  const Mat3f placedR = rotationOf(placed);
  const Mat3f c = placedR * rotationOf(blend).transpose();
  for (const Neighbour& n : neighbours) {
    if (neighbourTurnCount_ == config_.neighbourCandidates) break;
    const Mat3f turn = c * rotationOf(database.pose(n.index)) * placedR.transpose();
    bool duplicate = turnAngle(turn, Mat3f::Identity()) < kDuplicateTurnRad;
    for (int i = 0; i < neighbourTurnCount_ && !duplicate; ++i)
      duplicate = turnAngle(turn, neighbourTurns_[static_cast<std::size_t>(i)]) < kDuplicateTurnRad;
    if (!duplicate) neighbourTurns_[static_cast<std::size_t>(neighbourTurnCount_++)] = turn;
  }
}

HandPose RotationSearch::turned(const HandPose& q, const Mat3f& turn) const {
  HandPose out = q;
  setPoseRotation(out, (Eigen::Quaternionf(turn) * poseRotation(q)).normalized());
  const Vec3f t = q.segment<3>(dof::kTx);
  out.segment<3>(dof::kTx) = centre_ + turn * (t - centre_);
  return out;
}

bool RotationSearch::renderTurned(const Mesh& mesh, const PosedMesh& from, PosedMesh& moved, const Mat3f& turn) {
  for (std::size_t i = 0; i < from.vertices.size(); ++i)
    moved.vertices[i] = centre_ + turn * (from.vertices[i] - centre_);
  RenderTargets targets;
  targets.patchIds = patchIds_.view();
  RenderOptions options;
  options.viewport = view_;
  options.cullBackFaces = true;  // exact for the glove's closed segments (pose_render.h)
  return rasterizer_.render(mesh, moved, small_, targets, options) == RenderStatus::kOk;
}

int RotationSearch::cost(const Mat3f& turn, ConstIdImageView observed) {
  const bool palmOnly = config_.score == RotationScore::kRotationPatches;
  if (!(palmOnly ? renderTurned(palmMesh_, palmBase_, palmMoved_, turn) : renderTurned(model_.mesh(), base_, moved_, turn)))
    return view_.width() * view_.height();
  // Pixel (x, y) of the small map covers frame pixels d x .. d x + d - 1: its observed colour
  // is the one at the middle of that block.
  const int d = config_.downscale, half = d / 2;
  const RotationScore score = config_.score;
  int total = 0;
  for (int y = view_.y0; y < view_.y1; ++y) {
    const std::uint8_t* rendered = patchIds_.view().row(y);
    const std::uint8_t* seen = observed.row(std::min(d * y + half, observed.height - 1));
    for (int x = view_.x0; x < view_.x1; ++x) {
      const std::uint8_t r = rendered[x];
      const std::uint8_t c = seen[std::min(d * x + half, observed.width - 1)];
      const int differs = patchColour_[r] != c;
      if (score == RotationScore::kAllColours)
        total += differs;
      else if (r != kBackground)  // kRotationPatches: only rotation patches are rendered
        total += fingerColour_[c] ? 0 : 2 * differs - 1;
      else
        total += palmColour_[c];
    }
  }
  return total;
}

// Of the last render: the rotation patches with at least kVisiblePatchPixels (in frame pixels).
int RotationSearch::countVisibleRotationPatches() const {
  std::array<int, kPatchCount + 1> pixels{};
  for (int y = view_.y0; y < view_.y1; ++y) {
    const std::uint8_t* rendered = patchIds_.view().row(y);
    for (int x = view_.x0; x < view_.x1; ++x) ++pixels[rendered[x]];
  }
  const int d2 = config_.downscale * config_.downscale;
  int visible = 0;
  for (int p = 1; p <= kPatchCount; ++p) {
    const auto i = static_cast<std::size_t>(p);
    visible += rotationPatch_[i] && pixels[i] * d2 >= kVisiblePatchPixels;
  }
  return visible;
}

void RotationSearch::tryTurn(const Mat3f& turn, ConstIdImageView observed, int candidate, Mat3f& bestTurn) {
  const int c = cost(turn, observed);
  if (c < bestCost_) bestCost_ = c, bestTurn = turn, bestCandidate_ = candidate;
}

const HandPose& RotationSearch::search(const HandPose& prior, const std::optional<HandPose>& previous,
                                       ConstIdImageView observedColours, const ImageRegion& region) {
  best_ = prior;
  bestCandidate_ = 0;
  searched_ = false;
  visibleRotationPatches_ = 0;
  const int d = config_.downscale;
  view_ = ImageRegion{region.x0 / d, region.y0 / d, (region.x1 + d - 1) / d, (region.y1 + d - 1) / d}
              .clippedTo(small_.width, small_.height);
  if (view_.empty()) return best_;
  model_.pose(prior, base_);
  centre_ = Vec3f::Zero();
  for (const Vec3f& v : base_.vertices) centre_ += v;
  centre_ /= static_cast<float>(base_.vertices.size());
  for (std::size_t i = 0; i < palmVertex_.size(); ++i) palmBase_.vertices[i] = base_.vertices[palmVertex_[i]];

  Mat3f bestTurn = Mat3f::Identity();
  priorCost_ = bestCost_ = cost(bestTurn, observedColours);
  // What the IK will see of the palm: the whole prior rendered, fingers in front.
  if (config_.score == RotationScore::kRotationPatches) (void)renderTurned(model_.mesh(), base_, moved_, bestTurn);
  visibleRotationPatches_ = countVisibleRotationPatches();
  // The rule of searchBelowPatches: enough palm centroids for the IK to pin the rotation.
  if (config_.searchBelowPatches > 0 && visibleRotationPatches_ >= config_.searchBelowPatches) return best_;
  searched_ = true;
  int candidate = 1;
  if (previous)  // §4.3.1: the rotation the hand had a frame ago
    tryTurn(rotationOf(*previous) * rotationOf(prior).transpose(), observedColours, candidate, bestTurn);
  ++candidate;
  for (int i = 0; i < neighbourTurnCount_; ++i, ++candidate)
    tryTurn(neighbourTurns_[static_cast<std::size_t>(i)], observedColours, candidate, bestTurn);
  float step = config_.stepDeg * kPi / 180.0f;
  for (int level = 0; level < config_.levels && step > 0.0f; ++level, step *= 0.5f) {
    const Mat3f centreTurn = bestTurn;  // this round's steps are about the best so far
    for (int axis = 0; axis < 3; ++axis)
      for (const float sign : {1.0f, -1.0f}) tryTurn(axisTurn(axis, sign * step) * centreTurn, observedColours, candidate++, bestTurn);
  }
  if (bestCandidate_ != 0) best_ = turned(prior, bestTurn);
  return best_;
}

}  // namespace chromocap::tracking
