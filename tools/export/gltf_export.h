// glTF 2.0 binary (.glb) export with Debian's tinygltf: the glove as sixteen bone nodes
// (hand_rig.h), each with its triangles in one primitive per garment colour (a PBR material
// whose base colour is the colour's printed albedo in linear light), and the camera as a
// perspective camera node at the origin (vertical field of view from fy and the image height;
// glTF cannot express the principal point or distortion). Units are metres (glTF's).
//
// A posed export sets each node's translation and rotation to the pose. An animated export
// also adds one animation: per node a LINEAR rotation track (and the palm's translation) with
// a key per frame, so it plays in Blender and three.js without skinning.
#pragma once

#include "hand_rig.h"

#include "chromocap/camera.h"
#include "chromocap/status.h"

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace chromocap::exporting {

Result<std::vector<std::byte>> posedGlb(const HandRig& rig, const Garment& garment,
                                        const HandPose& pose, const CameraIntrinsics& camera);

// times[i] (seconds, strictly increasing) is the time of poses[i]; the nodes' static
// transforms are those of poses[0].
Result<std::vector<std::byte>> animatedGlb(const HandRig& rig, const Garment& garment,
                                           std::span<const HandPose> poses,
                                           std::span<const double> times,
                                           const CameraIntrinsics& camera);

// Reading back (tests, and a check of what was written): tinygltf's GLB loader, then the
// bone nodes' transforms turned into poses (poseFromLocalRotations). `pose` is the nodes'
// static pose; `animation` holds one pose per key of the file's first animation (empty if it
// has none) and `times` their times.
struct GlbContents {
  HandPose pose = HandPose::Zero();
  std::vector<HandPose> animation;
  std::vector<double> times;
  std::vector<Vec3f> worldVertices;  // every bone mesh's positions, posed by the static nodes, mm
  int cameras = 0;
  int materials = 0;
};
Result<GlbContents> readGlb(std::span<const std::byte> bytes, const HandModel& model,
                            const std::string& sourceName);

}  // namespace chromocap::exporting
