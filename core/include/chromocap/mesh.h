// The glove mesh: rigid segments (one bone per vertex), closed, with a patch id per triangle.
#pragma once

#include "chromocap/types.h"

#include <array>
#include <cstdint>
#include <vector>

namespace chromocap {

// Bones of the rigid-segment hand: the palm, then three phalanges per finger.
inline constexpr int kBoneCount = 1 + 3 * kFingerCount;
inline constexpr int kPalmBone = 0;
constexpr int fingerBone(int finger, int segment) { return 1 + 3 * finger + segment; }

struct Mesh {
  std::vector<Vec3f> vertices;                     // rest pose, hand frame, millimetres
  std::vector<Vec3f> normals;                      // rest pose, unit, outward
  std::vector<std::uint8_t> vertexBone;            // 0..kBoneCount-1
  std::vector<std::array<std::uint32_t, 3>> triangles;  // counter-clockwise seen from outside
  std::vector<std::uint8_t> trianglePatch;         // 1..kPatchCount
};

// A posed mesh in camera coordinates; buffers sized once from the Mesh and reused.
struct PosedMesh {
  std::vector<Vec3f> vertices;
  std::vector<Vec3f> normals;
};

}  // namespace chromocap
