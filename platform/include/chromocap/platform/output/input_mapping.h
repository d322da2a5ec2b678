// The default mapping from a tracked hand to a gamepad, a mouse and a keyboard (§7.1: the
// glove as a general input device — virtual yoke, trackball, grab/release). The same mapping
// feeds the USB HID gadget and the uinput devices, so a game sees the same controller either
// way.
//
// Gamepad (axes -32767..32767, full scale at MappingConfig ranges):
//   X, Y   wrist position left/right, up/down relative to `centreMm` (camera x right, y down:
//          moving the hand right/down pushes the stick right/down, as HID's Y+ is down)
//   Z      wrist depth (toward/away from the camera)
//   Rx     pitch  (rotation about the hand's X axis, relative to `neutralRotation`)
//   Ry     roll   (rotation about the hand's Y axis: the wrist twist, the yoke of §7.1.4)
//   Rz     yaw    (rotation about the hand's Z axis)
//   buttons (n = bit index, button n+1):
//     0 A  thumb-index pinch        1 B  fist (four fingers curled)
//     2 X  thumb-middle pinch       3 Y  open hand (all five fingers extended)
//     4 LB finger gun (index out, others curled)
//     5 RB finger-gun trigger (finger gun with the thumb folded down)
//     6..10 finger f curled (thumb .. little)   15 glove tracked
//   hat    while the finger gun is held: the 8-way direction the index finger points in the
//          image plane; otherwise centred
// Mouse: relative motion from the wrist's movement between frames (`mouseCountsPerMm`,
//   fractions carried over); while a fist is held, vertical motion scrolls the wheel instead
//   (the "clutch"); left = thumb-index pinch, right = thumb-middle pinch, middle = trigger.
// Keyboard (off unless configured): thumb-index pinch = Space, thumb-middle pinch = Enter,
//   fist = Escape, trigger = Right arrow, open hand = Left arrow.
// When the glove is lost every output is neutral: sticks centred, nothing pressed, no
// motion — never the last seen pose. The mouse also forgets its reference so tracking that
// resumes elsewhere does not jump the pointer.
#pragma once

#include "chromocap/platform/output/hid_reports.h"
#include "chromocap/tracked_pose.h"

#include <array>
#include <cstdint>

namespace chromocap::platform {

struct MappingConfig {
  Vec3f centreMm{0.0f, 0.0f, 500.0f};  // wrist position that centres the left stick
  float positionRangeMm = 150.0f;      // displacement for full stick deflection
  Vec3f neutralRotation{3.14159265f, 0.0f, 0.0f};  // rotation vector of the rest pose:
                                        // fingers up, back of the hand toward the camera
  float angleRangeRad = 1.5707963f;     // rotation for full deflection
  float pinchMm = 25.0f;                // fingertip distance that counts as a pinch
  float curlRad = 2.0f;                 // sum of a finger's 3 flexions: curled above this
  float extendRad = 0.6f;               // ... extended below this
  float thumbCurlRad = 1.0f;            // the thumb's flexions are smaller
  float mouseCountsPerMm = 2.0f;
  float wheelStepsPerMm = 0.1f;
};

struct Gestures {
  bool pinchIndex = false, pinchMiddle = false, fist = false, open = false;
  bool fingerGun = false, trigger = false;
  std::array<bool, kFingerCount> curled{};
};

namespace button {
inline constexpr int kA = 0, kB = 1, kX = 2, kY = 3, kLb = 4, kRb = 5;
inline constexpr int kFirstCurl = 6, kTracked = 15;
}  // namespace button

Gestures detectGestures(const TrackedPose& pose, const MappingConfig& config);

// Axes in the order of GamepadReport::axes: X Y Z Rx Ry Rz.
struct GamepadState {
  std::array<std::int16_t, 6> axes{};
  std::uint16_t buttons = 0;
  std::uint8_t hat = hid::kHatCentred;
};

GamepadState mapGamepad(const TrackedPose& pose, const MappingConfig& config);

struct MouseState {
  int dx = 0, dy = 0, wheel = 0;  // not clamped: the sink clamps and carries the rest
  std::uint8_t buttons = 0;       // bit 0 left, 1 right, 2 middle
};

// Stateful: motion is the difference from the previous tracked frame.
class MouseMapper {
 public:
  explicit MouseMapper(MappingConfig config = {}) : config_(config) {}
  MouseState map(const TrackedPose& pose);

 private:
  MappingConfig config_;
  bool havePrevious_ = false;
  Vec3f previous_ = Vec3f::Zero();
  float carryX_ = 0, carryY_ = 0, carryWheel_ = 0;
};

hid::KeyboardReport mapKeyboard(const TrackedPose& pose, const MappingConfig& config);

hid::GamepadReport toReport(const GamepadState& s);

// As much of the pending motion as fits in one report (-127..127). After the report was
// sent, consumeMouseReport() subtracts it from `pending`; motion of a dropped or clamped
// report thus stays pending and is sent later instead of being lost.
hid::MouseReport mouseReportFrom(const MouseState& pending);
void consumeMouseReport(MouseState& pending, const hid::MouseReport& sent);

}  // namespace chromocap::platform
