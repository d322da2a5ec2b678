#include "sequence_keys.h"

#include "chromocap/camera.h"
#include "chromocap/hand_model.h"
#include "chromocap/pose_math.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace chromocap::poses::detail {
namespace {

constexpr float kDeg = std::numbers::pi_v<float> / 180.0f;

// Radius around handCentre() that holds every joint of a hand of kMaxHandLengthMm in any
// pose of the library (the middle fingertip is the farthest, L - 95 mm), plus the glove's
// finger radius.
float handRadius() { return kMaxHandLengthMm - handCentre().y() + 15.0f; }

// Clamps a centre so that a sphere of handRadius() around it lies inside the view frustum of
// the default camera shrunk by kViewMarginPx. Each frustum side is a plane through the camera
// centre, so this is a set of linear constraints: the admissible set is convex and B-spline
// combinations of admissible centres stay admissible.
Vec3f clampToView(Vec3f c) {
  const CameraIntrinsics cam;
  const float r = handRadius();
  const auto bound = [&](double pixelsToEdge, double f) {
    const float t = static_cast<float>((pixelsToEdge - kViewMarginPx) / f);
    return std::pair<float, float>(t, r * std::sqrt(1.0f + t * t));
  };
  const auto [tl, ol] = bound(cam.cx, cam.fx);
  const auto [tr, orr] = bound(cam.width - 1 - cam.cx, cam.fx);
  const auto [tt, ot] = bound(cam.cy, cam.fy);
  const auto [tb, ob] = bound(cam.height - 1 - cam.cy, cam.fy);
  // Below this depth not even a centred hand fits between the top and bottom edges.
  c.z() = std::max(c.z(), 1.0f + (ot + ob) / (tt + tb));
  const float z = c.z();
  c.x() = std::clamp(c.x(), -tl * z + ol, tr * z - orr);
  c.y() = std::clamp(c.y(), -tt * z + ot, tb * z - ob);
  return c;
}

Vec3f clampToWorkspace(Vec3f c, const Workspace& w) {
  const Vec3f lo = w.centre - 0.5f * w.size;
  const Vec3f hi = w.centre + 0.5f * w.size;
  return c.cwiseMax(lo).cwiseMin(hi);
}

float stepWithin(Random& random, float value, float step, float lo, float hi) {
  return std::clamp(value + random.uniform(-step, step), lo, hi);
}

}  // namespace

Vec3f handCentre() { return Vec3f(0.0f, 95.0f, 0.0f); }

void makeControls(const std::vector<HandPose>& shapes, const SequenceStyle& style,
                  const Workspace& workspace, Random& random, std::vector<HandPose>& controls) {
  controls.clear();
  controls.reserve(shapes.size());
  const Eigen::Quaternionf palmToCamera = poseRotation(HandModel::neutralPose());
  // Start near the workspace centre, facing per the style's yaw range.
  Vec3f centre = workspace.centre + Vec3f(random.uniform(-50, 50), random.uniform(-50, 50), 0);
  float yaw = random.uniform(style.yawMin, style.yawMax);
  float pitch = random.uniform(-0.5f, 0.5f) * style.pitchLimit;
  float roll = random.uniform(-0.5f, 0.5f) * (style.rollLimit < 0 ? 180.0f : style.rollLimit);
  float rollDirection = random.uniform() < 0.5 ? -1.0f : 1.0f;
  float yawDirection = 1.0f;
  for (const HandPose& shape : shapes) {
    centre += Vec3f(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1)) *
              style.positionStep;
    centre = clampToView(clampToWorkspace(centre, workspace));
    if (style.drift) {
      // Persistent direction: the hand turns from palm to back and on, not back and forth.
      if (random.uniform() < 0.1) yawDirection = -yawDirection;
      yaw += yawDirection * random.uniform(0.3f, 1.0f) * style.yawStep;
      if (yaw > style.yawMax || yaw < style.yawMin) {
        yaw = std::clamp(yaw, style.yawMin, style.yawMax);
        yawDirection = -yawDirection;
      }
    } else {
      yaw = stepWithin(random, yaw, style.yawStep, style.yawMin, style.yawMax);
    }
    pitch = stepWithin(random, pitch, style.pitchStep, -style.pitchLimit, style.pitchLimit);
    if (style.rollLimit < 0) {
      // Unbounded roll drifts one way (sometimes turning back), so a long sequence goes
      // through every roll angle.
      if (random.uniform() < 0.15) rollDirection = -rollDirection;
      roll += rollDirection * random.uniform(0.3f, 1.0f) * style.rollStep;
    } else {
      roll = stepWithin(random, roll, style.rollStep, -style.rollLimit, style.rollLimit);
    }
    const Eigen::Quaternionf r = Eigen::AngleAxisf(roll * kDeg, Vec3f::UnitZ()) *
                                 Eigen::AngleAxisf(pitch * kDeg, Vec3f::UnitX()) *
                                 Eigen::AngleAxisf(yaw * kDeg, Vec3f::UnitY()) * palmToCamera;
    HandPose q = shape;
    q.segment<3>(dof::kTx) = centre;
    setPoseRotation(q, r);
    controls.push_back(q);
  }
}

}  // namespace chromocap::poses::detail
