// Rendered test scenes shared by the IK, rotation-search and hypothesis tests: a random pose,
// a wrong prior made by turning a pose, and the classified colours of a frame showing a pose.
#pragma once

#include "chromocap/garment.h"
#include "chromocap/hand_model.h"
#include "chromocap/pose_math.h"
#include "chromocap/rasterizer.h"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

namespace chromocap::testing {

// A random hand pose 450 mm in front of the camera, its wrist within 20 mm of the optical axis
// in x and y, each finger angle at a uniform share in [low, low + span] of its range, turned by
// up to 40 degrees about a random axis (uniform draws, in that order).
inline HandPose randomHandPose(const HandModel& model, std::mt19937& rng, float low, float span) {
  constexpr float kDegree = std::numbers::pi_v<float> / 180.0f;
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  HandPose q = HandModel::neutralPose();
  q[dof::kTx] = -20.0f + 40.0f * u(rng);
  q[dof::kTy] = -20.0f + 40.0f * u(rng);
  q[dof::kTz] = 450.0f;
  for (int i = dof::kFirstFinger; i < kDofCount; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const float a = low + span * u(rng);
    q[i] = (1.0f - a) * model.lowerLimits()[k] + a * model.upperLimits()[k];
  }
  const Vec3f axis = Vec3f(u(rng) - 0.5f, u(rng) - 0.5f, u(rng) - 0.5f).normalized();
  setPoseRotation(q, Eigen::Quaternionf(Eigen::AngleAxisf(40.0f * kDegree * u(rng), axis)) * poseRotation(q));
  return model.clampToLimits(q);
}

// q turned by `deg` about a random axis through its posed mesh's centroid: the crop places the
// hand where it is seen, so what a wrong prior gets wrong is the turn about what is seen, not
// the wrist's place. Draws three normal samples from `rng`.
inline HandPose turnedAboutCentroid(const HandModel& model, const HandPose& q, float deg, std::mt19937& rng) {
  constexpr float kDegree = std::numbers::pi_v<float> / 180.0f;
  std::normal_distribution<float> n(0.0f, 1.0f);
  PosedMesh posed;
  model.pose(q, posed);
  Vec3f c = Vec3f::Zero();
  for (const Vec3f& v : posed.vertices) c += v;
  c /= static_cast<float>(posed.vertices.size());
  const Eigen::Quaternionf turn(Eigen::AngleAxisf(deg * kDegree, Vec3f(n(rng), n(rng), n(rng)).normalized()));
  HandPose p = q;
  setPoseRotation(p, turn * poseRotation(q));
  p.segment<3>(dof::kTx) = c + turn * (q.segment<3>(dof::kTx) - c);
  return p;
}

// The classified colours of a frame showing `q`: its rendering, patch ids mapped to the
// garment's colours, background elsewhere. `colours` has the camera's size.
inline void renderColours(const HandModel& model, const CameraIntrinsics& camera, const Garment& garment,
                          const HandPose& q, Image<std::uint8_t>& colours) {
  PosedMesh posed;
  model.pose(q, posed);
  Rasterizer r(camera.width, camera.height);
  ASSERT_EQ(r.render(model.mesh(), posed, camera, {colours.view(), {}, {}}), RenderStatus::kOk);
  for (int y = 0; y < camera.height; ++y)
    for (int x = 0; x < camera.width; ++x) {
      std::uint8_t& id = colours.at(x, y);
      if (id != kBackground) id = garment.patchColour[static_cast<std::size_t>(id - 1)];
    }
}

}  // namespace chromocap::testing
