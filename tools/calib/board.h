// Calibration targets: a chessboard or a ChArUco board (OpenCV's aruco module), their corners
// in the board frame (mm, z = 0), the printed pattern, and corner detection in a photograph.
#pragma once

#include "chromocap/status.h"

#include <opencv2/core.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace chromocap::calib {

enum class BoardKind { Chessboard, Charuco };

// A board of squaresX x squaresY squares (a chessboard has (squaresX - 1) x (squaresY - 1) inner
// corners). ChArUco boards carry DICT_4X4_50 markers of markerMm in their white squares; use an
// odd squaresY (OpenCV 4.6 draws and detects even-row ChArUco boards inconsistently).
struct BoardSpec {
  BoardKind kind = BoardKind::Chessboard;
  int squaresX = 9;
  int squaresY = 6;
  double squareMm = 25.0;
  double markerMm = 18.0;

  Status validate() const;  // names the field
};

// "chessboard:9x6:25" or "charuco:7x5:30:22" (squares across x down : square mm [: marker mm]).
Result<BoardSpec> parseBoardSpec(std::string_view text);

// Corners found in one image, with their board-frame positions (mm) and ids (ChArUco corner
// ids; the corner index for a chessboard).
struct BoardView {
  std::vector<cv::Point2f> pixels;
  std::vector<cv::Point3f> points;
  std::vector<int> ids;
};

// At least kMinBoardCorners corners (all of them for a chessboard), refined to sub-pixel
// precision; nullopt when the board is not seen.
inline constexpr int kMinBoardCorners = 8;
std::optional<BoardView> detectBoard(const cv::Mat& grey, const BoardSpec& spec);

// The printed pattern in the board frame: albedo 0 (black) or 1 (white) at (x, y) mm, or -1 off
// the board. A chessboard's frame has its first inner corner at the origin, x along a row,
// y down the columns, with one white square of margin; a ChArUco board's is OpenCV's (origin at
// a board corner, y up the printed image, no margin).
class BoardPattern {
 public:
  explicit BoardPattern(const BoardSpec& spec);
  float albedo(double x, double y) const;
  // The board as printed, `pxPerSquare` pixels a square (white margin included for a chessboard).
  cv::Mat printable(int pxPerSquare) const;

 private:
  BoardSpec spec_;
  cv::Mat charuco_;  // ChArUco texture, kTexelsPerSquare a square, y flipped as drawn
};

}  // namespace chromocap::calib
