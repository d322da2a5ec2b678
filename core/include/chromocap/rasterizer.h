// A z-buffered triangle rasterizer for id maps (§4.1: every database entry is indexed by a
// rasterized id map; §5.3.3: the tracker rasterizes its blended pose estimate at run time).
//
// Contract:
// - Pixel centres sit at integer coordinates (pixel (0,0) covers [-0.5, 0.5]^2), the same
//   convention as CameraIntrinsics. A pixel belongs to a triangle when its centre is inside;
//   centres exactly on an edge follow the top-left rule, so two triangles sharing an edge
//   neither both cover nor both miss a pixel on it (no cracks, no double coverage).
// - Vertices are projected with camera.project() (with distortion); edges between projected
//   vertices are straight. Vertex positions snap to 1/256 pixel (fixed point), so edge tests
//   are exact integer arithmetic.
// - Depth: 1/z is interpolated across the triangle (perspective-correct); the nearest surface
//   wins, independent of draw order (on exact ties, the first drawn triangle keeps the pixel).
// - Triangles with any vertex nearer than kNearPlaneMm, or far outside the field of view
//   (where the distortion polynomial folds back), are dropped rather than clipped: the glove's
//   triangles are a few millimetres across, so this only ever removes slivers at the border.
// - Back-face culling is off by default, so that any mesh renders as drawn. For a mesh made of
//   closed, outward-facing pieces seen from outside all of them (the glove: each rigid segment
//   is closed, and segments interpenetrate only at the joints) culling changes no pixel, since
//   a ray meets an entering (front) face first; the tracker culls (tracking::PoseRender).
// - A viewport (RenderOptions::viewport) limits the work to a rectangle of the frame: only its
//   pixels are rasterized, depth-resolved and written, and each of them gets exactly the value
//   a whole-frame render gives it (the edge functions are exact integers and the 1/z steps are
//   replayed from the frame's own start column, so no bit differs). Pixels of the targets
//   outside the viewport are left as they were. The tracker renders its estimates this way,
//   in the region it classified (§5.3.3), at a fraction of a whole frame's cost.
// - render() allocates nothing. All buffers are sized by the constructor.
#pragma once

#include "chromocap/camera.h"
#include "chromocap/image.h"
#include "chromocap/mesh.h"
#include "chromocap/tiny_image.h"
#include "chromocap/types.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace chromocap {

inline constexpr float kNearPlaneMm = 1.0f;
inline constexpr std::int32_t kNoTriangle = -1;

// Where render() writes. Each non-empty view must be exactly camera.width x camera.height;
// empty views are skipped. Every pixel of a non-empty view inside the viewport (the whole view
// by default) is written (cleared first); the others are not touched.
struct RenderTargets {
  IdImageView patchIds{};               // kBackground or mesh.trianglePatch of the visible triangle
  ImageView<std::int32_t> triangles{};  // kNoTriangle or the index of the visible triangle
  ImageView<float> depth{};             // camera-frame z (mm) of the visible surface, 0 = background
};

struct RenderOptions {
  bool cullBackFaces = false;  // drop triangles that are clockwise on screen (seen from inside)
  // Render only these pixels (clipped to the frame); empty (the default): the whole frame.
  ImageRegion viewport{};
};

enum class RenderStatus {
  kOk,
  kBadTarget,        // a non-empty view whose size differs from the camera's
  kTooLarge,         // camera larger than the constructor's maximum size
  kTooManyVertices,  // mesh larger than the constructor's vertex capacity
  kMeshMismatch,     // posed vertex count differs from the mesh, or a patch/triangle count mismatch
};

const char* toString(RenderStatus status);

struct RenderStats {
  int trianglesDrawn = 0;   // passed near-plane, field-of-view and culling tests
  int pixelsCovered = 0;    // pixels of the viewport with a triangle after depth resolution
};

class Rasterizer {
 public:
  // Sizes the depth buffer for cameras up to maxWidth x maxHeight and the projected-vertex
  // buffer for meshes up to maxVertices vertices.
  explicit Rasterizer(int maxWidth, int maxHeight, int maxVertices = 16384);

  // Renders `posed` (camera frame, mm) with the topology and patch ids of `mesh`. To render at a
  // lower resolution pass camera.scaled(w, h) and targets of that size.
  RenderStatus render(const Mesh& mesh, const PosedMesh& posed, const CameraIntrinsics& camera,
                      const RenderTargets& targets, const RenderOptions& options = {});

  // Statistics of the last successful render().
  const RenderStats& stats() const { return stats_; }

  int maxWidth() const { return maxWidth_; }
  int maxHeight() const { return maxHeight_; }

 private:
  struct ScreenVertex {
    std::int32_t x = 0, y = 0;  // pixels, 8 fractional bits
    float invZ = 0.0f;          // 1 / z (1/mm); 0 marks a vertex that must not be drawn
  };
  struct Rect {
    int x0 = 0, y0 = 0, x1 = -1, y1 = -1;  // inclusive; empty when x1 < x0
  };

  void clearDirty();
  void projectVertices(const PosedMesh& posed, const CameraIntrinsics& camera);
  void drawTriangle(std::int32_t index, const std::array<std::uint32_t, 3>& triangle,
                    bool cullBackFaces);
  void markDirty(const Rect& drawn);
  void resolveTargets(const Mesh& mesh, const RenderTargets& targets);

  int maxWidth_;
  int maxHeight_;
  int width_ = 0;   // size of the current (last) render; also the stride of the buffers
  int height_ = 0;
  Rect view_;       // the current render's viewport, inside the frame
  Rect dirty_;      // outside this rectangle invDepth_ and winner_ are empty
  std::vector<float> invDepth_;        // 1/z of the nearest surface so far, 0 = empty
  std::vector<std::int32_t> winner_;   // triangle owning each pixel, kNoTriangle = empty
  std::vector<ScreenVertex> screen_;   // capacity fixed by the constructor
  RenderStats stats_;
};

// Rewrites patch ids to colour ids in place: id p in 1..kPatchCount becomes table[p]; 0 and ids
// above kPatchCount become kBackground (table[0] is ignored: background stays background).
void remapIds(IdImageView ids, std::span<const std::uint8_t, kPatchCount + 1> table);

// Per-id pixel count and centroid (pixel centres at integer coordinates) of ids 1..maxId;
// entry i describes id i + 1. Background and ids above maxId are ignored. A centroid with a
// count of 0 is (0, 0). Both spans need at least maxId entries; maxId is 1..255. No allocation.
void computeIdCentroids(ConstIdImageView ids, int maxId, std::span<Vec2f> centroid,
                        std::span<std::uint32_t> count);

// The same for a patch id map, in the layout the database stores (counts saturate at 65535).
PatchCentroids computePatchCentroids(ConstIdImageView patchIds);

}  // namespace chromocap
