#include "chromocap/platform/output/can_messages.h"

#include "chromocap/platform/output/fixed_point.h"

#include <cassert>

namespace chromocap::platform::can {
namespace {

std::uint64_t asUnsigned(std::int64_t v, int bits) {
  return static_cast<std::uint64_t>(v) & ((bits == 64) ? ~0ull : ((1ull << bits) - 1));
}

void putI16(std::span<std::uint8_t> d, int byte, std::int16_t v) {
  putBits(d, byte * 8, 16, asUnsigned(v, 16));
}

Frame makeFrame(std::uint32_t id, std::uint8_t length, bool fd) {
  Frame f;
  f.id = id;
  f.length = length;
  f.fd = fd;
  return f;
}

// Status bytes 0..3 (shared by classic Status and FdPose) and the Frame u32 at byte 4.
void putStatus(std::span<std::uint8_t> d, const TrackedPose& p, const Counters& c) {
  putBits(d, 0, 1, p.found ? 1 : 0);
  putBits(d, 1, 1, p.hand == HandSide::kRight ? 1 : 0);
  const auto conf = p.found ? fixed::quantise(p.confidence, kConfidenceLsb, 0, 250) : 0;
  putBits(d, 8, 8, static_cast<std::uint64_t>(conf));
  putBits(d, 16, 8, c.alive);
  putBits(d, 24, 8, c.dropped);
  putBits(d, 32, 32, p.frame & 0xFFFFFFFFull);
}

}  // namespace

void putBits(std::span<std::uint8_t> data, int start, int length, std::uint64_t value) {
  assert(start >= 0 && length > 0 && length <= 64);
  assert(static_cast<std::size_t>(start + length) <= data.size() * 8);
  for (int i = 0; i < length; ++i) {
    const int bit = start + i;
    const auto mask = static_cast<std::uint8_t>(1u << (bit % 8));
    if ((value >> i) & 1u) {
      data[static_cast<std::size_t>(bit / 8)] |= mask;
    } else {
      data[static_cast<std::size_t>(bit / 8)] &= static_cast<std::uint8_t>(~mask);
    }
  }
}

std::uint64_t getBits(std::span<const std::uint8_t> data, int start, int length) {
  assert(start >= 0 && length > 0 && length <= 64);
  assert(static_cast<std::size_t>(start + length) <= data.size() * 8);
  std::uint64_t v = 0;
  for (int i = 0; i < length; ++i) {
    const int bit = start + i;
    v |= static_cast<std::uint64_t>((data[static_cast<std::size_t>(bit / 8)] >> (bit % 8)) & 1u)
         << i;
  }
  return v;
}

void packClassic(const TrackedPose& pose, const Counters& c, std::uint32_t baseId,
                 std::span<Frame, kClassicFramesPerPose> out) {
  const std::uint32_t base = handBaseId(baseId, pose.hand);
  // A lost glove sends zeros: pack from a neutral pose, keeping frame and time.
  const HandPose q = pose.found ? pose.pose : HandPose::Zero();
  out[0] = makeFrame(base + kStatus, 8, false);
  putStatus(out[0].data, pose, c);
  out[1] = makeFrame(base + kPosition, 8, false);
  out[2] = makeFrame(base + kRotation, 8, false);
  for (int i = 0; i < 3; ++i) {
    putI16(out[1].data, 2 * i, fixed::lengthToQ(q[i]));
    putI16(out[2].data, 2 * i, fixed::angleToQ(q[3 + i]));
  }
  putBits(out[1].data, 48, 8, c.alive);
  putBits(out[2].data, 48, 8, c.alive);
  for (int f = 0; f < kFingerCount; ++f) {
    Frame& fr = out[static_cast<std::size_t>(3 + f)];
    fr = makeFrame(base + kFirstFinger + static_cast<std::uint32_t>(f), 8, false);
    for (int j = 0; j < 4; ++j) {
      const auto v = fixed::quantise(q[dof::finger(f, j)], kClassicFingerLsbRad, -8192, 8191);
      putBits(fr.data, 14 * j, 14, asUnsigned(v, 14));
    }
    putBits(fr.data, 56, 8, c.alive);
  }
}

void packFd(const TrackedPose& pose, const Counters& c, std::uint32_t baseId,
            std::span<Frame, kFdFramesPerPose> out) {
  const std::uint32_t base = handBaseId(baseId, pose.hand);
  const HandPose q = pose.found ? pose.pose : HandPose::Zero();
  Frame& a = out[0];
  a = makeFrame(base + kFdPose, 64, true);
  putStatus(a.data, pose, c);
  putBits(a.data, 64, 32, (pose.timestampNs / 1000000ull) & 0xFFFFFFFFull);
  for (int i = 0; i < 3; ++i) {
    putI16(a.data, 12 + 2 * i, fixed::lengthToQ(q[i]));
    putI16(a.data, 18 + 2 * i, fixed::angleToQ(q[3 + i]));
  }
  for (int k = 0; k < 4 * kFingerCount; ++k) {
    putI16(a.data, 24 + 2 * k, fixed::angleToQ(q[dof::kFirstFinger + k]));
  }
  Frame& b = out[1];
  b = makeFrame(base + kFdJoints, 48, true);
  putBits(b.data, 0, 8, c.alive);
  for (std::size_t i = 0; i < kFdJointIds.size(); ++i) {
    const Vec3f& jp = pose.joints3[static_cast<std::size_t>(kFdJointIds[i])];
    for (int k = 0; k < 3; ++k) {
      const float v = pose.found ? jp[k] : 0.0f;
      putI16(b.data, 2 + 6 * static_cast<int>(i) + 2 * k, fixed::lengthToQ(v));
    }
  }
}

}  // namespace chromocap::platform::can
