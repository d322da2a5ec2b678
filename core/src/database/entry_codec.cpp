#include "database/entry_codec.h"

#include "database/byte_io.h"

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <string>

namespace chromocap::detail {

namespace fmt = dbformat;

namespace {

// Rounds value * scale to an integer in [lo, hi]; false if it is not finite or out of range.
bool quantise(float value, float scale, long lo, long hi, long& out) {
  const float scaled = value * scale;
  if (!std::isfinite(scaled)) return false;
  const float rounded = std::nearbyint(scaled);
  if (rounded < static_cast<float>(lo) || rounded > static_cast<float>(hi)) return false;
  out = static_cast<long>(rounded);
  return true;
}

Status outOfRange(const std::string& field, float value) {
  return Status::error(field + " = " + std::to_string(value) + " does not fit the database's fixed point");
}

Eigen::Quaternionf rotationOf(const HandPose& pose) {
  const Vec3f r = pose.segment<3>(dof::kRx);
  const float angle = r.norm();
  if (!(angle > 0.f)) return Eigen::Quaternionf::Identity();
  return Eigen::Quaternionf(Eigen::AngleAxisf(angle, r / angle));
}

}  // namespace

Status encodePose(const HandPose& pose, const EntryGeometry& g, std::byte* out) {
  std::array<long, 20> angles{};
  for (int k = 0; k < 20; ++k) {
    const float a = pose[dof::kFirstFinger + k];
    if (!quantise(a, 1.f / fmt::pose::kAngleUnit, -32767, 32767, angles[static_cast<std::size_t>(k)]))
      return outOfRange("finger angle q[" + std::to_string(dof::kFirstFinger + k) + "]", a);
  }
  for (int k = dof::kRx; k <= dof::kRz; ++k)
    if (!std::isfinite(pose[k])) return outOfRange("rotation q[" + std::to_string(k) + "]", pose[k]);
  long wx = 0, wy = 0, crop = 0, depth = 0;
  if (!quantise(g.wristTiny.x(), fmt::pose::kTinyPositionScale, -32767, 32767, wx))
    return outOfRange("wristTiny.x", g.wristTiny.x());
  if (!quantise(g.wristTiny.y(), fmt::pose::kTinyPositionScale, -32767, 32767, wy))
    return outOfRange("wristTiny.y", g.wristTiny.y());
  if (!quantise(g.cropHalfSize, fmt::pose::kCropScale, 0, 65535, crop))
    return outOfRange("cropHalfSize", g.cropHalfSize);
  if (!quantise(g.wristDepthOffsetMm, fmt::pose::kDepthScale, -32767, 32767, depth))
    return outOfRange("wristDepthOffsetMm", g.wristDepthOffsetMm);

  for (std::size_t k = 0; k < 20; ++k)
    putS16(out + fmt::pose::kAngles + 2 * k, static_cast<std::int16_t>(angles[k]));
  Eigen::Quaternionf q = rotationOf(pose).normalized();
  if (q.w() < 0.f) q.coeffs() = -q.coeffs();  // q and -q are the same rotation
  const std::array<float, 4> wxyz = {q.w(), q.x(), q.y(), q.z()};
  for (std::size_t k = 0; k < 4; ++k)
    putS16(out + fmt::pose::kQuaternion + 2 * k,
           static_cast<std::int16_t>(std::nearbyint(wxyz[k] * fmt::pose::kQuaternionOne)));
  putS16(out + fmt::pose::kWristTiny, static_cast<std::int16_t>(wx));
  putS16(out + fmt::pose::kWristTiny + 2, static_cast<std::int16_t>(wy));
  putU16(out + fmt::pose::kCropHalfSize, static_cast<std::uint16_t>(crop));
  putS16(out + fmt::pose::kWristDepthOffset, static_cast<std::int16_t>(depth));
  return Status::ok();
}

HandPose decodePose(const std::byte* record) {
  HandPose pose = HandPose::Zero();
  for (int k = 0; k < 20; ++k)
    pose[dof::kFirstFinger + k] =
        static_cast<float>(getS16(record + fmt::pose::kAngles + 2 * static_cast<std::size_t>(k))) *
        fmt::pose::kAngleUnit;
  const auto component = [&](std::size_t k) {
    return static_cast<float>(getS16(record + fmt::pose::kQuaternion + 2 * k));
  };
  Eigen::Quaternionf q(component(0), component(1), component(2), component(3));
  if (!(q.squaredNorm() > 0.f)) q = Eigen::Quaternionf::Identity();  // corrupt: stay finite
  const Eigen::AngleAxisf aa(q.normalized());
  pose.segment<3>(dof::kRx) = aa.axis() * aa.angle();
  return pose;
}

EntryGeometry decodeGeometry(const std::byte* record) {
  EntryGeometry g;
  g.wristTiny = Vec2f(static_cast<float>(getS16(record + fmt::pose::kWristTiny)),
                      static_cast<float>(getS16(record + fmt::pose::kWristTiny + 2))) /
                fmt::pose::kTinyPositionScale;
  g.cropHalfSize = static_cast<float>(getU16(record + fmt::pose::kCropHalfSize)) / fmt::pose::kCropScale;
  g.wristDepthOffsetMm =
      static_cast<float>(getS16(record + fmt::pose::kWristDepthOffset)) / fmt::pose::kDepthScale;
  return g;
}

Status encodeCentroids(const PatchCentroids& c, std::byte* out) {
  std::array<long, 2 * kPatchCount> position{};
  for (std::size_t p = 0; p < kPatchCount; ++p) {
    if (c.pixelCount[p] == 0) {
      position[2 * p] = position[2 * p + 1] = fmt::centroid::kNotVisible;
      continue;
    }
    for (std::size_t axis = 0; axis < 2; ++axis) {
      const float v = c.position[p][static_cast<Eigen::Index>(axis)];
      if (!quantise(v, fmt::centroid::kScale, 0, kTinySize * 4, position[2 * p + axis]))
        return outOfRange("centroid of patch " + std::to_string(p + 1) + (axis ? ".y" : ".x"), v);
    }
  }
  for (std::size_t k = 0; k < position.size(); ++k)
    out[fmt::centroid::kPositions + k] = static_cast<std::byte>(position[k]);
  for (std::size_t p = 0; p < kPatchCount; ++p)
    out[fmt::centroid::kCounts + p] = static_cast<std::byte>(c.pixelCount[p] < 255 ? c.pixelCount[p] : 255);
  return Status::ok();
}

PatchCentroids decodeCentroids(const std::byte* record) {
  PatchCentroids c;
  for (std::size_t p = 0; p < kPatchCount; ++p) {
    const auto x = std::to_integer<std::uint8_t>(record[fmt::centroid::kPositions + 2 * p]);
    const auto y = std::to_integer<std::uint8_t>(record[fmt::centroid::kPositions + 2 * p + 1]);
    const auto n = std::to_integer<std::uint8_t>(record[fmt::centroid::kCounts + p]);
    if (x == fmt::centroid::kNotVisible || y == fmt::centroid::kNotVisible || n == 0) continue;
    c.position[p] = Vec2f(x, y) / fmt::centroid::kScale;
    c.pixelCount[p] = n;
  }
  return c;
}

}  // namespace chromocap::detail
