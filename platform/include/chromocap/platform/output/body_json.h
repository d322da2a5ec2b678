// The JSON-lines body format: one object per frame pair, on one line, no trailing newline.
//   {"frame":12,"timestampNs":400000000,"found":true,
//    "joints":{"pelvis":[x,y,z], ... the ten kBodyJointNames, mm, stage frame},
//    "views":[[[u,v] x 10, camera 1, px],[[u,v] x 10, camera 2, px]],
//    "dofs":[19 numbers: q[0..18] as body_model.h, mm and rad]}
// The joint keys and the views are those of `chromocap body evaluate --jsonl`. Numbers as
// pose_json.h: shortest round-trip text, null for a non-finite value. A body not found is
// "found":false with every number zero.
#pragma once

#include "chromocap/platform/output/body_sink.h"

#include <string>

namespace chromocap::platform {

std::string formatBodyJson(const TrackedBody& body);
// Appends without allocating once `out` has grown to one line's size.
void appendBodyJson(const TrackedBody& body, std::string& out);

}  // namespace chromocap::platform
