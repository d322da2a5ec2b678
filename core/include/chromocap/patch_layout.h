// The twenty glove patches (§3.3, Figure 3-7) and where they lie on the hand model.
//
// Patch ids are 1-based (0 is background in every id map). Each finger carries two patches: a
// "tip" patch (distal phalanx plus the outer part of the middle phalanx; for the thumb the distal
// phalanx plus the outer half of the proximal phalanx) and a "proximal" patch (the rest of the
// finger; for the thumb the metacarpal, i.e. the thenar mound). The palm slab carries ten: five on
// the back of the hand (z > 0 in the hand frame) and five on the palm side (z < 0), each face
// split into a wrist band and a 2 x 2 grid. The grid splits at a fixed fraction of the hand length
// along +Y and between the middle and ring fingers along X; "radial" is the thumb/index side
// (+X for the left hand), "ulnar" the little-finger side.
//
//   id  name                  where
//    1  thumb-tip             thumb distal + outer half of proximal phalanx
//    2  thumb-proximal        thumb metacarpal (thenar) + inner half of proximal phalanx
//    3  index-tip             index distal + outer part of middle phalanx
//    4  index-proximal        index proximal + inner part of middle phalanx
//    5  middle-tip            likewise, middle finger
//    6  middle-proximal
//    7  ring-tip              likewise, ring finger
//    8  ring-proximal
//    9  little-tip            likewise, little finger
//   10  little-proximal
//   11  back-wrist            back of hand, wrist band         (y < 0.14 L)
//   12  back-radial-distal    back, index side, knuckle row    (y >= 0.36 L, x >= split)
//   13  back-ulnar-distal     back, little side, knuckle row   (y >= 0.36 L, x <  split)
//   14  back-radial-proximal  back, index side, lower row      (0.14 L <= y < 0.36 L)
//   15  back-ulnar-proximal   back, little side, lower row
//   16  palm-wrist            palm side, wrist band
//   17  palm-radial-distal    palm side, index side, knuckle row
//   18  palm-ulnar-distal     palm side, little side, knuckle row
//   19  palm-radial-proximal  palm side, index side, lower row (thenar side)
//   20  palm-ulnar-proximal   palm side, little side, lower row (hypothenar)
#pragma once

#include "chromocap/types.h"

#include <array>
#include <cstdint>
#include <string_view>

namespace chromocap {

namespace patch {
constexpr std::uint8_t fingerTip(int finger) { return static_cast<std::uint8_t>(1 + 2 * finger); }
constexpr std::uint8_t fingerProximal(int finger) {
  return static_cast<std::uint8_t>(2 + 2 * finger);
}
inline constexpr std::uint8_t kBackWrist = 11;
inline constexpr std::uint8_t kBackRadialDistal = 12;
inline constexpr std::uint8_t kBackUlnarDistal = 13;
inline constexpr std::uint8_t kBackRadialProximal = 14;
inline constexpr std::uint8_t kBackUlnarProximal = 15;
inline constexpr std::uint8_t kPalmWrist = 16;
inline constexpr std::uint8_t kPalmRadialDistal = 17;
inline constexpr std::uint8_t kPalmUlnarDistal = 18;
inline constexpr std::uint8_t kPalmRadialProximal = 19;
inline constexpr std::uint8_t kPalmUlnarProximal = 20;

constexpr bool isFingerTip(int id) { return id >= 1 && id <= 10 && id % 2 == 1; }
constexpr bool isBackOfHand(int id) { return id >= 11 && id <= 15; }
constexpr bool isPalmSide(int id) { return id >= 16 && id <= 20; }
}  // namespace patch

// Names indexed by patch id - 1; the garment file uses them.
inline constexpr std::array<std::string_view, kPatchCount> kPatchNames = {
    "thumb-tip",           "thumb-proximal",      "index-tip",           "index-proximal",
    "middle-tip",          "middle-proximal",     "ring-tip",            "ring-proximal",
    "little-tip",          "little-proximal",     "back-wrist",          "back-radial-distal",
    "back-ulnar-distal",   "back-radial-proximal", "back-ulnar-proximal", "palm-wrist",
    "palm-radial-distal",  "palm-ulnar-distal",   "palm-radial-proximal", "palm-ulnar-proximal"};

}  // namespace chromocap
