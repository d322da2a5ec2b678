#include "chromocap/platform/output/body_can.h"

#include "chromocap/platform/output/fixed_point.h"

namespace chromocap::platform::can {
namespace {

std::uint64_t asUnsigned(std::int64_t v, int bits) { return static_cast<std::uint64_t>(v) & ((1ull << bits) - 1); }

Frame classic(std::uint32_t id) {
  Frame f;
  f.id = id;
  f.length = 8;
  return f;
}

// Four int14 angles at bits 0, 14, 28, 42 and the alive counter at 56.
void putAngles(Frame& f, const float (&angles)[4], std::uint8_t alive) {
  for (int i = 0; i < 4; ++i)
    putBits(f.data, 14 * i, 14, asUnsigned(fixed::quantise(angles[i], kBodyAngleLsbRad, -8192, 8191), 14));
  putBits(f.data, 56, 8, alive);
}

}  // namespace

void packBody(const TrackedBody& body, const Counters& c, std::uint32_t baseId, std::span<Frame, kBodyFrameCount> out) {
  const std::uint32_t base = baseId + kBodyBlock;
  const BodyPose q = body.found ? body.pose : BodyPose::Zero();  // not found: neutral, never stale
  out[kBodyStatus] = classic(base + kBodyStatus);
  putBits(out[kBodyStatus].data, 0, 1, body.found ? 1 : 0);
  putBits(out[kBodyStatus].data, 16, 8, c.alive);
  putBits(out[kBodyStatus].data, 24, 8, c.dropped);
  putBits(out[kBodyStatus].data, 32, 32, body.frame & 0xFFFFFFFFull);
  out[kBodyPelvis] = classic(base + kBodyPelvis);
  for (int i = 0; i < 3; ++i)
    putBits(out[kBodyPelvis].data, 16 * i, 16, asUnsigned(fixed::quantise(q[i], kBodyLengthLsbMm, -32768, 32767), 16));
  putBits(out[kBodyPelvis].data, 48, 8, c.alive);
  using namespace body_dof;
  out[kBodyOrientation] = classic(base + kBodyOrientation);
  putAngles(out[kBodyOrientation], {q[3], q[4], q[5], q[kNeckTurn]}, c.alive);
  out[kBodyTorso] = classic(base + kBodyTorso);
  putAngles(out[kBodyTorso], {q[kSpineFlex], q[kSpineLateral], q[kSpineTwist], q[kNeckFlex]}, c.alive);
  for (int a = 0; a < 2; ++a) {
    Frame& f = out[static_cast<std::size_t>(kBodyFirstArm + a)];
    f = classic(base + kBodyFirstArm + static_cast<std::uint32_t>(a));
    putAngles(f, {q[arm(a, kShoulderFlex)], q[arm(a, kShoulderAbduction)], q[arm(a, kShoulderTwist)], q[arm(a, kElbow)]},
              c.alive);
  }
}

}  // namespace chromocap::platform::can
