#include "board_capture.h"

#include <opencv2/imgproc.hpp>

#include <chrono>
#include <cmath>
#include <limits>
#include <map>

namespace chromocap::calib {
namespace {

using Clock = std::chrono::steady_clock;

cv::Mat bgrCopy(const RgbImageView& view) {
  const cv::Mat rgb(view.height, view.width, CV_8UC3, const_cast<std::uint8_t*>(view.data),
                    static_cast<std::size_t>(view.stride));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

std::string counts(const BoardCapture& c) {
  return std::to_string(c.frames) + " frames read, " + std::to_string(c.views.size()) + " distinct board views";
}

}  // namespace

Status BoardCaptureOptions::validate() const {
  if (boards < 1) return Status::error("--boards " + std::to_string(boards) + ": at least 1");
  if (minBoards < kMinCalibrationViews || minBoards > boards)
    return Status::error("--boards " + std::to_string(boards) + ": calibration needs at least " +
                         std::to_string(std::max(minBoards, kMinCalibrationViews)) + " views");
  if (!(timeoutSeconds > 0)) return Status::error("--timeout: must be positive seconds");
  if (!(minShiftPx >= 0)) return Status::error("--min-shift: must be >= 0 px");
  return Status::ok();
}

double meanCornerShift(const BoardView& a, const BoardView& b) {
  std::map<int, cv::Point2f> byId;
  for (std::size_t i = 0; i < a.ids.size(); ++i) byId[a.ids[i]] = a.pixels[i];
  double sum = 0;
  int shared = 0;
  for (std::size_t i = 0; i < b.ids.size(); ++i) {
    const auto it = byId.find(b.ids[i]);
    if (it == byId.end()) continue;
    const cv::Point2f d = it->second - b.pixels[i];
    sum += std::hypot(d.x, d.y);
    ++shared;
  }
  return shared >= 4 ? sum / shared : std::numeric_limits<double>::infinity();
}

Result<BoardCapture> captureBoards(FrameSource& source, const BoardSpec& board, const BoardCaptureOptions& options,
                                   const std::function<void(const std::string&)>& progress) {
  if (Status s = options.validate(); !s) return s;
  BoardCapture out;
  std::vector<BoardView> accepted;
  const Clock::time_point deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options.timeoutSeconds));
  Frame frame;
  while (static_cast<int>(out.views.size()) < options.boards) {
    const Clock::time_point now = Clock::now();
    if (now >= deadline) {
      out.timedOut = true;
      break;
    }
    const int waitMs = static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now).count()) + 1;
    const int rc = source.next(frame, waitMs);
    if (rc == kErrEndOfStream) break;
    if (rc == kErrAgain) continue;  // the deadline ends the wait
    if (rc == kErrNoDevice)
      return Status::error(source.name() + ": the device vanished (" + source.lastError() + ") after " + counts(out));
    if (rc != 0) return Status::error(source.name() + ": " + source.lastError() + " (after " + counts(out) + ")");
    ++out.frames;
    cv::Mat image = bgrCopy(frame.image);
    std::optional<BoardView> view = detectBoard(toGrey(image), board);
    if (!view) {
      ++out.withoutBoard;
      continue;
    }
    bool duplicate = false;
    for (const BoardView& a : accepted) duplicate = duplicate || meanCornerShift(a, *view) < options.minShiftPx;
    if (duplicate) {
      ++out.duplicates;
      continue;
    }
    accepted.push_back(std::move(*view));
    const std::string name = source.name() + " frame " + std::to_string(out.frames - 1);
    out.views.push_back({name, std::move(image)});
    if (progress)
      progress("board " + std::to_string(out.views.size()) + "/" + std::to_string(options.boards) + ": " + name + " (" +
               std::to_string(out.duplicates) + " near-duplicates and " + std::to_string(out.withoutBoard) +
               " frames without the board so far)");
  }
  if (static_cast<int>(out.views.size()) < options.minBoards) {
    const std::string why = out.timedOut ? "in " + std::to_string(static_cast<int>(options.timeoutSeconds)) + " s"
                                         : "before the stream ended";
    if (out.frames == 0) return Status::error(source.name() + ": no frames " + why);
    if (out.views.empty()) return Status::error(source.name() + ": no board found " + why + " (" + counts(out) + ")");
    return Status::error(source.name() + ": only " + std::to_string(out.views.size()) + " distinct board views " + why +
                         " (" + counts(out) + ", " + std::to_string(out.duplicates) +
                         " near-duplicates skipped); calibration needs " + std::to_string(options.minBoards));
  }
  return out;
}

}  // namespace chromocap::calib
