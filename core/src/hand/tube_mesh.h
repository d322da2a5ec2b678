// Closed "tube" surfaces: a stack of vertex rings capped by two poles. Both the palm slab and
// the phalanx capsules are built this way, which makes watertightness hold by construction.
#pragma once

#include "chromocap/mesh.h"

#include <cstdint>

namespace chromocap::hand {

// Appends a closed surface to `mesh` with every vertex on `bone`: the bottom pole, `rings`
// rings of `segments` vertices, the top pole. `ringPoint(i, j)` is vertex j of ring i in a
// local frame where rings advance along +y from the bottom pole and j runs from +x toward +z;
// with that orientation the triangles come out counter-clockwise seen from outside. New
// triangles get patch 0 (the caller assigns patches). Returns the index of the first new
// triangle. Normals are left for computeVertexNormals().
template <typename RingPoint>
std::size_t appendTube(Mesh& mesh, std::uint8_t bone, int rings, int segments,
                       const Vec3f& bottomPole, const Vec3f& topPole, RingPoint&& ringPoint) {
  const auto first = static_cast<std::uint32_t>(mesh.vertices.size());
  const std::size_t firstTriangle = mesh.triangles.size();
  mesh.vertices.push_back(bottomPole);
  for (int i = 0; i < rings; ++i) {
    for (int j = 0; j < segments; ++j) mesh.vertices.push_back(ringPoint(i, j));
  }
  mesh.vertices.push_back(topPole);
  mesh.vertexBone.resize(mesh.vertices.size(), bone);

  const auto seg = static_cast<std::uint32_t>(segments);
  const auto at = [&](int i, int j) {
    return first + 1 + static_cast<std::uint32_t>(i) * seg + static_cast<std::uint32_t>(j) % seg;
  };
  const std::uint32_t top = first + 1 + static_cast<std::uint32_t>(rings) * seg;
  for (int j = 0; j < segments; ++j) {
    mesh.triangles.push_back({first, at(0, j), at(0, j + 1)});
    for (int i = 0; i + 1 < rings; ++i) {
      mesh.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      mesh.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
    mesh.triangles.push_back({top, at(rings - 1, j + 1), at(rings - 1, j)});
  }
  mesh.trianglePatch.resize(mesh.triangles.size(), 0);
  return firstTriangle;
}

// Area-weighted vertex normals from the triangles (outward because the triangles are CCW).
void computeVertexNormals(Mesh& mesh);

}  // namespace chromocap::hand
