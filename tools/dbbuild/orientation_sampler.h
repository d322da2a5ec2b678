// The orientations at which each sampled articulation is rendered (§4.1.1: "rendered at
// various 3-D orientations"). Relative to a canonical view — palm toward the camera, fingers
// up in the image — an orientation is an in-plane roll, a tilt out of the image plane and
// optionally a flip that shows the back of the hand.
#pragma once

#include "chromocap/status.h"
#include "chromocap/types.h"

#include <Eigen/Geometry>

#include <cstdint>

namespace chromocap::dbbuild {

struct OrientationEnvelope {
  float maxTiltDeg = 60.0f;   // about the camera's x and y axes, each
  float maxRollDeg = 180.0f;  // about the optical axis
  bool backOfHand = true;     // also render the back of the hand toward the camera

  Status validate() const;
};

// Hand frame -> camera frame for the canonical view (palm toward the camera, fingers up).
Eigen::Quaternionf canonicalOrientation();

// The i-th orientation of a low-discrepancy (R3, Roberts 2018) sequence over the envelope.
// Neighbouring indices are far apart, so each articulation's block of indices covers the
// whole envelope and the union over articulations fills it evenly.
Eigen::Quaternionf sampleOrientation(const OrientationEnvelope& envelope, std::uint64_t index);

}  // namespace chromocap::dbbuild
