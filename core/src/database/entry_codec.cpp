#include "database/entry_codec.h"

#include "database/byte_io.h"

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <cstring>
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

// A byte's two pixels; ids above kColourCount become background so a corrupt file can never
// produce an id that indexes past a per-colour table.
struct NibblePair {
  std::uint8_t lo, hi;
};
constexpr std::array<NibblePair, 256> makeUnpackTable() {
  std::array<NibblePair, 256> t{};
  for (unsigned b = 0; b < 256; ++b) {
    const unsigned lo = b & 0xFu, hi = b >> 4;
    t[b] = {static_cast<std::uint8_t>(lo <= kColourCount ? lo : 0),
            static_cast<std::uint8_t>(hi <= kColourCount ? hi : 0)};
  }
  return t;
}
constexpr std::array<NibblePair, 256> kUnpack = makeUnpackTable();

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

Status encodeTiny(const TinyImage& tiny, std::byte* out) {
  for (int i = 0; i < kTinyPixels; ++i)
    if (tiny.ids[static_cast<std::size_t>(i)] > kColourCount)
      return Status::error("tiny image pixel " + std::to_string(i) + " has colour id " +
                           std::to_string(tiny.ids[static_cast<std::size_t>(i)]) + " (max " +
                           std::to_string(kColourCount) + ")");
  for (std::size_t k = 0; k < fmt::tiny::kRecordSize; ++k)
    out[k] = static_cast<std::byte>(tiny.ids[2 * k] | (tiny.ids[2 * k + 1] << 4));
  return Status::ok();
}

void decodeTiny(const std::byte* record, TinyImage& out) {
  for (std::size_t k = 0; k < fmt::tiny::kRecordSize; ++k) {
    const NibblePair pair = kUnpack[std::to_integer<std::size_t>(record[k])];
    out.ids[2 * k] = pair.lo;
    out.ids[2 * k + 1] = pair.hi;
  }
}

int firstInvalidTinyPixel(const std::byte* record) {
  // Eight bytes at a time: a nibble n is invalid iff n > 10, i.e. n + 5 carries into bit 4.
  // Each nibble gets its own byte lane, so the additions cannot carry across lanes.
  static_assert(kColourCount == 10 && fmt::tiny::kRecordSize % 8 == 0);
  constexpr std::uint64_t kLow = 0x0F0F0F0F0F0F0F0Full, kFive = 0x0505050505050505ull,
                          kCarry = 0x1010101010101010ull;
  bool any = false;
  for (std::size_t k = 0; k < fmt::tiny::kRecordSize && !any; k += 8) {
    std::uint64_t w;
    std::memcpy(&w, record + k, 8);  // byte order is irrelevant to "any lane invalid"
    any = ((((w & kLow) + kFive) | (((w >> 4) & kLow) + kFive)) & kCarry) != 0;
  }
  if (!any) return -1;
  for (std::size_t k = 0; k < fmt::tiny::kRecordSize; ++k) {
    const unsigned b = std::to_integer<unsigned>(record[k]);
    if ((b & 0xFu) > kColourCount) return static_cast<int>(2 * k);
    if ((b >> 4) > kColourCount) return static_cast<int>(2 * k + 1);
  }
  return -1;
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
