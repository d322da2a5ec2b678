#include "camera_calibration.h"

#include "cv_convert.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>

namespace chromocap::calib {

cv::Mat toGrey(const cv::Mat& image) {
  if (image.channels() == 1) return image;
  cv::Mat grey;
  cv::cvtColor(image, grey, image.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
  return grey;
}

Result<CameraCalibration> calibrateCamera(const std::vector<NamedImage>& images, const BoardSpec& board) {
  if (Status s = board.validate(); !s) return s;
  if (images.empty()) return Result<CameraCalibration>::error("calibrate: no images");
  const cv::Size size = images.front().image.size();
  CameraCalibration out;
  std::vector<std::vector<cv::Point3f>> objectPoints;
  std::vector<std::vector<cv::Point2f>> imagePoints;
  for (const NamedImage& named : images) {
    if (named.image.size() != size) {
      return Result<CameraCalibration>::error(named.name + ": " + std::to_string(named.image.cols) + "x" +
                                              std::to_string(named.image.rows) + ", but " + images.front().name +
                                              " is " + std::to_string(size.width) + "x" + std::to_string(size.height) +
                                              ": calibrate one resolution at a time");
    }
    std::optional<BoardView> view = detectBoard(toGrey(named.image), board);
    if (!view) {
      out.rejected.push_back(named.name);
      continue;
    }
    out.used.push_back(named.name);
    objectPoints.push_back(view->points);
    imagePoints.push_back(view->pixels);
  }
  if (static_cast<int>(out.used.size()) < kMinCalibrationViews) {
    std::string msg = "calibrate: the board was found in " + std::to_string(out.used.size()) + " of " +
                      std::to_string(images.size()) + " images (at least " + std::to_string(kMinCalibrationViews) +
                      " needed)";
    if (!out.rejected.empty()) msg += "; not found in " + out.rejected.front() + (out.rejected.size() > 1 ? " and others" : "");
    return Result<CameraCalibration>::error(msg);
  }
  cv::Mat k, d;
  std::vector<cv::Mat> rvecs, tvecs;
  out.rmsError = cv::calibrateCamera(objectPoints, imagePoints, size, k, d, rvecs, tvecs, 0,
                                     cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-12));
  out.camera = intrinsicsFromCv(k, d, size);
  for (std::size_t v = 0; v < objectPoints.size(); ++v) {
    std::vector<cv::Point2f> projected;
    cv::projectPoints(objectPoints[v], rvecs[v], tvecs[v], k, d, projected);
    double sum = 0;
    for (std::size_t i = 0; i < projected.size(); ++i) {
      const cv::Point2f e = projected[i] - imagePoints[v][i];
      sum += e.dot(e);
    }
    out.viewRms.push_back(std::sqrt(sum / static_cast<double>(projected.size())));
  }
  if (!std::isfinite(out.rmsError) || !(out.camera.fx > 0) || !(out.camera.fy > 0)) {
    return Result<CameraCalibration>::error("calibrate: the solution is degenerate (vary the board's tilt between images)");
  }
  return out;
}

}  // namespace chromocap::calib
