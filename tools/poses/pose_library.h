// The pose library: hand shapes authored as joint angles (§4.1.1 "natural poses"). The
// database builder samples and interpolates around these; the sequences move through them.
#pragma once

#include "chromocap/types.h"

#include <string>
#include <string_view>
#include <vector>

namespace chromocap::poses {

// A named hand shape: the global DOFs (q[0..5]) are zero, only the finger angles are set.
struct NamedPose {
  std::string name;
  HandPose pose;
};

// The ASL alphabet "a".."z" (J and Z as their final hand shape), the ASL digits "0".."9" and
// common gestures: fist, open, flat, spread, point, pinch, ok, thumbs-up, grasp-cylinder,
// grasp-sphere, grasp-lateral, relaxed, claw, hook, flat-o, rock, call-me, gun, tripod.
// Every pose lies within HandModel's joint limits (tested).
const std::vector<NamedPose>& poseLibrary();

// The library pose of that name, or nullptr.
const NamedPose* findPose(std::string_view name);

}  // namespace chromocap::poses
