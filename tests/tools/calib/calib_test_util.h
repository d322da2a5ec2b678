// Shared by the calibration tests: a webcam-like camera with distortion and board views.
#pragma once

#include "board.h"
#include "camera_calibration.h"
#include "planar_render.h"

#include <string>
#include <vector>

namespace chromocap::calib::testing {

inline CameraIntrinsics webcam() {
  CameraIntrinsics c;
  c.fx = 622.0;
  c.fy = 617.5;
  c.cx = 324.6;
  c.cy = 236.9;
  c.distortion = {-0.16, 0.09, 0.0012, -0.0007, 0.0};
  return c;
}

// The board's centre in its frame (mm): chessboard frames start at the first inner corner.
inline Vec2d boardCentre(const BoardSpec& b) {
  if (b.kind == BoardKind::Chessboard) return {(b.squaresX - 2) * b.squareMm / 2, (b.squaresY - 2) * b.squareMm / 2};
  return {b.squaresX * b.squareMm / 2, b.squaresY * b.squareMm / 2};
}

// `count` views: tilted up to ~30 degrees about both axes, turned, moved about the image.
inline std::vector<DeskPlane> boardPoses(const BoardSpec& b, int count, double distance = 520.0) {
  std::vector<DeskPlane> poses;
  for (int i = 0; i < count; ++i) {
    const double a = 2.0 * M_PI * i / count;
    DeskPlane p = targetPose(boardCentre(b), distance + 60.0 * std::sin(3 * a), 0.5 * std::sin(a),
                             0.5 * std::cos(a), 0.3 * std::sin(2 * a));
    p.translation += Vec3d(60.0 * std::cos(2 * a), 40.0 * std::sin(a + 1), 0.0);
    poses.push_back(p);
  }
  return poses;
}

inline std::vector<NamedImage> renderViews(const CameraIntrinsics& camera, const BoardSpec& board,
                                           const std::vector<DeskPlane>& poses) {
  const PlanarRenderer renderer(camera, 3);
  const BoardPattern pattern(board);
  std::vector<NamedImage> images;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    RenderLook look;
    look.seed = 100 + i;
    images.push_back({"view" + std::to_string(i) + ".png",
                      renderer.render(poses[i], [&pattern](double x, double y) { return pattern.albedo(x, y); }, look)});
  }
  return images;
}

}  // namespace chromocap::calib::testing
