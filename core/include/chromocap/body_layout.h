// The twenty patches of the colour shirt (ch. 6, §6.1.2) and where they lie on the upper-body
// model (body_model.h).
//
// The shirt reuses the glove's structure on purpose: twenty patches, ten colours, each colour
// used twice (§3.3), so the colour model, classifier, tiny images, distance fields, codes,
// database format and white balance are the hand's, unchanged (docs/ARCHITECTURE.md, "Shared
// by the hand and the body"). Patch ids are 1-based; 0 is background, and also what the
// uncovered head and hands render as (skin is not a shirt colour).
//
//   id  name                 where (body frame: +X the subject's left, +Y up, +Z forward)
//    1  chest-front-right    chest bone, front (z >= 0), right half (x < 0), below the collar
//    2  chest-front-left     likewise, left half
//    3  chest-back-right     chest bone, back (z < 0), right half, below the collar
//    4  chest-back-left
//    5  waist-front-right    hip bone (pelvis to waist), front, right half
//    6  waist-front-left
//    7  waist-back-right
//    8  waist-back-left
//    9  right-shoulder       right upper arm, its proximal 40%
//   10  right-upper-arm      right upper arm, the rest down to the elbow
//   11  right-forearm        right forearm, its proximal half
//   12  right-cuff           right forearm, its distal half
//   13  left-shoulder        likewise, left arm
//   14  left-upper-arm
//   15  left-forearm
//   16  left-cuff
//   17  right-side           chest bone, the outer fifth of its width on the right (under the arm)
//   18  left-side            likewise, left
//   19  collar-front         chest bone, the top band (the last 15% of its height), front
//   20  collar-back          likewise, back
#pragma once

#include "chromocap/types.h"

#include <array>
#include <cstdint>
#include <string_view>

namespace chromocap {

namespace body_patch {
inline constexpr std::uint8_t kChestFrontRight = 1, kChestFrontLeft = 2, kChestBackRight = 3,
                              kChestBackLeft = 4, kWaistFrontRight = 5, kWaistFrontLeft = 6,
                              kWaistBackRight = 7, kWaistBackLeft = 8;
// Arm a (0 right, 1 left): shoulder, upper arm, forearm, cuff.
constexpr std::uint8_t arm(int a, int segment) { return static_cast<std::uint8_t>(9 + 4 * a + segment); }
inline constexpr std::uint8_t kRightSide = 17, kLeftSide = 18, kCollarFront = 19, kCollarBack = 20;
}  // namespace body_patch

inline constexpr std::array<std::string_view, kPatchCount> kBodyPatchNames = {
    "chest-front-right", "chest-front-left", "chest-back-right", "chest-back-left",
    "waist-front-right", "waist-front-left", "waist-back-right", "waist-back-left",
    "right-shoulder",    "right-upper-arm",  "right-forearm",    "right-cuff",
    "left-shoulder",     "left-upper-arm",   "left-forearm",     "left-cuff",
    "right-side",        "left-side",        "collar-front",     "collar-back"};

}  // namespace chromocap
