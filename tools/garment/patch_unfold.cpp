#include "patch_unfold.h"

#include "chromocap/patch_layout.h"

#include <cmath>
#include <map>
#include <utility>

namespace chromocap::garment {
namespace {

int fingerOfPatch(int patch) { return (patch - 1) / 2; }  // patches 1..10

Vec2d unrollVertex(const FingerChain& chain, const Vec3f& v) {
  const Vec3f local = chain.restFrame.transpose() * (v - chain.base);
  const double theta = std::atan2(double(local.x()), double(local.z()));  // 0 on the back
  const double rho = std::hypot(double(local.x()), double(local.z()));
  return {theta * rho, double(local.y())};
}

}  // namespace

std::array<FlatPatch, kPatchCount> unfoldPatches(const HandModel& model) {
  const Mesh& mesh = model.mesh();
  std::array<FlatPatch, kPatchCount> out;
  for (int p = 0; p < kPatchCount; ++p) out[static_cast<std::size_t>(p)].patch = p + 1;
  std::array<std::map<std::pair<std::uint32_t, std::uint32_t>, int>, kPatchCount> edgeUse;
  std::array<std::map<std::pair<std::uint32_t, std::uint32_t>, std::array<Vec2d, 2>>, kPatchCount> edgeAt;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const int patch = mesh.trianglePatch[t];
    FlatPatch& fp = out[static_cast<std::size_t>(patch - 1)];
    std::array<Vec2d, 3> tri;
    const auto& ids = mesh.triangles[t];
    if (patch <= 10) {
      const FingerChain& chain = model.finger(fingerOfPatch(patch));
      double thetas[3];
      for (int k = 0; k < 3; ++k) {
        tri[static_cast<std::size_t>(k)] = unrollVertex(chain, mesh.vertices[ids[static_cast<std::size_t>(k)]]);
        const Vec3f local = chain.restFrame.transpose() * (mesh.vertices[ids[static_cast<std::size_t>(k)]] - chain.base);
        thetas[k] = std::atan2(double(local.x()), double(local.z()));
      }
      // A triangle across the cut (theta = +-pi): move its negative side round by a turn.
      const double lo = std::min({thetas[0], thetas[1], thetas[2]}), hi = std::max({thetas[0], thetas[1], thetas[2]});
      if (hi - lo > M_PI)
        for (int k = 0; k < 3; ++k)
          if (thetas[k] < 0) {
            const Vec3f local = chain.restFrame.transpose() * (mesh.vertices[ids[static_cast<std::size_t>(k)]] - chain.base);
            tri[static_cast<std::size_t>(k)].x() += 2 * M_PI * std::hypot(double(local.x()), double(local.z()));
          }
    } else {
      const bool palmSide = patch::isPalmSide(patch);
      for (int k = 0; k < 3; ++k) {
        const Vec3f& v = mesh.vertices[ids[static_cast<std::size_t>(k)]];
        tri[static_cast<std::size_t>(k)] = Vec2d(palmSide ? -double(v.x()) : double(v.x()), double(v.y()));
      }
    }
    fp.triangles.push_back(tri);
    for (int k = 0; k < 3; ++k) {
      std::uint32_t a = ids[static_cast<std::size_t>(k)], b = ids[static_cast<std::size_t>((k + 1) % 3)];
      std::array<Vec2d, 2> e = {tri[static_cast<std::size_t>(k)], tri[static_cast<std::size_t>((k + 1) % 3)]};
      if (a > b) std::swap(a, b);
      ++edgeUse[static_cast<std::size_t>(patch - 1)][{a, b}];
      edgeAt[static_cast<std::size_t>(patch - 1)][{a, b}] = e;
    }
  }
  for (int p = 0; p < kPatchCount; ++p) {
    FlatPatch& fp = out[static_cast<std::size_t>(p)];
    for (const auto& [edge, uses] : edgeUse[static_cast<std::size_t>(p)])
      if (uses == 1) fp.outline.push_back(edgeAt[static_cast<std::size_t>(p)][edge]);
    bool first = true;
    for (const auto& tri : fp.triangles)
      for (const Vec2d& v : tri) {
        fp.min = first ? v : fp.min.cwiseMin(v);
        fp.max = first ? v : fp.max.cwiseMax(v);
        first = false;
      }
  }
  return out;
}

}  // namespace chromocap::garment
