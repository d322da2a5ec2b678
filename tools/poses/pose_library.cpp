#include "pose_library.h"

#include <array>
#include <numbers>

namespace chromocap::poses {
namespace {

// One finger's angles in degrees, in the DOF order of types.h: base flexion, base abduction,
// middle flexion, distal flexion (thumb: CMC flexion, CMC abduction, MCP, IP). Signs as in
// hand_model.h: flexion curls toward the palm; finger abduction spreads away from the middle
// finger; thumb CMC flexion sweeps across the palm, CMC abduction lifts it in front of it.
struct F {
  float base, abd, mid, dist;
};

// Finger shapes shared by many poses.
constexpr F kStraight{0, 0, 0, 0};
constexpr F kCurled{88, 0, 100, 65};     // fist
constexpr F kCurledLoose{75, 0, 90, 55};
constexpr F kHooked{25, 0, 85, 60};      // X
constexpr F kBentFlat{85, 0, 0, 0};      // G, H: straight finger bent at the knuckle

// Thumb shapes.
constexpr F kThumbOut{-15, 0, 0, 0};         // L, Y: radially abducted, in the palm plane
constexpr F kThumbRest{0, 0, 0, 0};          // open hand
constexpr F kThumbSide{10, 12.5f, 25, 20};        // A: alongside the index
constexpr F kThumbAcross{12, 20, 50, 30};    // S, fist: over the curled fingers
constexpr F kThumbPalm{50, 25, 35, 30};      // B, 4: folded onto the palm
constexpr F kThumbTuck{10, 10, 60, 50};      // E: tucked under the fingertips

NamedPose make(std::string name, F thumb, F index, F middle, F ring, F little) {
  constexpr float kDeg = std::numbers::pi_v<float> / 180.0f;
  HandPose q = HandPose::Zero();
  const std::array<F, kFingerCount> fingers = {thumb, index, middle, ring, little};
  for (int f = 0; f < kFingerCount; ++f) {
    const F& a = fingers[static_cast<std::size_t>(f)];
    q[dof::finger(f, 0)] = a.base * kDeg;
    q[dof::finger(f, 1)] = a.abd * kDeg;
    q[dof::finger(f, 2)] = a.mid * kDeg;
    q[dof::finger(f, 3)] = a.dist * kDeg;
  }
  return {std::move(name), q};
}

std::vector<NamedPose> buildLibrary() {
  std::vector<NamedPose> l;
  // The ASL alphabet.
  l.push_back(make("a", kThumbSide, kCurled, kCurled, kCurled, kCurled));
  l.push_back(make("b", kThumbPalm, {0, -3, 0, 0}, {0, 0, 0, 0}, {0, -3, 0, 0}, {0, -3, 0, 0}));
  l.push_back(make("c", {10, 45, 15, 15}, {40, 0, 50, 30}, {40, 0, 50, 30}, {40, 0, 50, 30},
                   {40, 0, 50, 30}));
  l.push_back(make("d", {30, 17.5f, 35, 20}, kStraight, {55, 0, 80, 45}, {60, 0, 85, 45},
                   {65, 0, 85, 45}));
  l.push_back(make("e", kThumbTuck, {65, 0, 110, 80}, {65, 0, 110, 80}, {65, 0, 110, 80},
                   {65, 0, 110, 80}));
  l.push_back(make("f", {40, 17.5f, 0, 0}, {50, 0, 55, 35}, {0, 5, 0, 0}, {0, 8, 0, 0},
                   {0, 12, 0, 0}));
  l.push_back(make("g", {20, 50, 0, 0}, kBentFlat, kCurled, kCurled, kCurled));
  l.push_back(make("h", kThumbAcross, kBentFlat, {85, 0, 0, 0}, kCurled, kCurled));
  l.push_back(make("i", kThumbAcross, kCurled, kCurled, kCurled, kStraight));
  l.push_back(make("j", kThumbAcross, kCurled, kCurled, kCurled, {5, 10, 5, 0}));
  l.push_back(make("k", {25, 50, 0, 0}, {0, 5, 0, 0}, {50, -5, 0, 0}, kCurled, kCurled));
  l.push_back(make("l", kThumbOut, kStraight, kCurled, kCurled, kCurled));
  l.push_back(make("m", {50, 0, 5, 60}, {70, 0, 90, 60}, {70, 0, 90, 60}, {70, 0, 90, 60},
                   kCurled));
  l.push_back(make("n", {30, 2.5f, 35, 30}, {70, 0, 90, 60}, {70, 0, 90, 60}, kCurled, kCurled));
  l.push_back(make("o", {48, 15, 5, 0}, {45, 0, 60, 40}, {45, 0, 60, 40}, {45, 0, 60, 40},
                   {45, 0, 60, 40}));
  l.push_back(make("p", {25, 50, 0, 0}, {10, 5, 0, 0}, {65, -5, 10, 0}, kCurled, kCurled));
  l.push_back(make("q", {10, 50, 10, 10}, {70, 0, 20, 10}, kCurled, kCurled, kCurled));
  l.push_back(make("r", kThumbAcross, {0, -15, 0, 0}, {0, 18, 0, 0}, kCurled, kCurled));
  l.push_back(make("s", kThumbAcross, kCurled, kCurled, kCurled, kCurled));
  l.push_back(make("t", {20, 12.5f, 40, 15}, {70, 0, 90, 50}, kCurled, kCurled, kCurled));
  l.push_back(make("u", kThumbAcross, {0, -3, 0, 0}, {0, 3, 0, 0}, kCurled, kCurled));
  l.push_back(make("v", kThumbAcross, {0, 12, 0, 0}, {0, -12, 0, 0}, kCurled, kCurled));
  l.push_back(make("w", {55, 5, 25, 20}, {0, 15, 0, 0}, kStraight, {0, 15, 0, 0}, kCurled));
  l.push_back(make("x", kThumbAcross, kHooked, kCurled, kCurled, kCurled));
  l.push_back(make("y", kThumbOut, kCurled, kCurled, kCurled, {0, 25, 0, 0}));
  l.push_back(make("z", kThumbAcross, {15, 0, 5, 0}, kCurled, kCurled, kCurled));
  // ASL digits.
  l.push_back(make("0", {28, 22.5f, 25, 25}, {55, 0, 70, 45}, {55, 0, 70, 45}, {55, 0, 70, 45},
                   {55, 0, 70, 45}));
  l.push_back(make("1", kThumbAcross, kStraight, kCurled, kCurled, kCurled));
  l.push_back(make("2", kThumbAcross, {0, 12, 0, 0}, {0, -12, 0, 0}, kCurled, kCurled));
  l.push_back(make("3", kThumbOut, {0, 12, 0, 0}, {0, -10, 0, 0}, kCurled, kCurled));
  l.push_back(make("4", kThumbPalm, {0, 12, 0, 0}, kStraight, {0, 10, 0, 0}, {0, 18, 0, 0}));
  l.push_back(make("5", kThumbOut, {0, 15, 0, 0}, kStraight, {0, 12, 0, 0}, {0, 25, 0, 0}));
  l.push_back(make("6", {60, 0, 20, 15}, {0, 15, 0, 0}, kStraight, {0, 15, 0, 0},
                   {60, 0, 60, 40}));
  l.push_back(make("7", {60, 10, 5, 5}, {0, 15, 0, 0}, {0, 0, 0, 0}, {55, 0, 60, 40},
                   {0, 20, 0, 0}));
  l.push_back(make("8", {52, 17.5f, 0, -5}, {0, 15, 0, 0}, {55, 0, 60, 40}, {0, 10, 0, 0},
                   {0, 20, 0, 0}));
  l.push_back(make("9", {40, 17.5f, 0, 0}, {50, 0, 55, 35}, {0, 5, 0, 0}, {0, 8, 0, 0},
                   {0, 12, 0, 0}));
  // Common gestures.
  l.push_back(make("fist", kThumbAcross, kCurled, kCurled, kCurled, kCurled));
  l.push_back(make("open", kThumbRest, {0, 5, 0, 0}, kStraight, {0, 5, 0, 0}, {0, 8, 0, 0}));
  l.push_back(make("flat", {20, 0, 0, 0}, {0, -3, 0, 0}, kStraight, {0, -3, 0, 0},
                   {0, -3, 0, 0}));
  l.push_back(make("spread", {-20, 0, 0, 0}, {0, 20, 0, 0}, {0, 0, 0, 0}, {0, 15, 0, 0},
                   {0, 30, 0, 0}));
  l.push_back(make("point", kThumbAcross, {0, 0, 0, 0}, kCurled, kCurled, kCurled));
  l.push_back(make("pinch", {42, 20, 0, -5}, {52, 0, 45, 30}, {20, 0, 20, 10},
                   {20, 0, 25, 15}, {20, 5, 25, 15}));
  l.push_back(make("ok", {40, 17.5f, 0, 0}, {50, 0, 55, 35}, {5, 0, 5, 0}, {10, 8, 10, 5},
                   {15, 15, 15, 10}));
  l.push_back(make("thumbs-up", {10, 10, 0, 0}, kCurled, kCurled, kCurled, kCurled));
  l.push_back(make("grasp-cylinder", {20, 55, 15, 10}, {45, 0, 55, 30}, {45, 0, 55, 30},
                   {45, 0, 55, 30}, {45, 0, 55, 30}));
  l.push_back(make("grasp-sphere", {0, 50, 15, 15}, {35, 12, 40, 25}, {35, 0, 40, 25},
                   {35, 10, 40, 25}, {35, 20, 40, 25}));
  l.push_back(make("grasp-lateral", {2, 12.5f, 40, 20}, {70, 0, 80, 50}, kCurled, kCurled,
                   kCurled));
  l.push_back(make("relaxed", {10, 20, 10, 10}, {20, 3, 25, 15}, {22, 0, 28, 15},
                   {25, 3, 30, 18}, {28, 6, 32, 20}));
  l.push_back(make("claw", {0, 30, 30, 40}, {-10, 10, 85, 65}, {-10, 0, 85, 65},
                   {-10, 8, 85, 65}, {-10, 15, 85, 65}));
  l.push_back(make("hook", {0, 10, 10, 10}, {0, 0, 90, 70}, {0, 0, 90, 70}, {0, 0, 90, 70},
                   {0, 0, 90, 70}));
  l.push_back(make("flat-o", {48, 32.5f, 0, 0}, {80, 0, 10, 5}, {80, 0, 10, 5},
                   {80, 0, 10, 5}, {80, 0, 10, 5}));
  l.push_back(make("rock", kThumbAcross, kStraight, kCurled, kCurled, {0, 15, 0, 0}));
  l.push_back(make("call-me", kThumbOut, kCurledLoose, kCurledLoose, kCurledLoose,
                   {0, 25, 0, 0}));
  l.push_back(make("gun", {0, 0, 0, 0}, {0, 3, 0, 0}, {0, -3, 0, 0}, kCurled, kCurled));
  l.push_back(make("tripod", {48, 20, 0, 0}, {58, 0, 45, 25}, {52, -5, 45, 25}, kCurled,
                   kCurled));
  return l;
}

}  // namespace

const std::vector<NamedPose>& poseLibrary() {
  static const std::vector<NamedPose> library = buildLibrary();
  return library;
}

const NamedPose* findPose(std::string_view name) {
  for (const NamedPose& p : poseLibrary()) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

}  // namespace chromocap::poses
