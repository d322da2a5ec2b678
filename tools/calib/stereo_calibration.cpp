#include "stereo_calibration.h"

#include "cv_convert.h"

#include <opencv2/calib3d.hpp>

#include <map>

namespace chromocap::calib {

Result<StereoCamera> calibrateStereo(const std::vector<NamedImage>& first, const std::vector<NamedImage>& second,
                                     const BoardSpec& board, const CameraIntrinsics& camera1,
                                     const CameraIntrinsics& camera2) {
  if (first.size() != second.size()) {
    return Result<StereoCamera>::error("calibrate stereo: " + std::to_string(first.size()) + " images from camera 1 but " +
                                       std::to_string(second.size()) + " from camera 2 (they go in pairs)");
  }
  std::vector<std::vector<cv::Point3f>> objectPoints;
  std::vector<std::vector<cv::Point2f>> points1, points2;
  for (std::size_t i = 0; i < first.size(); ++i) {
    std::optional<BoardView> a = detectBoard(toGrey(first[i].image), board);
    std::optional<BoardView> b = detectBoard(toGrey(second[i].image), board);
    if (!a || !b) continue;
    std::map<int, std::size_t> inB;
    for (std::size_t k = 0; k < b->ids.size(); ++k) inB[b->ids[k]] = k;
    std::vector<cv::Point3f> obj;
    std::vector<cv::Point2f> p1, p2;
    for (std::size_t k = 0; k < a->ids.size(); ++k) {
      auto it = inB.find(a->ids[k]);
      if (it == inB.end()) continue;
      obj.push_back(a->points[k]);
      p1.push_back(a->pixels[k]);
      p2.push_back(b->pixels[it->second]);
    }
    if (static_cast<int>(obj.size()) < kMinBoardCorners) continue;
    objectPoints.push_back(obj);
    points1.push_back(p1);
    points2.push_back(p2);
  }
  if (static_cast<int>(objectPoints.size()) < kMinCalibrationViews) {
    return Result<StereoCamera>::error("calibrate stereo: both cameras saw the board in " +
                                       std::to_string(objectPoints.size()) + " of " + std::to_string(first.size()) +
                                       " pairs (at least " + std::to_string(kMinCalibrationViews) + " needed)");
  }
  cv::Mat k1(cameraMatrix(camera1)), d1 = distortionVector(camera1);
  cv::Mat k2(cameraMatrix(camera2)), d2 = distortionVector(camera2);
  cv::Mat r, t, e, f;
  const double rms = cv::stereoCalibrate(objectPoints, points1, points2, k1, d1, k2, d2,
                                         cv::Size(camera1.width, camera1.height), r, t, e, f, cv::CALIB_FIX_INTRINSIC,
                                         cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-10));
  StereoCamera out;
  out.camera = camera2;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out.rotation(i, j) = r.at<double>(i, j);
    out.translation[i] = t.at<double>(i);
  }
  out.rmsError = rms;
  return out;
}

}  // namespace chromocap::calib
