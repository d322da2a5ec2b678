#include "board.h"

#include <opencv2/aruco/charuco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <charconv>
#include <cmath>

namespace chromocap::calib {
namespace {

constexpr int kTexelsPerSquare = 120;

cv::Ptr<cv::aruco::Dictionary> dictionary() {
  return cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
}

cv::Ptr<cv::aruco::CharucoBoard> charucoBoard(const BoardSpec& s) {
  return cv::aruco::CharucoBoard::create(s.squaresX, s.squaresY, static_cast<float>(s.squareMm),
                                         static_cast<float>(s.markerMm), dictionary());
}

std::vector<std::string_view> split(std::string_view text, char sep) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    if (i == text.size() || text[i] == sep) {
      parts.push_back(text.substr(start, i - start));
      start = i + 1;
    }
  }
  return parts;
}

template <typename T>
bool number(std::string_view s, T& out) {
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && p == s.data() + s.size();
}

std::optional<BoardView> detectChessboard(const cv::Mat& grey, const BoardSpec& s) {
  const cv::Size inner(s.squaresX - 1, s.squaresY - 1);
  std::vector<cv::Point2f> corners;
  if (!cv::findChessboardCorners(grey, inner, corners,
                                 cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE)) {
    return std::nullopt;
  }
  cv::cornerSubPix(grey, corners, cv::Size(5, 5), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS | cv::TermCriteria::COUNT, 60, 1e-4));
  BoardView view;
  view.pixels = corners;
  for (int j = 0; j < inner.height; ++j) {
    for (int i = 0; i < inner.width; ++i) {
      view.points.emplace_back(static_cast<float>(i * s.squareMm), static_cast<float>(j * s.squareMm), 0.0f);
      view.ids.push_back(j * inner.width + i);
    }
  }
  return view;
}

std::optional<BoardView> detectCharuco(const cv::Mat& grey, const BoardSpec& s) {
  const cv::Ptr<cv::aruco::CharucoBoard> board = charucoBoard(s);
  std::vector<std::vector<cv::Point2f>> markers;
  std::vector<int> markerIds;
  cv::aruco::detectMarkers(grey, board->dictionary, markers, markerIds);
  if (markerIds.empty()) return std::nullopt;
  std::vector<cv::Point2f> corners;
  std::vector<int> ids;
  cv::aruco::interpolateCornersCharuco(markers, markerIds, grey, board, corners, ids);
  if (static_cast<int>(ids.size()) < kMinBoardCorners) return std::nullopt;
  BoardView view;
  view.pixels = corners;
  view.ids = ids;
  for (int id : ids) view.points.push_back(board->chessboardCorners[static_cast<std::size_t>(id)]);
  return view;
}

}  // namespace

Status BoardSpec::validate() const {
  if (squaresX < 3 || squaresY < 3 || squaresX > 64 || squaresY > 64) {
    return Status::error("board: squares must be 3..64 in each direction (got " + std::to_string(squaresX) + "x" +
                         std::to_string(squaresY) + ")");
  }
  if (!(squareMm > 0)) return Status::error("board: square size must be > 0 mm");
  if (kind == BoardKind::Charuco) {
    if (!(markerMm > 0 && markerMm < squareMm)) return Status::error("board: marker size must be in (0, square size)");
    if (squaresY % 2 == 0) return Status::error("board: a ChArUco board needs an odd number of rows (OpenCV 4.6)");
    if ((squaresX * squaresY) / 2 > 50) return Status::error("board: a ChArUco board needs at most 50 markers (DICT_4X4_50)");
  }
  return Status::ok();
}

Result<BoardSpec> parseBoardSpec(std::string_view text) {
  const std::string quoted = "--board '" + std::string(text) + "': ";
  const std::vector<std::string_view> parts = split(text, ':');
  BoardSpec spec;
  if (parts.empty() || (parts[0] != "chessboard" && parts[0] != "charuco")) {
    return Result<BoardSpec>::error(quoted + "expected chessboard:<X>x<Y>:<square mm> or charuco:<X>x<Y>:<square mm>:<marker mm>");
  }
  spec.kind = parts[0] == "charuco" ? BoardKind::Charuco : BoardKind::Chessboard;
  const std::size_t expected = spec.kind == BoardKind::Charuco ? 4 : 3;
  if (parts.size() != expected) {
    return Result<BoardSpec>::error(quoted + "expected " + std::to_string(expected) + " ':'-separated parts");
  }
  const std::vector<std::string_view> dims = split(parts[1], 'x');
  if (dims.size() != 2 || !number(dims[0], spec.squaresX) || !number(dims[1], spec.squaresY)) {
    return Result<BoardSpec>::error(quoted + "squares must read <X>x<Y>, e.g. 9x6");
  }
  if (!number(parts[2], spec.squareMm)) return Result<BoardSpec>::error(quoted + "square size is not a number");
  if (expected == 4 && !number(parts[3], spec.markerMm)) {
    return Result<BoardSpec>::error(quoted + "marker size is not a number");
  }
  if (Status s = spec.validate(); !s) return Result<BoardSpec>::error(quoted + s.message());
  return spec;
}

std::optional<BoardView> detectBoard(const cv::Mat& grey, const BoardSpec& spec) {
  return spec.kind == BoardKind::Chessboard ? detectChessboard(grey, spec) : detectCharuco(grey, spec);
}

BoardPattern::BoardPattern(const BoardSpec& spec) : spec_(spec) {
  if (spec.kind == BoardKind::Charuco) {
    charucoBoard(spec)->draw(cv::Size(spec.squaresX * kTexelsPerSquare, spec.squaresY * kTexelsPerSquare),
                             charuco_, 0, 1);
  }
}

float BoardPattern::albedo(double x, double y) const {
  const double sq = spec_.squareMm;
  if (spec_.kind == BoardKind::Chessboard) {
    // Squares span [-sq, (squaresX - 1) sq) x [-sq, (squaresY - 1) sq); one square of white margin.
    const double a = std::floor(x / sq) + 1.0, b = std::floor(y / sq) + 1.0;
    if (a < -1 || b < -1 || a > spec_.squaresX || b > spec_.squaresY) return -1.0f;
    if (a < 0 || b < 0 || a >= spec_.squaresX || b >= spec_.squaresY) return 1.0f;
    return (static_cast<int>(a) + static_cast<int>(b)) % 2 == 0 ? 0.0f : 1.0f;
  }
  const double u = x / sq * kTexelsPerSquare;
  const double v = (spec_.squaresY * sq - y) / sq * kTexelsPerSquare;
  if (u < 0 || v < 0 || u >= charuco_.cols || v >= charuco_.rows) return -1.0f;
  return charuco_.at<std::uint8_t>(static_cast<int>(v), static_cast<int>(u)) / 255.0f;
}

cv::Mat BoardPattern::printable(int pxPerSquare) const {
  if (spec_.kind == BoardKind::Charuco) {
    cv::Mat out;
    charucoBoard(spec_)->draw(cv::Size(spec_.squaresX * pxPerSquare, spec_.squaresY * pxPerSquare), out, 0, 1);
    return out;
  }
  cv::Mat out((spec_.squaresY + 2) * pxPerSquare, (spec_.squaresX + 2) * pxPerSquare, CV_8UC1);
  const double mmPerPx = spec_.squareMm / pxPerSquare;
  for (int v = 0; v < out.rows; ++v) {
    for (int u = 0; u < out.cols; ++u) {
      const float a = albedo((u + 0.5) * mmPerPx - 2 * spec_.squareMm, (v + 0.5) * mmPerPx - 2 * spec_.squareMm);
      out.at<std::uint8_t>(v, u) = a > 0.5f ? 255 : 0;
    }
  }
  return out;
}

}  // namespace chromocap::calib
