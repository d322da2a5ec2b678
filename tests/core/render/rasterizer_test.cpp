#include "chromocap/rasterizer.h"

#include <gtest/gtest.h>

#include "allocation_counter.h"

#include <array>
#include <cstdlib>
#include <cstring>
#include <utility>
#include <vector>


namespace chromocap {
namespace {

// With f = 100 px, the principal point on a pixel centre and z = 100 mm, a camera-frame
// millimetre is exactly one pixel: vertex (x, y, 100) projects to (320 + x, 240 + y).
CameraIntrinsics unitCamera(int width = 640, int height = 480) {
  CameraIntrinsics c;
  c.width = width;
  c.height = height;
  c.fx = c.fy = 100.0;
  c.cx = 320.0;
  c.cy = 240.0;
  return c;
}

Vec3f atPixel(float u, float v, float z = 100.0f) {
  return {(u - 320.0f) * z / 100.0f, (v - 240.0f) * z / 100.0f, z};
}

struct Scene {
  Mesh mesh;
  PosedMesh posed;
  std::uint32_t add(const Vec3f& p) {
    mesh.vertices.push_back(p);
    mesh.normals.push_back(Vec3f(0, 0, -1));
    mesh.vertexBone.push_back(0);
    posed.vertices.push_back(p);
    posed.normals.push_back(Vec3f(0, 0, -1));
    return static_cast<std::uint32_t>(mesh.vertices.size() - 1);
  }
  // Counter-clockwise seen from the camera side (the outside of a surface facing the camera).
  void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint8_t patch) {
    mesh.triangles.push_back({a, b, c});
    mesh.trianglePatch.push_back(patch);
  }
  // An axis-aligned rectangle in pixels [u0,u1] x [v0,v1] at depth z, facing the camera.
  void rectangle(float u0, float v0, float u1, float v1, std::uint8_t patch, float z = 100.0f) {
    const auto a = add(atPixel(u0, v0, z)), b = add(atPixel(u0, v1, z));
    const auto c = add(atPixel(u1, v1, z)), d = add(atPixel(u1, v0, z));
    triangle(a, b, c, patch);
    triangle(a, c, d, patch);
  }
};

struct Maps {
  explicit Maps(const CameraIntrinsics& c)
      : ids(c.width, c.height), tris(c.width, c.height), depth(c.width, c.height) {}
  RenderTargets targets() { return {ids.view(), tris.view(), depth.view()}; }
  Image<std::uint8_t> ids;
  Image<std::int32_t> tris;
  Image<float> depth;
};

struct Box {
  int count = 0, x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
};
Box coverage(const Image<std::uint8_t>& ids, std::uint8_t id) {
  Box b;
  for (int y = 0; y < ids.height(); ++y) {
    for (int x = 0; x < ids.width(); ++x) {
      if (ids.at(x, y) != id) continue;
      ++b.count;
      b.x0 = std::min(b.x0, x), b.y0 = std::min(b.y0, y);
      b.x1 = std::max(b.x1, x), b.y1 = std::max(b.y1, y);
    }
  }
  return b;
}

TEST(Rasterizer, SquareOnPixelCentresCoversTopLeftHalfOpenRange) {
  // Corners on pixel centres: the top and left edges are in, the bottom and right edges out, so
  // [10, 20) x [10, 20) is exactly 100 pixels — abutting squares tile without overlap.
  const CameraIntrinsics cam = unitCamera();
  Scene s;
  s.rectangle(10, 10, 20, 20, 3);
  Rasterizer r(640, 480);
  Maps m(cam);
  ASSERT_EQ(r.render(s.mesh, s.posed, cam, m.targets()), RenderStatus::kOk);
  const Box b = coverage(m.ids, 3);
  EXPECT_EQ(b.count, 100);
  EXPECT_EQ(b.x0, 10);
  EXPECT_EQ(b.y0, 10);
  EXPECT_EQ(b.x1, 19);
  EXPECT_EQ(b.y1, 19);
  EXPECT_EQ(coverage(m.ids, kBackground).count, 640 * 480 - 100);
  EXPECT_EQ(r.stats().pixelsCovered, 100);
}

TEST(Rasterizer, SquareOffPixelCentresCoversCentresInside) {
  const CameraIntrinsics cam = unitCamera();
  Scene s;
  s.rectangle(10.3f, 20.6f, 30.3f, 25.6f, 1);  // centres 11..30 x 21..25
  Rasterizer r(640, 480);
  Maps m(cam);
  ASSERT_EQ(r.render(s.mesh, s.posed, cam, m.targets()), RenderStatus::kOk);
  const Box b = coverage(m.ids, 1);
  EXPECT_EQ(b.count, 20 * 5);
  EXPECT_EQ(b.x0, 11);
  EXPECT_EQ(b.x1, 30);
  EXPECT_EQ(b.y0, 21);
  EXPECT_EQ(b.y1, 25);
}

// A square tiled by many small triangles with shared, jittered vertices, edges in every
// direction and many pixel centres exactly on edges. Each triangle is rendered alone and the
// coverage accumulated: every pixel centre inside the square must be hit exactly once.
TEST(Rasterizer, TiledSquareCoversEveryPixelExactlyOnce) {
  const CameraIntrinsics cam = unitCamera(96, 96);
  constexpr int kCells = 12;
  constexpr float kCell = 5.0f, kOrigin = -30.0f;  // pixels 290 .. 350 in unitCamera coordinates
  Scene tiled;
  std::uint32_t seed = 12345;
  const auto jitter = [&]() {
    seed = seed * 1664525u + 1013904223u;
    return static_cast<float>((seed >> 8) % 9) * 0.5f - 2.0f;  // half-pixel steps: on centres
  };
  std::vector<std::uint32_t> grid;
  for (int j = 0; j <= kCells; ++j) {
    for (int i = 0; i <= kCells; ++i) {
      const bool border = i == 0 || j == 0 || i == kCells || j == kCells;
      const float u = 48.0f + kOrigin + kCell * i + (border ? 0.0f : jitter() * 0.5f);
      const float v = 48.0f + kOrigin + kCell * j + (border ? 0.0f : jitter() * 0.5f);
      // unitCamera(96,96) has cx = 320: shift so the projection lands at (u, v).
      grid.push_back(tiled.add(atPixel(u + 272.0f, v + 192.0f)));
    }
  }
  CameraIntrinsics small = cam;
  small.cx = 48.0;  // vertices were placed for cx = 320; move the image so they land at (u, v)
  small.cy = 48.0;
  for (int j = 0; j < kCells; ++j) {
    for (int i = 0; i < kCells; ++i) {
      const auto a = grid[static_cast<std::size_t>(j * (kCells + 1) + i)];
      const auto b = grid[static_cast<std::size_t>((j + 1) * (kCells + 1) + i)];
      const auto c = grid[static_cast<std::size_t>((j + 1) * (kCells + 1) + i + 1)];
      const auto d = grid[static_cast<std::size_t>(j * (kCells + 1) + i + 1)];
      if ((i + j) % 2 == 0) {
        tiled.triangle(a, b, c, 1), tiled.triangle(a, c, d, 1);
      } else {
        tiled.triangle(a, b, d, 1), tiled.triangle(b, c, d, 1);
      }
    }
  }
  Rasterizer r(96, 96);
  Image<std::int32_t> tris(96, 96);
  Image<int> hits(96, 96, 0);
  for (std::size_t t = 0; t < tiled.mesh.triangles.size(); ++t) {
    Scene one;
    one.mesh = tiled.mesh;
    one.posed = tiled.posed;
    one.mesh.triangles = {tiled.mesh.triangles[t]};
    one.mesh.trianglePatch = {1};
    ASSERT_EQ(r.render(one.mesh, one.posed, small, {{}, tris.view(), {}}), RenderStatus::kOk);
    for (int y = 0; y < 96; ++y)
      for (int x = 0; x < 96; ++x) hits.at(x, y) += tris.at(x, y) == 0 ? 1 : 0;
  }
  // The square spans [18, 78) on both axes (top-left rule on its outer edges).
  int wrong = 0;
  for (int y = 0; y < 96; ++y) {
    for (int x = 0; x < 96; ++x) {
      const bool inside = x >= 18 && x < 78 && y >= 18 && y < 78;
      if (hits.at(x, y) != (inside ? 1 : 0)) {
        ++wrong;
        ADD_FAILURE() << "pixel " << x << "," << y << " hit " << hits.at(x, y) << " times";
        if (wrong > 10) return;
      }
    }
  }
  // Rendered all at once, the triangle map also covers exactly the square.
  ASSERT_EQ(r.render(tiled.mesh, tiled.posed, small, {{}, tris.view(), {}}), RenderStatus::kOk);
  EXPECT_EQ(r.stats().pixelsCovered, 60 * 60);
}

TEST(Rasterizer, NearerTriangleWinsRegardlessOfDrawOrder) {
  const CameraIntrinsics cam = unitCamera();
  for (bool nearFirst : {true, false}) {
    Scene s;
    if (nearFirst) s.rectangle(100, 100, 140, 140, 7, 150.0f);
    s.rectangle(90, 90, 150, 150, 2, 400.0f);  // larger on screen, farther away
    if (!nearFirst) s.rectangle(100, 100, 140, 140, 7, 150.0f);
    Rasterizer r(640, 480);
    Maps m(cam);
    ASSERT_EQ(r.render(s.mesh, s.posed, cam, m.targets()), RenderStatus::kOk);
    EXPECT_EQ(coverage(m.ids, 7).count, 40 * 40) << nearFirst;
    EXPECT_EQ(coverage(m.ids, 2).count, 60 * 60 - 40 * 40) << nearFirst;
    EXPECT_NEAR(m.depth.at(120, 120), 150.0f, 1e-3f);
    EXPECT_NEAR(m.depth.at(95, 95), 400.0f, 1e-2f);
    EXPECT_EQ(m.depth.at(10, 10), 0.0f);
    EXPECT_EQ(m.tris.at(10, 10), kNoTriangle);
  }
}

TEST(Rasterizer, DepthIsPerspectiveCorrectOnATiltedPlane) {
  // Plane z = 300 + 0.8 x (mm): screen-space-linear z would be wrong by several mm here.
  const CameraIntrinsics cam = unitCamera();
  const auto onPlane = [](float u, float v) {
    // Ray through pixel (u, v): (x, y, z) = t * ((u-320)/100, (v-240)/100, 1), z = 300 + 0.8 x.
    const float dx = (u - 320.0f) / 100.0f, dy = (v - 240.0f) / 100.0f;
    const float t = 300.0f / (1.0f - 0.8f * dx);
    return Vec3f(t * dx, t * dy, t);
  };
  Scene s;
  const auto a = s.add(onPlane(200, 150)), b = s.add(onPlane(200, 330));
  const auto c = s.add(onPlane(440, 330)), d = s.add(onPlane(440, 150));
  s.triangle(a, b, c, 1);
  s.triangle(a, c, d, 1);
  Rasterizer r(640, 480);
  Maps m(cam);
  ASSERT_EQ(r.render(s.mesh, s.posed, cam, m.targets()), RenderStatus::kOk);
  for (int u : {210, 260, 320, 390, 430}) {
    for (int v : {160, 240, 320}) {
      EXPECT_NEAR(m.depth.at(u, v), onPlane(static_cast<float>(u), static_cast<float>(v)).z(), 0.05f)
          << u << "," << v;
    }
  }
}

TEST(Rasterizer, TrianglesCrossingTheNearPlaneAreDropped) {
  const CameraIntrinsics cam = unitCamera();
  for (float z : {0.5f, -20.0f, 2.0f}) {
    Scene s;
    const auto a = s.add(atPixel(100, 100)), b = s.add(atPixel(100, 200));
    const auto c = s.add(Vec3f(0.0f, 0.0f, z));
    s.triangle(a, b, c, 4);
    Rasterizer r(640, 480);
    Maps m(cam);
    ASSERT_EQ(r.render(s.mesh, s.posed, cam, m.targets()), RenderStatus::kOk);
    EXPECT_EQ(coverage(m.ids, 4).count > 0, z >= kNearPlaneMm) << z;
  }
}

TEST(Rasterizer, ScaledIntrinsicsRenderTheSameShapeAtLowerResolution) {
  const CameraIntrinsics cam = unitCamera();
  Scene s;
  s.rectangle(100, 60, 300, 180, 5);
  Rasterizer r(640, 480);
  Maps full(cam);
  ASSERT_EQ(r.render(s.mesh, s.posed, cam, full.targets()), RenderStatus::kOk);
  const CameraIntrinsics quarter = cam.scaled(160, 120);
  Maps small(quarter);
  ASSERT_EQ(r.render(s.mesh, s.posed, quarter, small.targets()), RenderStatus::kOk);
  EXPECT_EQ(coverage(full.ids, 5).count, 200 * 120);
  EXPECT_EQ(coverage(small.ids, 5).count, 50 * 30);
  std::array<Vec2f, 5> cf{}, cs{};
  std::array<std::uint32_t, 5> nf{}, ns{};
  computeIdCentroids(std::as_const(full.ids).view(), 5, cf, nf);
  computeIdCentroids(std::as_const(small.ids).view(), 5, cs, ns);
  // Pixel-centre convention: small = (full + 0.5) / 4 - 0.5.
  EXPECT_NEAR(cs[4].x(), (cf[4].x() + 0.5f) / 4.0f - 0.5f, 1e-3f);
  EXPECT_NEAR(cs[4].y(), (cf[4].y() + 0.5f) / 4.0f - 0.5f, 1e-3f);
}

TEST(Rasterizer, ProjectsVerticesWithTheCamerasDistortion) {
  CameraIntrinsics cam;  // 640x480, f = 600
  cam.distortion = {-0.25, 0.1, 0.002, -0.001, 0.0};
  Scene s;
  const std::array<Vec3f, 4> corners{Vec3f(80, 40, 400), Vec3f(80, 110, 400), Vec3f(150, 110, 400), Vec3f(150, 40, 400)};
  std::array<std::uint32_t, 4> v{};
  for (int i = 0; i < 4; ++i) v[static_cast<std::size_t>(i)] = s.add(corners[static_cast<std::size_t>(i)]);
  s.triangle(v[0], v[1], v[2], 1);
  s.triangle(v[0], v[2], v[3], 1);
  Rasterizer r(640, 480);
  Maps m(cam);
  ASSERT_EQ(r.render(s.mesh, s.posed, cam, m.targets()), RenderStatus::kOk);
  double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
  for (const Vec3f& c : corners) {
    const Vec2d p = cam.project(c.cast<double>());
    x0 = std::min(x0, p.x()), y0 = std::min(y0, p.y()), x1 = std::max(x1, p.x()), y1 = std::max(y1, p.y());
  }
  const Box b = coverage(m.ids, 1);
  EXPECT_NEAR(b.x0, x0, 1.0);
  EXPECT_NEAR(b.y0, y0, 1.0);
  EXPECT_NEAR(b.x1, x1, 1.0);
  EXPECT_NEAR(b.y1, y1, 1.0);
  // The undistorted projection would be visibly elsewhere: the test sees the distortion.
  EXPECT_GT(std::abs(600.0 * 150.0 / 400.0 + cam.cx - x1), 3.0);
}

// With strong barrel distortion the polynomial folds back: points far outside the view would
// project into the image on the opposite side. Such triangles must not be drawn.
TEST(Rasterizer, DropsTrianglesWhereTheDistortionFoldsBack) {
  CameraIntrinsics cam;
  cam.fx = cam.fy = 300.0;
  cam.distortion = {-0.4, 0.0, 0.0, 0.0, 0.0};
  Scene s;
  const auto a = s.add(Vec3f(1.8f, 0.0f, 1.0f) * 300.0f), b = s.add(Vec3f(2.0f, 0.1f, 1.0f) * 300.0f);
  const auto c = s.add(Vec3f(2.0f, -0.1f, 1.0f) * 300.0f);
  s.triangle(a, b, c, 1);
  const Vec2d folded = cam.project(Vec3d(540, 0, 300));
  ASSERT_GT(folded.x(), 0.0);  // the naive projection lands inside the image
  ASSERT_LT(folded.x(), 640.0);
  Rasterizer r(640, 480);
  Maps m(cam);
  ASSERT_EQ(r.render(s.mesh, s.posed, cam, m.targets()), RenderStatus::kOk);
  EXPECT_EQ(coverage(m.ids, 1).count, 0);
  EXPECT_EQ(r.stats().trianglesDrawn, 0);
}

TEST(Rasterizer, RejectsBadTargetsAndOversizedInput) {
  const CameraIntrinsics cam = unitCamera();
  Scene s;
  s.rectangle(10, 10, 20, 20, 1);
  Image<std::uint8_t> wrong(320, 240);
  Rasterizer r(640, 480, 3);
  Maps m(cam);
  EXPECT_EQ(r.render(s.mesh, s.posed, cam, {wrong.view(), {}, {}}), RenderStatus::kBadTarget);
  EXPECT_EQ(r.render(s.mesh, s.posed, cam, m.targets()), RenderStatus::kTooManyVertices);
  Rasterizer big(640, 480);
  EXPECT_EQ(big.render(s.mesh, s.posed, unitCamera(1280, 720), {}), RenderStatus::kTooLarge);
  PosedMesh shorter = s.posed;
  shorter.vertices.pop_back();
  EXPECT_EQ(big.render(s.mesh, shorter, cam, m.targets()), RenderStatus::kMeshMismatch);
}

TEST(Rasterizer, BackFaceCullingIsOptional) {
  const CameraIntrinsics cam = unitCamera();
  Scene s;
  const auto a = s.add(atPixel(10, 10)), b = s.add(atPixel(10, 40)), c = s.add(atPixel(40, 40));
  s.triangle(a, c, b, 6);  // clockwise from the camera: its back faces us
  Rasterizer r(640, 480);
  Maps m(cam);
  ASSERT_EQ(r.render(s.mesh, s.posed, cam, m.targets()), RenderStatus::kOk);
  EXPECT_GT(coverage(m.ids, 6).count, 0);
  ASSERT_EQ(r.render(s.mesh, s.posed, cam, m.targets(), {.cullBackFaces = true}), RenderStatus::kOk);
  EXPECT_EQ(coverage(m.ids, 6).count, 0);
}

TEST(Rasterizer, ARenderClearsWhatThePreviousRenderDrew) {
  const CameraIntrinsics cam = unitCamera();
  Scene first, second;
  first.rectangle(10, 10, 60, 60, 1, 120.0f);
  second.rectangle(40, 40, 50, 50, 2, 500.0f);  // farther than the first: must still show
  Rasterizer r(640, 480);
  Maps m(cam);
  ASSERT_EQ(r.render(first.mesh, first.posed, cam, m.targets()), RenderStatus::kOk);
  ASSERT_EQ(r.render(second.mesh, second.posed, cam, m.targets()), RenderStatus::kOk);
  EXPECT_EQ(coverage(m.ids, 1).count, 0);
  EXPECT_EQ(coverage(m.ids, 2).count, 100);
}

TEST(Rasterizer, RenderDoesNotAllocate) {
  const CameraIntrinsics cam = unitCamera();
  Scene s;
  for (int i = 0; i < 50; ++i) s.rectangle(5.0f * i, 3.0f * i, 5.0f * i + 40, 3.0f * i + 30, 1);
  Rasterizer r(640, 480);
  Maps m(cam);
  const long before = testing::allocationCount();
  const RenderStatus status = r.render(s.mesh, s.posed, cam, m.targets());
  const long after = testing::allocationCount();
  ASSERT_EQ(status, RenderStatus::kOk);
  EXPECT_EQ(after, before);
}

// Viewport renders against a whole-frame render of the same scene: inside the viewport every
// pixel of every map is the same bits; outside it nothing is written.
void expectViewportMatchesWholeFrame(const Scene& s, const CameraIntrinsics& cam,
                                     const ImageRegion& viewport) {
  Rasterizer r(cam.width, cam.height);
  Maps whole(cam);
  ASSERT_EQ(r.render(s.mesh, s.posed, cam, whole.targets()), RenderStatus::kOk);
  const int drawn = r.stats().trianglesDrawn;
  Maps part(cam);
  part.ids.fill(0xAB);
  part.tris.fill(-7);
  part.depth.fill(-3.0f);
  ASSERT_EQ(r.render(s.mesh, s.posed, cam, part.targets(), {.viewport = viewport}), RenderStatus::kOk);
  EXPECT_EQ(r.stats().trianglesDrawn, drawn);
  const ImageRegion v = viewport.clippedTo(cam.width, cam.height);
  int covered = 0, differ = 0;
  for (int y = 0; y < cam.height; ++y) {
    for (int x = 0; x < cam.width; ++x) {
      if (v.contains(x, y)) {
        covered += whole.tris.at(x, y) != kNoTriangle ? 1 : 0;
        const bool same = part.ids.at(x, y) == whole.ids.at(x, y) &&
                          part.tris.at(x, y) == whole.tris.at(x, y) &&
                          std::memcmp(&part.depth.at(x, y), &whole.depth.at(x, y), sizeof(float)) == 0;
        differ += same ? 0 : 1;
      } else {
        differ += part.ids.at(x, y) == 0xAB && part.tris.at(x, y) == -7 && part.depth.at(x, y) == -3.0f ? 0 : 1;
      }
    }
  }
  EXPECT_EQ(differ, 0) << v.x0 << "," << v.y0 << " " << v.x1 << "," << v.y1;
  EXPECT_EQ(r.stats().pixelsCovered, covered);
}

TEST(Rasterizer, ViewportRenderIsTheWholeFrameRenderInsideItAndTouchesNothingElse) {
  const CameraIntrinsics cam = unitCamera();
  Scene s;
  // A tilted plane (1/z varies along x, so a wrong start of the 1/z steps shows in the depth
  // bits), overlapping rectangles at other depths and a thin sliver.
  const auto a = s.add(Vec3f(-200, -150, 150)), b = s.add(Vec3f(-180, 160, 400));
  const auto c = s.add(Vec3f(210, 140, 260)), d = s.add(Vec3f(190, -170, 120));
  s.triangle(a, b, c, 1);
  s.triangle(a, c, d, 2);
  s.rectangle(100, 100, 400, 300, 3, 180.0f);
  s.rectangle(250, 50, 270, 420, 4, 90.0f);
  const auto e = s.add(atPixel(10.3f, 470.2f)), f = s.add(atPixel(630.6f, 471.1f));
  const auto g = s.add(atPixel(631.1f, 473.9f, 120.0f));
  s.triangle(e, f, g, 5);
  for (const ImageRegion& v : {ImageRegion{0, 0, 640, 480}, ImageRegion{137, 91, 389, 333},
                               ImageRegion{255, 0, 256, 480}, ImageRegion{-50, -20, 100, 90},
                               ImageRegion{600, 400, 700, 500}, ImageRegion{1, 469, 639, 475}}) {
    expectViewportMatchesWholeFrame(s, cam, v);
  }
}

TEST(Rasterizer, EmptyViewportMeansTheWholeFrameAndOneOutsideItDrawsNothing) {
  const CameraIntrinsics cam = unitCamera();
  Scene s;
  s.rectangle(10, 10, 20, 20, 3);
  Rasterizer r(640, 480);
  Maps m(cam);
  ASSERT_EQ(r.render(s.mesh, s.posed, cam, m.targets(), {.viewport = {}}), RenderStatus::kOk);
  EXPECT_EQ(coverage(m.ids, 3).count, 100);
  m.ids.fill(9);
  ASSERT_EQ(r.render(s.mesh, s.posed, cam, m.targets(), {.viewport = {700, 0, 800, 100}}), RenderStatus::kOk);
  EXPECT_EQ(coverage(m.ids, 9).count, 640 * 480);
  EXPECT_EQ(r.stats().pixelsCovered, 0);
}

TEST(Rasterizer, AViewportRenderClearsWhatThePreviousRenderDrewInsideIt) {
  const CameraIntrinsics cam = unitCamera();
  Scene first, second;
  first.rectangle(10, 10, 60, 60, 1, 120.0f);
  second.rectangle(40, 40, 50, 50, 2, 500.0f);
  Rasterizer r(640, 480);
  Maps m(cam);
  ASSERT_EQ(r.render(first.mesh, first.posed, cam, m.targets()), RenderStatus::kOk);
  ASSERT_EQ(r.render(second.mesh, second.posed, cam, m.targets(), {.viewport = {30, 0, 640, 480}}),
            RenderStatus::kOk);
  EXPECT_EQ(coverage(m.ids, 2).count, 100);
  EXPECT_EQ(coverage(m.ids, 1).count, 20 * 50);  // x 10..29 was outside the viewport
}

TEST(IdMaps, CentroidOfARenderedRectangle) {
  const CameraIntrinsics cam = unitCamera();
  Scene s;
  s.rectangle(10, 20, 30, 25, 9);
  Rasterizer r(640, 480);
  Maps m(cam);
  ASSERT_EQ(r.render(s.mesh, s.posed, cam, m.targets()), RenderStatus::kOk);
  const PatchCentroids pc = computePatchCentroids(std::as_const(m.ids).view());
  EXPECT_EQ(pc.pixelCount[8], 100);
  EXPECT_FLOAT_EQ(pc.position[8].x(), 19.5f);
  EXPECT_FLOAT_EQ(pc.position[8].y(), 22.0f);
  EXPECT_EQ(pc.pixelCount[0], 0);
}

TEST(IdMaps, RemapTurnsPatchIdsIntoColourIdsAndKeepsBackground) {
  Image<std::uint8_t> ids(4, 2);
  const std::array<std::uint8_t, 8> in{0, 1, 2, 20, 21, 255, 11, 0};
  for (int i = 0; i < 8; ++i) ids.at(i % 4, i / 4) = in[static_cast<std::size_t>(i)];
  std::array<std::uint8_t, kPatchCount + 1> table{};
  table[0] = 7;  // ignored: background stays background
  for (int p = 1; p <= kPatchCount; ++p) table[static_cast<std::size_t>(p)] = static_cast<std::uint8_t>((p - 1) % 10 + 1);
  remapIds(ids.view(), table);
  const std::array<std::uint8_t, 8> expected{0, 1, 2, 10, 0, 0, 1, 0};
  for (int i = 0; i < 8; ++i) EXPECT_EQ(ids.at(i % 4, i / 4), expected[static_cast<std::size_t>(i)]) << i;
}

}  // namespace
}  // namespace chromocap
