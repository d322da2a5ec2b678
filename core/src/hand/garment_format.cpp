#include "chromocap/garment.h"

#include "chromocap/patch_layout.h"

#include <string>

namespace chromocap {

std::string formatGarment(const Garment& g) {
  std::string out = "chromocap-garment 1\n";
  out += "# Colour glove: printed colours (sRGB albedo) and the colour of each patch (§3.3).\n";
  out += "name " + g.name + "\n";
  if (g.kind != GarmentKind::kHand) out += std::string("kind ") + toString(g.kind) + "\n";
  out += "\n";
  out += "# colour <id> <name> <r> <g> <b>\n";
  for (int c = 0; c < kColourCount; ++c) {
    const auto k = static_cast<std::size_t>(c);
    out += "colour " + std::to_string(c + 1) + " " + g.colourNames[k];
    for (std::uint8_t v : g.albedo[k]) out += " " + std::to_string(v);
    out += "\n";
  }
  out += "\n# patch <id> <name> <colour id>\n";
  for (int p = 0; p < kPatchCount; ++p) {
    const auto k = static_cast<std::size_t>(p);
    out += "patch " + std::to_string(p + 1) + " " + std::string(garmentPatchNames(g.kind)[k]) + " " +
           std::to_string(g.patchColour[k]) + "\n";
  }
  return out;
}

namespace {

Garment makeDefaultGlove() {
  Garment g;
  g.name = "glove20";
  // Ten hues from the 36-hue chart of §3.1 (fully saturated, value 0.9): red 0, orange 30,
  // yellow 60, lime 100, green 140, cyan 180, azure 210, blue 240, violet 280, magenta 320.
  g.colourNames = {"red", "orange", "yellow", "lime", "green",
                   "cyan", "azure", "blue", "violet", "magenta"};
  g.albedo = {{{230, 0, 0},   {230, 115, 0}, {230, 230, 0}, {76, 230, 0},  {0, 230, 77},
               {0, 230, 230}, {0, 115, 230}, {0, 0, 230},   {153, 0, 230}, {230, 0, 153}}};
  // Patches 1..20 (patch_layout.h). Neighbouring fingertips get distant hues; each fingertip
  // shares its colour only with a back-of-hand patch or another finger's proximal patch;
  // palm-side patches pair with back-of-hand or proximal patches (never visible together
  // with their twin from the same side, or far from it).
  g.patchColour = {1, 8,  6,  4, 3, 9, 8, 2, 10, 6,   // fingers: tip, proximal per finger
                   3, 10, 5,  7, 1,                    // back: wrist, rad-dist, uln-dist, rad-prox, uln-prox
                   9, 5,  7,  2, 4};                   // palm side, same order
  return g;
}

}  // namespace

const Garment& defaultGlove() {
  static const Garment g = makeDefaultGlove();
  return g;
}

}  // namespace chromocap
