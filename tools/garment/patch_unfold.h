// Flattening the glove's patches to 2-D at true scale, for the printable pattern.
//
// A simple per-patch flattening of the rest-pose mesh (all joint angles zero, so each finger is
// straight): a finger patch is unrolled about its finger's axis (the chain's rest y axis
// through its base joint): a vertex at angle theta around the axis (0 on the back of the
// finger) and radial distance rho goes to (theta * rho, height along the axis), cut along the
// palm-side midline. A palm patch (back or palm face of the slab) is projected onto the palm
// plane, the palm side mirrored so it reads as seen from outside. Lengths along the finger and
// around it at each height are kept; the dome of a fingertip and the slab's rounded sides are
// squeezed (their true area is larger than drawn by the taper: add a seam allowance).
#pragma once

#include "chromocap/hand_model.h"

#include <array>
#include <vector>

namespace chromocap::garment {

struct FlatPatch {
  int patch = 0;  // 1..kPatchCount
  std::vector<std::array<Vec2d, 3>> triangles;  // mm, x right, y up
  std::vector<std::array<Vec2d, 2>> outline;    // boundary edges of the patch (cut lines)
  Vec2d min = Vec2d::Zero(), max = Vec2d::Zero();
};

std::array<FlatPatch, kPatchCount> unfoldPatches(const HandModel& model);

}  // namespace chromocap::garment
