#include "tracker/place_in_camera.h"

#include "chromocap/pose_math.h"
#include "chromocap/tiny_normalise.h"

#include <Eigen/Geometry>

#include <algorithm>

namespace chromocap::tracking {

Eigen::Quaternionf cropRayRotation(const Crop& crop, const CameraIntrinsics& camera) {
  const Vec3d centreRay = camera.unproject(Vec2d(crop.centreX, crop.centreY));
  return Eigen::Quaternionf::FromTwoVectors(Vec3f::UnitZ(), centreRay.cast<float>());
}

HandPose placeInCamera(const BlendedEstimate& blended, const Crop& crop,
                       const CameraIntrinsics& camera, float referenceDepthMm,
                       float handScale) {
  const EntryGeometry& g = blended.geometry;
  HandPose q = blended.pose;
  const float centreDepth = referenceDepthMm * g.cropHalfSize / std::max(crop.halfSize, 1.0f);
  const float wristDepth = handScale * (centreDepth + g.wristDepthOffsetMm);
  const Vec2f wristPixel = tinyToImage(crop, g.wristTiny);
  const Vec3d wristRay = camera.unproject(wristPixel.cast<double>());
  const Vec3d wrist = wristRay * (wristDepth / wristRay.z());
  const Eigen::Quaternionf toRay = cropRayRotation(crop, camera);
  setPoseRotation(q, (toRay * poseRotation(q)).normalized());
  q[dof::kTx] = static_cast<float>(wrist.x());
  q[dof::kTy] = static_cast<float>(wrist.y());
  q[dof::kTz] = static_cast<float>(wrist.z());
  return q;
}

}  // namespace chromocap::tracking
