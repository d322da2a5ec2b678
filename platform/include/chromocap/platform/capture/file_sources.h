// Frames from disk through OpenCV: a folder of images (PNG/JPEG/BMP, sorted by name) or a
// video file. Compiled when OpenCV is found (CHROMOCAP_HAVE_OPENCV); open() says so otherwise.
#pragma once

#include "chromocap/io.h"
#include "chromocap/status.h"

#include <memory>
#include <string>

namespace chromocap::platform {

struct FileSourceOptions {
  double fps = 30;   // folder: timestamps are index / fps (video files carry their own)
  bool loop = false;
};

// Every frame must have the size of the first one (the tracker's buffers are sized once).
Result<std::unique_ptr<FrameSource>> openImageFolder(const std::string& dir,
                                                     const FileSourceOptions& options);
Result<std::unique_ptr<FrameSource>> openVideoFile(const std::string& path,
                                                   const FileSourceOptions& options);

}  // namespace chromocap::platform
