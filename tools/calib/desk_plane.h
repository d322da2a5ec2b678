// The desk plane (§6.1.1, Figure 6-1): the thesis has the user click the four corners of a
// letter-size sheet and solves a four-point pose problem. Here: four given image points with
// known desk positions, or four printed ArUco markers (DICT_4X4_50 ids 0..3) found automatically.
#pragma once

#include "chromocap/camera.h"
#include "chromocap/profile.h"
#include "chromocap/status.h"
#include "chromocap/types.h"

#include <opencv2/core.hpp>

#include <array>
#include <span>

namespace chromocap::calib {

// Letter paper (8.5 x 11 in) corners in the desk frame, mm, in the order a user clicks them:
// near-left, near-right, far-right, far-left (x to the right, y away from the user, z up).
std::array<Vec2d, 4> letterPaperCorners();

// Solves the desk's pose from n >= 4 image points (pixels, distorted as captured) and their desk
// positions (mm, z = 0), by cv::solvePnP (IPPE, planar). Refuses collinear desk points and a
// solution with the desk behind the camera.
Result<DeskPlane> deskFromPoints(const CameraIntrinsics& camera, std::span<const Vec2d> pixels,
                                 std::span<const Vec2d> deskPoints);

// Four square markers, ids 0..3, of side markerMm, centred at centres[id] on the desk (mm); the
// marker image's top edge faces +y (away from the user).
struct MarkerLayout {
  double markerMm = 60.0;
  std::array<Vec2d, 4> centres{Vec2d(0, 0), Vec2d(300, 0), Vec2d(300, 200), Vec2d(0, 200)};
};

// Finds the four markers in a BGR or grey image and solves the pose from their 16 corners.
// Fails naming the missing ids.
Result<DeskPlane> deskFromMarkers(const cv::Mat& image, const CameraIntrinsics& camera, const MarkerLayout& layout);

// The printed look of the layout: albedo at a desk point (0 or 1 on a marker, -1 elsewhere).
class MarkerPattern {
 public:
  explicit MarkerPattern(const MarkerLayout& layout);
  float albedo(double x, double y) const;
  // Marker `id` as printed: a white quiet zone of one module around the black-bordered code.
  cv::Mat printable(int id, int pxPerMarker) const;

 private:
  MarkerLayout layout_;
  std::array<cv::Mat, 4> markers_;  // drawMarker images, 6x6 modules (4x4 code + border)
};

}  // namespace chromocap::calib
