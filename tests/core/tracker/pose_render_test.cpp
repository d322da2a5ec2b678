// PoseRender renders only the tracker's region (§5.3.3, §5.3.5): inside it the maps must be the
// bits a whole-frame render gives, outside it background, whatever the previous region was.
#include "tracker/pose_render.h"

#include "chromocap/pose_math.h"

#include <gtest/gtest.h>

#include "allocation_counter.h"

#include <cstdio>
#include <cstring>
#include <numbers>
#include <random>

namespace chromocap::tracking {
namespace {

constexpr float kDeg = std::numbers::pi_v<float> / 180.0f;

struct WholeFrame {
  explicit WholeFrame(const CameraIntrinsics& c) : ids(c.width, c.height), tris(c.width, c.height), depth(c.width, c.height) {}
  Image<std::uint8_t> ids;
  Image<std::int32_t> tris;
  Image<float> depth;
};

// A palm-side hand 450 mm away with curled fingers and a tilt, through a distorting lens.
struct Scene {
  HandModel model = HandModel::create();
  CameraIntrinsics camera;
  HandPose pose = HandModel::neutralPose();
  Scene() {
    camera.distortion = {-0.28, 0.09, 0.0012, -0.0009, -0.012};
    pose[dof::kTx] = -30.0f;
    pose[dof::kTy] = 40.0f;
    pose[dof::kTz] = 450.0f;
    for (int i = dof::kFirstFinger; i < kDofCount; ++i) {
      const auto k = static_cast<std::size_t>(i);
      pose[i] = 0.3f * model.lowerLimits()[k] + 0.35f * model.upperLimits()[k];
    }
    setPoseRotation(pose, Eigen::Quaternionf(Eigen::AngleAxisf(25.0f * kDeg, Vec3f(1, 2, 0).normalized())) *
                              poseRotation(pose));
    pose = model.clampToLimits(pose);
  }
  WholeFrame wholeFrame(const HandPose& q) const {
    WholeFrame w(camera);
    PosedMesh posed;
    model.pose(q, posed);
    Rasterizer r(camera.width, camera.height);
    EXPECT_EQ(r.render(model.mesh(), posed, camera, {w.ids.view(), w.tris.view(), w.depth.view()}), RenderStatus::kOk);
    return w;
  }
};

// Returns the glove pixels of the whole-frame render inside `region`.
int expectRegionRender(const PoseRender& render, const WholeFrame& whole, const ImageRegion& region,
                       bool geometry = true) {
  const PredictedRender p = render.predicted();
  int covered = 0, wrong = 0;
  for (int y = 0; y < whole.ids.height(); ++y) {
    for (int x = 0; x < whole.ids.width(); ++x) {
      const bool in = region.contains(x, y);
      covered += in && whole.ids.at(x, y) != kBackground ? 1 : 0;
      const std::uint8_t id = in ? whole.ids.at(x, y) : kBackground;
      bool same = p.patchIds.at(x, y) == id;
      if (geometry) {
        const std::int32_t t = in ? whole.tris.at(x, y) : kNoTriangle;
        const float d = in ? whole.depth.at(x, y) : 0.0f;
        same = same && p.triangles.at(x, y) == t && std::memcmp(&p.depth.at(x, y), &d, sizeof d) == 0;
      }
      wrong += same ? 0 : 1;
    }
  }
  EXPECT_EQ(wrong, 0) << "region " << region.x0 << "," << region.y0 << " " << region.x1 << "," << region.y1;
  return covered;
}

TEST(PoseRender, RegionRenderIsTheWholeFrameRenderInsideTheRegionAndBackgroundOutside) {
  const Scene s;
  const WholeFrame whole = s.wholeFrame(s.pose);
  PoseRender render(s.model, s.camera);
  // The whole frame; regions through the hand (cutting triangles on all four sides); one
  // reaching past the frame; the whole frame again (the previous region's clearing).
  const ImageRegion whole640 = ImageRegion::whole(640, 480);
  for (const ImageRegion& r : {whole640, ImageRegion{250, 170, 420, 330}, ImageRegion{301, 203, 357, 260},
                               ImageRegion{-40, 200, 330, 520}, ImageRegion{0, 0, 1, 1}, whole640}) {
    const int n = render.render(s.pose, r);
    EXPECT_EQ(n, expectRegionRender(render, whole, r.clippedTo(640, 480)));
  }
  EXPECT_GT(render.render(s.pose, whole640), 2000);  // the hand is well in view
}

TEST(PoseRender, PatchIdsOnlyKeepsTheLastGeometryAndClearsItsOwnPreviousRegion) {
  const Scene s;
  HandPose moved = s.pose;
  moved[dof::kTx] += 25.0f;
  moved[dof::finger(1, 0)] += 20.0f * kDeg;  // index MCP flexion
  moved = s.model.clampToLimits(moved);
  const WholeFrame a = s.wholeFrame(s.pose), b = s.wholeFrame(moved);
  PoseRender render(s.model, s.camera);
  const ImageRegion first{200, 150, 450, 350}, second{260, 160, 480, 400};
  render.render(s.pose, first);
  const PredictedRender before = render.predicted();
  std::vector<std::int32_t> tris;
  for (int y = 0; y < 480; ++y)
    for (int x = 0; x < 640; ++x) tris.push_back(before.triangles.at(x, y));
  render.render(moved, second, RenderMaps::kPatchIds);
  expectRegionRender(render, b, second, false);
  std::size_t i = 0, changed = 0;
  for (int y = 0; y < 480; ++y)
    for (int x = 0; x < 640; ++x) changed += render.predicted().triangles.at(x, y) != tris[i++] ? 1 : 0;
  EXPECT_EQ(changed, 0u);
  // A full render after it: the patch ids of `second` outside the new region are cleared too.
  render.render(s.pose, first);
  expectRegionRender(render, a, first);
}

// Every segment of the glove (palm slab, phalanx capsules) is a closed surface with outward
// faces, and the camera is outside all of them: the nearest surface along a ray is where it
// enters a segment, a front face. So culling the back faces (what PoseRender does) must leave
// every map as it is. Exact ties only arise on a silhouette edge shared by a front and a back
// face, where both interpolate the same two vertices: the depth is the same and the back face
// could only keep the pixel by being drawn first; the test counts those too.
TEST(PoseRender, CullingBackFacesChangesNoPixelOfRandomPoses) {
  const Scene s;
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  Rasterizer r(s.camera.width, s.camera.height);
  WholeFrame culled(s.camera), plain(s.camera);
  PosedMesh posed;
  long covered = 0, idsDiffer = 0, depthDiffer = 0, trianglesDiffer = 0, drawnPlain = 0, drawnCulled = 0;
  for (int i = 0; i < 60; ++i) {
    HandPose q = HandPose::Zero();
    q.segment<3>(0) = Vec3f(160 * u(rng) - 80, 120 * u(rng) - 60, 380 + 400 * u(rng));
    q.segment<3>(3) = Vec3f(u(rng) - 0.5f, u(rng) - 0.5f, u(rng) - 0.5f) * 6.0f;
    for (int d = dof::kFirstFinger; d < kDofCount; ++d) {
      const auto k = static_cast<std::size_t>(d);
      q[d] = s.model.lowerLimits()[k] + u(rng) * (s.model.upperLimits()[k] - s.model.lowerLimits()[k]);
    }
    s.model.pose(q, posed);
    ASSERT_EQ(r.render(s.model.mesh(), posed, s.camera, {plain.ids.view(), plain.tris.view(), plain.depth.view()}),
              RenderStatus::kOk);
    drawnPlain += r.stats().trianglesDrawn;
    covered += r.stats().pixelsCovered;
    ASSERT_EQ(r.render(s.model.mesh(), posed, s.camera, {culled.ids.view(), culled.tris.view(), culled.depth.view()},
                       {.cullBackFaces = true}),
              RenderStatus::kOk);
    drawnCulled += r.stats().trianglesDrawn;
    for (int y = 0; y < 480; ++y) {
      for (int x = 0; x < 640; ++x) {
        idsDiffer += plain.ids.at(x, y) != culled.ids.at(x, y) ? 1 : 0;
        trianglesDiffer += plain.tris.at(x, y) != culled.tris.at(x, y) ? 1 : 0;
        depthDiffer += std::memcmp(&plain.depth.at(x, y), &culled.depth.at(x, y), sizeof(float)) != 0 ? 1 : 0;
      }
    }
  }
  std::printf("covered %ld, drawn %ld -> %ld, differ: ids %ld triangles %ld depth %ld\n", covered, drawnPlain,
              drawnCulled, idsDiffer, trianglesDiffer, depthDiffer);
  EXPECT_GT(covered, 60 * 2000);
  EXPECT_LT(drawnCulled, 0.6 * static_cast<double>(drawnPlain));  // about half the faces are back faces
  EXPECT_EQ(idsDiffer, 0);
  EXPECT_EQ(depthDiffer, 0);
  EXPECT_EQ(trianglesDiffer, 0);
}

TEST(PoseRender, RenderDoesNotAllocate) {
  const Scene s;
  PoseRender render(s.model, s.camera);
  render.render(s.pose, {100, 100, 500, 400});
  const long before = testing::allocationCount();
  const int n = render.render(s.pose, {150, 120, 470, 380}) + render.render(s.pose, {150, 120, 470, 380}, RenderMaps::kPatchIds);
  EXPECT_EQ(testing::allocationCount(), before);
  EXPECT_GT(n, 0);
}

}  // namespace
}  // namespace chromocap::tracking
