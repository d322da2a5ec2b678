// The garment: which printed colour covers each of the twenty patches (§3, patch_layout.h).
//
// File format (UTF-8 text, one statement per line, '#' starts a comment, blank lines ignored):
//   chromocap-garment 1                 first line: magic and format version
//   name glove20                        exactly once; one token
//   kind hand|body                      optional, before any patch line; default hand. It picks
//                                       the patch names: patch_layout.h (hand) or
//                                       body_layout.h (the ch. 6 shirt)
//   colour <id 1..10> <name> <r> <g> <b> each colour once; printed albedo, sRGB 0..255
//   patch <id 1..20> <name> <colour id>  each patch once; <name> must be the patch_layout.h name
// Validation (§3.3): all ten colours and all twenty patches defined, and every colour used by
// exactly two patches. Errors read "<source>:<line>: <what>" (or "<source>: <what>" for
// problems of the file as a whole).
#pragma once

#include "chromocap/status.h"
#include "chromocap/types.h"

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace chromocap {

// What a garment is worn on. Both kinds have twenty patches in ten colours (§3.3), so
// everything downstream of the patch ids is shared; only the model that wears it differs.
enum class GarmentKind : std::uint8_t { kHand, kBody };
const char* toString(GarmentKind kind);  // "hand", "body"
// The patch names of a kind, indexed by patch id - 1.
const std::array<std::string_view, kPatchCount>& garmentPatchNames(GarmentKind kind);

struct Garment {
  std::string name;
  GarmentKind kind = GarmentKind::kHand;
  std::array<std::string, kColourCount> colourNames;
  std::array<std::array<std::uint8_t, 3>, kColourCount> albedo{};  // colour id c at [c - 1]
  std::array<std::uint8_t, kPatchCount> patchColour{};            // patch p (0-based) -> 1..10

  bool operator==(const Garment&) const = default;
};

Result<Garment> parseGarment(std::string_view text, std::string_view sourceName);
std::string formatGarment(const Garment& g);  // parseGarment(formatGarment(g)) == g
// The glove of deploy/garments/glove20.garment: ten saturated hues 30-40 degrees apart, and an
// assignment that pairs every fingertip with a back-of-hand or another finger's proximal patch
// (Figure 3-7: fingertips can touch the palm, never the back of the hand).
const Garment& defaultGlove();

}  // namespace chromocap
