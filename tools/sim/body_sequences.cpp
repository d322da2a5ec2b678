#include "sim/body_sequences.h"

#include "chromocap/pose_math.h"
#include "sim/random.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace chromocap::sim {
namespace {

constexpr float kDeg = std::numbers::pi_v<float> / 180.0f;

// A stage pose: pelvis at (x, y, z) mm, turned by `yaw` degrees about the vertical (positive:
// toward the subject's left), upright, facing the cameras.
BodyPose standing(float x, float y, float z, float yawDeg) {
  BodyPose q = BodyPose::Zero();
  q.head<3>() = Vec3f(x, y, z);
  const Eigen::Quaternionf r = Eigen::Quaternionf(Eigen::AngleAxisf(std::numbers::pi_v<float>, Vec3f::UnitX())) *
                               Eigen::Quaternionf(Eigen::AngleAxisf(yawDeg * kDeg, Vec3f::UnitY()));
  setPoseRotation(q, r);
  return q;
}

struct ArmAngles {
  float flex = 0, abduction = 5, twist = 0, elbow = 10;  // degrees
};

void setArm(BodyPose& q, int a, const ArmAngles& arm) {
  q[body_dof::arm(a, body_dof::kShoulderFlex)] = arm.flex * kDeg;
  q[body_dof::arm(a, body_dof::kShoulderAbduction)] = arm.abduction * kDeg;
  q[body_dof::arm(a, body_dof::kShoulderTwist)] = arm.twist * kDeg;
  q[body_dof::arm(a, body_dof::kElbow)] = arm.elbow * kDeg;
}

BodyPose pose(const BodyPose& base, const ArmAngles& right, const ArmAngles& left,
              float spineFlex = 0, float spineTwist = 0, float lateral = 0, float neckTurn = 0) {
  BodyPose q = base;
  setArm(q, 0, right);
  setArm(q, 1, left);
  q[body_dof::kSpineFlex] = spineFlex * kDeg;
  q[body_dof::kSpineTwist] = spineTwist * kDeg;
  q[body_dof::kSpineLateral] = lateral * kDeg;
  q[body_dof::kNeckTurn] = neckTurn * kDeg;
  return q;
}

struct Builder {
  std::vector<std::pair<double, BodyPose>> keys;
  double t = 0;
  void add(double dt, const BodyPose& q) {
    t += dt;
    keys.emplace_back(t, q);
  }
};

void reach(Builder& b, const BodyPose& at) {
  const ArmAngles down{};
  b.add(0.0, pose(at, down, down));
  b.add(0.8, pose(at, {90, 10, 0, 10}, down));                        // right arm forward
  b.add(0.8, pose(at, {90, 10, 0, 10}, {20, 80, 0, 30}));             // left arm sideways
  b.add(0.8, pose(at, {150, 20, 0, 20}, {20, 150, 0, 20}, 0, 15));    // both up, torso twist
  b.add(0.9, pose(at, {60, -10, 70, 100}, down, 5, -10));             // right forearm across the chest
  b.add(0.9, pose(at, {40, 0, 40, 120}, {60, -10, 70, 100}, 10, 10)); // left across, right lower
  b.add(0.8, pose(at, down, {40, 0, 40, 120}, 25, 0, 10));            // bend forward and aside
  b.add(0.8, pose(at, {60, 40, -20, 60}, {60, 40, -20, 60}, 0, -20, 0, 30));
  b.add(0.8, pose(at, down, down));
}

void jumpingJacks(Builder& b, const BodyPose& at, int cycles) {
  const double half = 1.0 / 2.2;  // 1.1 cycles per second
  for (int c = 0; c < cycles; ++c) {
    BodyPose low = at, high = at;
    low[1] += 40.0f;   // knees bent: the pelvis drops (image y is down)
    high[1] -= 60.0f;  // jump
    b.add(c == 0 ? 0.0 : half, pose(low, {0, 8, 0, 15}, {0, 8, 0, 15}));
    b.add(half, pose(high, {10, 168, 0, 20}, {10, 168, 0, 20}, 0, 0, 0, 0));
  }
  b.add(half, pose(at, {0, 8, 0, 15}, {0, 8, 0, 15}));
}

float ease(float t) { return t * t * (3.0f - 2.0f * t); }

}  // namespace

const std::vector<std::string>& BodySequence::names() {
  static const std::vector<std::string> n = {"reach", "jumping-jacks", "medley"};
  return n;
}

Result<BodySequence> BodySequence::make(std::string_view name, int frames, std::uint64_t seed) {
  Rng rng(mixSeed(seed, 0xB0D7));
  const float x = rng.uniform(-150.0f, 150.0f), z = rng.uniform(2700.0f, 3200.0f);
  Builder b;
  if (name == "reach") {
    reach(b, standing(x, 350, z, rng.uniform(-15.0f, 15.0f)));
  } else if (name == "jumping-jacks") {
    jumpingJacks(b, standing(x, 350, z, rng.uniform(-10.0f, 10.0f)), 5);
  } else if (name == "medley") {
    reach(b, standing(x, 350, z, -10.0f));
    b.t += 0.5;
    jumpingJacks(b, standing(x + 250.0f, 350, z - 200.0f, 20.0f), 3);
    b.add(1.0, standing(x - 200.0f, 350, z + 150.0f, -25.0f));
  } else {
    std::string list;
    for (const std::string& n : names()) list += (list.empty() ? "" : ", ") + n;
    return Status::error("unknown body sequence '" + std::string(name) + "' (known: " + list + ")");
  }
  BodySequence s;
  s.name_ = std::string(name);
  for (auto& [t, q] : b.keys) s.keys_.push_back({t, q});
  s.frames_ = frames > 0 ? frames : static_cast<int>(std::floor(b.t * s.fps())) + 1;
  return s;
}

BodyPose BodySequence::at(double seconds) const {
  if (seconds <= keys_.front().time) return keys_.front().pose;
  if (seconds >= keys_.back().time) return keys_.back().pose;
  const auto next = std::upper_bound(keys_.begin(), keys_.end(), seconds,
                                     [](double s, const Key& k) { return s < k.time; });
  const Key& b = *next;
  const Key& a = *(next - 1);
  const float t = static_cast<float>((seconds - a.time) / std::max(1e-9, b.time - a.time));
  return interpolatePoses(a.pose, b.pose, ease(t));
}

}  // namespace chromocap::sim
