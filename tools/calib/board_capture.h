// Board views for camera calibration from any frame source (a camera, a folder, a recording):
// frames are taken until enough distinct views of the board are found or the time is up.
// A live camera delivers long runs of nearly the same view; calibrating on those adds nothing
// (Zhang's method needs the board in different poses), so a view whose corners lie within
// minShiftPx (mean over the corners both views share) of an accepted view is skipped.
#pragma once

#include "board.h"
#include "camera_calibration.h"

#include "chromocap/io.h"
#include "chromocap/status.h"

#include <functional>
#include <string>
#include <vector>

namespace chromocap::calib {

struct BoardCaptureOptions {
  int boards = 15;              // stop after this many distinct views
  double timeoutSeconds = 60;   // ... or after this long (wall time)
  double minShiftPx = 20;       // mean corner displacement below which a view is a near-duplicate
  int minBoards = kMinCalibrationViews;  // fewer at the end: an error naming the source

  Status validate() const;  // names the offending field
};

struct BoardCapture {
  std::vector<NamedImage> views;  // BGR copies, named "<source> frame <n>"
  int frames = 0;                 // frames read
  int withoutBoard = 0;           // frames without a (complete) board
  int duplicates = 0;             // near-duplicate views skipped
  bool timedOut = false;          // stopped by the timeout (not by the count or the stream's end)
};

// Mean distance (px) between the corners two views share (by id); infinity with fewer than
// four in common.
double meanCornerShift(const BoardView& a, const BoardView& b);

// Reads `source` until options.boards distinct views, the timeout or the end of the stream.
// `progress` (optional) gets one line per accepted view. Fails, naming source.name(), when the
// source fails (a camera unplugged: kErrNoDevice) or delivers nothing for the whole timeout, and
// when fewer than options.minBoards distinct views were found.
Result<BoardCapture> captureBoards(FrameSource& source, const BoardSpec& board, const BoardCaptureOptions& options,
                                   const std::function<void(const std::string&)>& progress = {});

}  // namespace chromocap::calib
