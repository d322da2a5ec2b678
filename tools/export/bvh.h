// BVH (Biovision hierarchy) motion files of a tracked session, for Blender and other
// animation tools, and a reader for them.
//
// Hierarchy: the 21 joints of types.h — ROOT Wrist (6 channels: X/Y/Z position, then Z, X, Y
// rotation), per finger three JOINTs for its base, middle and distal joints (3 rotation
// channels each, Zrotation Xrotation Yrotation) and an End Site at the fingertip. Names:
// Wrist, Thumb_CMC, Thumb_MCP, Thumb_IP, Index_MCP, Index_PIP, Index_DIP, ... Little_DIP.
// The rest pose is the model's open hand in the hand frame (fingers along +Y, the back of the
// hand toward +Z), OFFSETs in millimetres; motion is in the exported world of hand_rig.h
// (Y up; the camera at the origin looking down -Z). Blender: File > Import > Motion Capture,
// scale 0.001 for metres.
#pragma once

#include "chromocap/hand_model.h"
#include "chromocap/status.h"

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace chromocap::exporting {

std::string formatBvh(const HandModel& model, std::span<const HandPose> poses, double frameTimeSeconds);

struct BvhJoint {
  std::string name;              // "End Site" for end sites
  int parent = -1;               // index into joints
  Vec3f offset = Vec3f::Zero();
  std::vector<std::string> channels;  // e.g. Xposition, Zrotation
};
struct BvhFile {
  std::vector<BvhJoint> joints;  // in file order (parents first)
  double frameTime = 0.0;
  std::vector<std::vector<double>> frames;  // one value per channel, in joint order
};

// A general BVH reader: HIERARCHY with any channel orders, then MOTION. Errors name the
// source, the line and what was expected.
Result<BvhFile> parseBvh(std::string_view text, std::string_view sourceName);

// Rotation of a joint in one frame: the channels' rotations composed in file order
// (R = R_first * R_second * R_third, angles in degrees); its position channels, if any.
struct BvhJointMotion {
  Mat3f rotation = Mat3f::Identity();
  Vec3f position = Vec3f::Zero();
};
std::vector<BvhJointMotion> bvhFrameMotion(const BvhFile& file, std::size_t frame);

// The poses of a file written by formatBvh (joints found by name). Fails naming the joint
// that is missing.
Result<std::vector<HandPose>> bvhPoses(const HandModel& model, const BvhFile& file,
                                       std::string_view sourceName);

}  // namespace chromocap::exporting
