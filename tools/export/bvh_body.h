// BVH of tracked upper-body motion (ch. 6), in the conventions of bvh.h: ZXY rotation channels,
// millimetres, the exported world of hand_rig.h (Y up, camera at the origin looking down -Z;
// here the stage frame takes the camera's place). parseBvh / bvhFrameMotion read it back.
//
// Hierarchy (joints at the body model's joints, rest axes the body frame's):
//   ROOT Hips (pelvis; 6 channels) -> Chest (waist) -> Head (neck) -> End Site (head top)
//                                            Chest -> RightShoulder -> RightElbow -> End Site (wrist)
//                                            Chest -> LeftShoulder  -> LeftElbow  -> End Site (wrist)
#pragma once

#include "chromocap/body_model.h"

#include <span>
#include <string>

namespace chromocap::exporting {

std::string formatBodyBvh(const BodyModel& model, std::span<const BodyPose> poses, double frameTimeSeconds);

}  // namespace chromocap::exporting
