#include "two_hand_sequence.h"

#include "pose_library.h"

#include "chromocap/hand_model.h"
#include "chromocap/pose_math.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace chromocap::poses {
namespace {

constexpr float kDeg = std::numbers::pi_v<float> / 180.0f;
constexpr double kTau = 2.0 * std::numbers::pi;
const Vec3f kHandCentre(0.0f, 95.0f, 0.0f);  // hand frame: near the knuckles (sequence_keys.h)

HandPose shape(const char* name) {
  const NamedPose* p = findPose(name);
  return p ? p->pose : HandPose::Zero();
}

float smooth(double x) {  // 0..1 -> 0..1, zero slope at both ends
  const double t = std::clamp(x, 0.0, 1.0);
  return static_cast<float>(t * t * (3.0 - 2.0 * t));
}

// Finger angles between two shapes, the global DOFs from centre and rotation.
HandPose place(const HandPose& a, const HandPose& b, float mix, const Vec3f& centre,
               const Eigen::Quaternionf& rotation) {
  HandPose q = (1.0f - mix) * a + mix * b;
  setPoseRotation(q, rotation);
  q.segment<3>(dof::kTx) = centre - rotation * kHandCentre;
  return q;
}

}  // namespace

const std::vector<std::string>& TwoHandSequence::names() {
  static const std::vector<std::string> n{"apart", "crossing", "touching", "yoke", "trackball"};
  return n;
}

Result<TwoHandSequence> TwoHandSequence::make(std::string_view name, int frameCount,
                                              std::uint64_t seed, float fps) {
  if (frameCount < 1) return Status::error("two-hand sequence: frame count must be at least 1");
  if (!(fps > 0.0f)) return Status::error("two-hand sequence: fps must be positive");
  const auto& all = names();
  const auto it = std::find(all.begin(), all.end(), name);
  if (it == all.end()) {
    std::string list;
    for (const auto& n : all) list += (list.empty() ? "" : ", ") + n;
    return Status::error("unknown two-hand sequence '" + std::string(name) + "' (one of " + list + ")");
  }
  TwoHandSequence s;
  s.name_ = std::string(name);
  s.kind_ = static_cast<Kind>(it - all.begin());
  s.frameCount_ = frameCount;
  s.fps_ = fps;
  if (s.kind_ == Kind::kApart) {
    for (int h = 0; h < 2; ++h) {
      Workspace w;
      w.centre = Vec3f(h == 0 ? 170.0f : -170.0f, 0.0f, 700.0f);
      w.size = Vec3f(200.0f, 400.0f, 250.0f);
      Result<Sequence> one = Sequence::make("medley", frameCount, seed * 2 + static_cast<std::uint64_t>(h), fps, w);
      if (!one) return one.status();
      s.apart_[h].emplace(std::move(one.value()));
    }
    return s;
  }
  const char* a = "relaxed";
  const char* b = "open";
  if (s.kind_ == Kind::kYoke) a = b = "grasp-cylinder";
  if (s.kind_ == Kind::kTrackball) a = "open", b = "pinch";
  if (s.kind_ == Kind::kTouching) a = "open", b = "spread";
  for (int h = 0; h < 2; ++h) s.shapeA_[h] = shape(a), s.shapeB_[h] = shape(b);
  return s;
}

HandPair TwoHandSequence::at(double t) const {
  const double duration = frameCount_ / static_cast<double>(fps_);
  t = std::clamp(t, 0.0, duration);
  if (kind_ == Kind::kApart) return {apart_[0]->at(t), apart_[1]->at(t)};
  return choreographed(duration > 0 ? t / duration : 0.0);
}

HandPair TwoHandSequence::choreographed(double phase) const {
  const Eigen::Quaternionf palm = poseRotation(HandModel::neutralPose());
  const auto about = [](float deg, const Vec3f& axis) { return Eigen::Quaternionf(Eigen::AngleAxisf(deg * kDeg, axis)); };
  HandPair out;
  for (int h = 0; h < 2; ++h) {
    const float side = h == 0 ? 1.0f : -1.0f;  // left hand at image right (+x)
    Vec3f centre(side * 170.0f, 0.0f, 700.0f);
    Eigen::Quaternionf r = palm;
    float mix = 0.0f;
    switch (kind_) {
      case Kind::kCrossing: {
        // Two swaps: x goes side -> -side -> side along a cosine; the left hand is nearer.
        const float x = static_cast<float>(std::cos(kTau * phase));
        centre = Vec3f(side * 190.0f * x, side * 25.0f * (1.0f - x * x), h == 0 ? 640.0f : 760.0f);
        r = about(side * 10.0f * x, Vec3f::UnitZ()) * palm;
        mix = smooth(0.5 - 0.5 * std::cos(2.0 * kTau * phase));
        break;
      }
      case Kind::kTouching: {
        // Apart -> touching (thumb and index tips meet) for the middle third -> apart.
        const float close = smooth(3.0 * phase) * (1.0f - smooth(3.0 * phase - 2.0));
        centre = Vec3f(side * (200.0f - 130.0f * close), 0.0f, 700.0f);
        r = about(side * -15.0f * close, Vec3f::UnitZ()) * palm;
        mix = 1.0f - close;
        break;
      }
      case Kind::kYoke: {
        // §7.1.4: the grips at +-90 degrees on a wheel of 170 mm radius, turned about the
        // optical axis; each hand rolls with it.
        const float turn = 35.0f * static_cast<float>(std::sin(kTau * phase));
        const Eigen::Quaternionf wheel = about(turn, Vec3f::UnitZ());
        centre = Vec3f(0.0f, 0.0f, 700.0f) + wheel * Vec3f(side * 170.0f, 0.0f, 0.0f);
        r = wheel * about(side * 20.0f, Vec3f::UnitY()) * palm;
        break;
      }
      case Kind::kTrackball: {
        // §7.1.5: pinch (first and last tenth open), then rotate both hands about a vertical
        // axis through the middle and vary their distance (scale).
        mix = smooth(10.0 * phase) * (1.0f - smooth(10.0 * phase - 9.0));
        const float spin = 30.0f * static_cast<float>(std::sin(kTau * phase));
        const float radius = 170.0f + 50.0f * static_cast<float>(std::sin(2.0 * kTau * phase));
        const Eigen::Quaternionf axis = about(spin, Vec3f::UnitY());
        centre = Vec3f(0.0f, 0.0f, 720.0f) + axis * Vec3f(side * radius, 0.0f, 0.0f);
        r = axis * palm;
        break;
      }
      case Kind::kApart:
        break;
    }
    out[static_cast<std::size_t>(h)] = place(shapeA_[h], shapeB_[h], mix, centre, r);
  }
  return out;
}

}  // namespace chromocap::poses
