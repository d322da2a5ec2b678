// Writing frames to a video file (the demo's `--overlay out/demo.mp4`) with OpenCV's
// VideoWriter. The container follows the file name: .mp4 holds MPEG-4 Part 2 ('mp4v', which
// Debian 12's OpenCV writes through FFmpeg with no extra encoder library), .avi Motion JPEG.
#pragma once

#include "chromocap/image.h"
#include "chromocap/status.h"

#include <memory>
#include <string>

namespace chromocap::eval {

class VideoFileWriter {
 public:
  // Fails with a message naming the file when its directory is missing, the name has no known
  // extension, the size is odd or zero, or OpenCV has no encoder for it.
  static Result<std::unique_ptr<VideoFileWriter>> open(const std::string& path, int width,
                                                       int height, double fps);
  ~VideoFileWriter();
  VideoFileWriter(const VideoFileWriter&) = delete;
  VideoFileWriter& operator=(const VideoFileWriter&) = delete;

  // Appends one frame; it must have the size given to open().
  Status write(const RgbImageView& frame);
  // Finishes the file (also done by the destructor, without a report).
  Status close();

  const std::string& path() const { return path_; }
  int framesWritten() const { return frames_; }

 private:
  struct Impl;
  VideoFileWriter(std::string path, std::unique_ptr<Impl> impl);
  std::string path_;
  std::unique_ptr<Impl> impl_;
  int frames_ = 0;
};

}  // namespace chromocap::eval
