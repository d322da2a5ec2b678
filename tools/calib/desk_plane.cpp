#include "desk_plane.h"

#include "camera_calibration.h"
#include "cv_convert.h"

#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>

#include <Eigen/Geometry>

namespace chromocap::calib {
namespace {

cv::Ptr<cv::aruco::Dictionary> dictionary() { return cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50); }

constexpr int kModules = 6;  // DICT_4X4 code plus a one-module black border

// Corner k (OpenCV's order: top-left, top-right, bottom-right, bottom-left of the marker image)
// of marker `id`, on the desk; the image's top faces +y.
Vec2d markerCorner(const MarkerLayout& layout, int id, int k) {
  const double h = layout.markerMm / 2;
  static constexpr std::array<std::array<double, 2>, 4> kSign{{{-1, 1}, {1, 1}, {1, -1}, {-1, -1}}};
  return layout.centres[static_cast<std::size_t>(id)] +
         Vec2d(kSign[static_cast<std::size_t>(k)][0] * h, kSign[static_cast<std::size_t>(k)][1] * h);
}

}  // namespace

std::array<Vec2d, 4> letterPaperCorners() {
  return {Vec2d(0, 0), Vec2d(215.9, 0), Vec2d(215.9, 279.4), Vec2d(0, 279.4)};
}

Result<DeskPlane> deskFromPoints(const CameraIntrinsics& camera, std::span<const Vec2d> pixels,
                                 std::span<const Vec2d> deskPoints) {
  if (pixels.size() != deskPoints.size() || pixels.size() < 4) {
    return Result<DeskPlane>::error("desk: need at least 4 image points with as many desk points (got " +
                                    std::to_string(pixels.size()) + " and " + std::to_string(deskPoints.size()) + ")");
  }
  // Collinear desk points leave the rotation about their line free.
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  Vec2d mean = Vec2d::Zero();
  for (const Vec2d& p : deskPoints) mean += p / static_cast<double>(deskPoints.size());
  for (const Vec2d& p : deskPoints) scatter += (p - mean) * (p - mean).transpose();
  if (scatter.determinant() < 1e-6 * scatter.trace() * scatter.trace()) {
    return Result<DeskPlane>::error("desk: the desk points are collinear");
  }
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> image;
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    object.emplace_back(deskPoints[i].x(), deskPoints[i].y(), 0.0);
    image.emplace_back(pixels[i].x(), pixels[i].y());
  }
  cv::Mat rvec, tvec;
  const cv::Mat k(cameraMatrix(camera));
  if (!cv::solvePnP(object, image, k, distortionVector(camera), rvec, tvec, false, cv::SOLVEPNP_IPPE)) {
    return Result<DeskPlane>::error("desk: no pose fits these points");
  }
  DeskPlane desk;
  desk.rotation = rotationFromRodrigues(rvec);
  desk.translation = Vec3d(tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2));
  if (desk.translation.z() <= 0) return Result<DeskPlane>::error("desk: the solution puts the desk behind the camera");
  return desk;
}

Result<DeskPlane> deskFromMarkers(const cv::Mat& image, const CameraIntrinsics& camera, const MarkerLayout& layout) {
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  cv::aruco::detectMarkers(toGrey(image), dictionary(), corners, ids);
  std::vector<Vec2d> pixels, desk;
  std::array<bool, 4> found{};
  for (std::size_t m = 0; m < ids.size(); ++m) {
    if (ids[m] < 0 || ids[m] > 3 || found[static_cast<std::size_t>(ids[m])]) continue;
    found[static_cast<std::size_t>(ids[m])] = true;
    for (int k = 0; k < 4; ++k) {
      pixels.emplace_back(corners[m][static_cast<std::size_t>(k)].x, corners[m][static_cast<std::size_t>(k)].y);
      desk.push_back(markerCorner(layout, ids[m], k));
    }
  }
  std::string missing;
  for (int id = 0; id < 4; ++id) {
    if (!found[static_cast<std::size_t>(id)]) missing += (missing.empty() ? "" : ", ") + std::to_string(id);
  }
  if (!missing.empty()) return Result<DeskPlane>::error("desk: ArUco marker(s) " + missing + " (DICT_4X4_50) not found");
  return deskFromPoints(camera, pixels, desk);
}

MarkerPattern::MarkerPattern(const MarkerLayout& layout) : layout_(layout) {
  for (int id = 0; id < 4; ++id) cv::aruco::drawMarker(dictionary(), id, kModules, markers_[static_cast<std::size_t>(id)], 1);
}

float MarkerPattern::albedo(double x, double y) const {
  const double module = layout_.markerMm / kModules;
  for (int id = 0; id < 4; ++id) {
    const Vec2d topLeft = markerCorner(layout_, id, 0);
    const double u = (x - topLeft.x()) / module, v = (topLeft.y() - y) / module;
    if (u >= -1 && v >= -1 && u < kModules + 1 && v < kModules + 1) {
      if (u < 0 || v < 0 || u >= kModules || v >= kModules) return 1.0f;  // quiet zone
      return markers_[static_cast<std::size_t>(id)].at<std::uint8_t>(static_cast<int>(v), static_cast<int>(u)) / 255.0f;
    }
  }
  return -1.0f;
}

cv::Mat MarkerPattern::printable(int id, int pxPerMarker) const {
  cv::Mat code;
  cv::aruco::drawMarker(dictionary(), id, pxPerMarker, code, 1);
  cv::Mat out;
  const int quiet = pxPerMarker / kModules;
  cv::copyMakeBorder(code, out, quiet, quiet, quiet, quiet, cv::BORDER_CONSTANT, cv::Scalar(255));
  return out;
}

}  // namespace chromocap::calib
