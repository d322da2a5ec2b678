// Settings of the tracker's silhouette gate (core/src/tracker/silhouette_gate.h): how far from
// the previous frame's rasterized pose a classified pixel may lie and still be the glove.
#pragma once

#include "chromocap/status.h"

namespace chromocap {

struct SilhouetteGateParams {
  float reachFraction = 0.2f;  // of the hand box's longer side: the motion allowed between frames
  int minReach = 8;            // pixels: a small, distant hand still moves a few pixels
  float minExplained = 0.5f;   // kept glove pixels / predicted area below this: the gate stands aside
  // Kept glove pixels / predicted area above this: the reach shrinks (pixel by pixel of
  // distance) until what it keeps is at most this much of the predicted area. A hand's image
  // area changes little between two frames; more means an object against the hand, which a
  // fixed reach would let in by a band a frame (silhouette_gate.h). Off by default (100):
  // when the next pose is truly larger (a hand turning to face the camera, a jump between
  // unrelated poses) the cap cuts real hand pixels; docs/RESULTS.md "session 8" clutter table.
  float maxGrowth = 100.0f;
  // After the reach, only the glove pixels 8-connected to one within attachFraction x the hand
  // box's longer side (at least 1 pixel) of the moved prediction are kept: an object near the
  // hand but not touching it is cleared (tracker/detached_cut.h). 0: off, the default: 0.1
  // leaves every desk run unchanged and helps clutter (13 of 25 cases meet the target against
  // 11), but breaks FindsADatabaseEntryFromItsOwnRendering (16 of 20 entries find themselves,
  // the bound is 18): on a jump between unrelated poses the hand's parts that are apart from
  // the last pose's prediction are cut (docs/RESULTS.md, session 10 clutter).
  float attachFraction = 0.0f;
};

// reachFraction in [0, 2], minReach in [1, 200], minExplained in [0, 1], maxGrowth in [1, 100],
// attachFraction in [0, 1];
// the message names the field (tracker.silhouette_gate.*).
Status validateSilhouetteGateParams(const SilhouetteGateParams& params);

}  // namespace chromocap
