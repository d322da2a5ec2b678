#include "chromocap/platform/output/input_mapping.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace chromocap::platform {
namespace {

constexpr int kThumbTip = 4, kIndexTip = 8, kMiddleTip = 12, kIndexBase = 5;

float flexionSum(const HandPose& q, int f) {
  return q[dof::finger(f, 0)] + q[dof::finger(f, 2)] + q[dof::finger(f, 3)];
}

std::int16_t toAxis(float unit) {
  const float v = std::clamp(unit, -1.0f, 1.0f) * 32767.0f;
  return static_cast<std::int16_t>(std::lround(std::isfinite(v) ? v : 0.0f));
}

Mat3f rotationOf(const Vec3f& rv) {
  const float angle = rv.norm();
  if (angle < 1e-9f) return Mat3f::Identity();
  return Eigen::AngleAxisf(angle, rv / angle).toRotationMatrix();
}

// Pitch (about X), roll (about Y), yaw (about Z) of the hand relative to the rest pose,
// ZYX convention: R_rel = Rz(yaw) Ry(roll) Rx(pitch).
Vec3f relativeAngles(const Vec3f& rv, const Vec3f& neutral) {
  const Mat3f r = rotationOf(neutral).transpose() * rotationOf(rv);
  const float pitch = std::atan2(r(2, 1), r(2, 2));
  const float roll = std::asin(std::clamp(-r(2, 0), -1.0f, 1.0f));
  const float yaw = std::atan2(r(1, 0), r(0, 0));
  return {pitch, roll, yaw};
}

// HID hat: 0 = up (N), clockwise in 45-degree steps. Image y points down.
std::uint8_t hatFromDirection(float x, float y) {
  if (std::hypot(x, y) < 1e-3f) return hid::kHatCentred;
  const float deg = std::atan2(x, -y) * 180.0f / 3.14159265f;  // 0 = up, +90 = right
  const int sector = static_cast<int>(std::lround(deg / 45.0f));
  return static_cast<std::uint8_t>((sector + 8) % 8);
}

int takeWhole(float& carry) {
  const float whole = std::trunc(carry);
  carry -= whole;
  return static_cast<int>(whole);
}

}  // namespace

Gestures detectGestures(const TrackedPose& pose, const MappingConfig& c) {
  Gestures g;
  if (!pose.found) return g;
  const auto& j = pose.joints3;
  g.pinchIndex = (j[kThumbTip] - j[kIndexTip]).norm() < c.pinchMm;
  g.pinchMiddle = (j[kThumbTip] - j[kMiddleTip]).norm() < c.pinchMm;
  std::array<bool, kFingerCount> extended{};
  for (int f = 0; f < kFingerCount; ++f) {
    const float flex = flexionSum(pose.pose, f);
    g.curled[f] = flex > (f == 0 ? c.thumbCurlRad : c.curlRad);
    extended[f] = flex < c.extendRad;
  }
  g.fist = g.curled[1] && g.curled[2] && g.curled[3] && g.curled[4];
  g.open = std::all_of(extended.begin(), extended.end(), [](bool e) { return e; });
  g.fingerGun = extended[1] && g.curled[2] && g.curled[3] && g.curled[4];
  g.trigger = g.fingerGun && g.curled[0];
  return g;
}

GamepadState mapGamepad(const TrackedPose& pose, const MappingConfig& c) {
  GamepadState s;
  if (!pose.found) return s;  // neutral, never stale
  const Vec3f t = pose.pose.head<3>();
  const Vec3f d = (t - c.centreMm) / c.positionRangeMm;
  const Vec3f a = relativeAngles(pose.pose.segment<3>(3), c.neutralRotation) / c.angleRangeRad;
  for (int i = 0; i < 3; ++i) {
    s.axes[i] = toAxis(d[i]);
    s.axes[3 + i] = toAxis(a[i]);
  }
  const Gestures g = detectGestures(pose, c);
  auto set = [&](int bit, bool on) {
    if (on) s.buttons = static_cast<std::uint16_t>(s.buttons | (1u << bit));
  };
  set(button::kA, g.pinchIndex);
  set(button::kB, g.fist);
  set(button::kX, g.pinchMiddle);
  set(button::kY, g.open);
  set(button::kLb, g.fingerGun);
  set(button::kRb, g.trigger);
  for (int f = 0; f < kFingerCount; ++f) set(button::kFirstCurl + f, g.curled[f]);
  set(button::kTracked, true);
  if (g.fingerGun) {
    const Vec3f dir = pose.joints3[kIndexTip] - pose.joints3[kIndexBase];
    s.hat = hatFromDirection(dir.x(), dir.y());
  }
  return s;
}

MouseState MouseMapper::map(const TrackedPose& pose) {
  MouseState m;
  if (!pose.found) {
    havePrevious_ = false;
    carryX_ = carryY_ = carryWheel_ = 0;
    return m;
  }
  const Vec3f t = pose.pose.head<3>();
  const Gestures g = detectGestures(pose, config_);
  if (havePrevious_) {
    const Vec3f d = t - previous_;
    if (g.fist) {
      carryWheel_ += -d.y() * config_.wheelStepsPerMm;  // hand up (-y) scrolls up (+wheel)
    } else {
      carryX_ += d.x() * config_.mouseCountsPerMm;
      carryY_ += d.y() * config_.mouseCountsPerMm;
    }
    m.dx = takeWhole(carryX_);
    m.dy = takeWhole(carryY_);
    m.wheel = takeWhole(carryWheel_);
  }
  previous_ = t;
  havePrevious_ = true;
  m.buttons = static_cast<std::uint8_t>((g.pinchIndex ? 1 : 0) | (g.pinchMiddle ? 2 : 0) |
                                        (g.trigger ? 4 : 0));
  return m;
}

hid::KeyboardReport mapKeyboard(const TrackedPose& pose, const MappingConfig& c) {
  hid::KeyboardReport r;
  const Gestures g = detectGestures(pose, c);
  int n = 0;
  auto press = [&](bool on, std::uint8_t key) {
    if (on && n < 6) r.keys[n++] = key;
  };
  press(g.pinchIndex, 0x2C);   // Space
  press(g.pinchMiddle, 0x28);  // Enter
  press(g.fist, 0x29);         // Escape
  press(g.trigger, 0x4F);      // Right arrow
  press(g.open, 0x50);         // Left arrow
  return r;
}

hid::GamepadReport toReport(const GamepadState& s) {
  hid::GamepadReport r;
  for (int i = 0; i < 6; ++i) r.axes[i] = s.axes[i];
  r.buttons = s.buttons;
  r.hat = s.hat;
  return r;
}

hid::MouseReport mouseReportFrom(const MouseState& p) {
  hid::MouseReport r;
  r.buttons = p.buttons;
  r.dx = static_cast<std::int8_t>(std::clamp(p.dx, -127, 127));
  r.dy = static_cast<std::int8_t>(std::clamp(p.dy, -127, 127));
  r.wheel = static_cast<std::int8_t>(std::clamp(p.wheel, -127, 127));
  return r;
}

void consumeMouseReport(MouseState& p, const hid::MouseReport& sent) {
  p.dx -= sent.dx;
  p.dy -= sent.dy;
  p.wheel -= sent.wheel;
}

}  // namespace chromocap::platform
