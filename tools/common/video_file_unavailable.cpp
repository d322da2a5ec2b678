// VideoFileWriter for a build without OpenCV's videoio (the cross-built arm64 packages, whose
// sysroot has no OpenCV): opening a video file is an error that says why, never a silent no-op.
#include "video_file.h"

#include <utility>

namespace chromocap::eval {

struct VideoFileWriter::Impl {};

Result<std::unique_ptr<VideoFileWriter>> VideoFileWriter::open(const std::string& path, int, int, double) {
  return Status::error(path + ": this build of chromocap has no video writer (built without "
                              "OpenCV videoio); write a PNG strip instead or use a host build");
}

VideoFileWriter::VideoFileWriter(std::string path, std::unique_ptr<Impl> impl)
    : path_(std::move(path)), impl_(std::move(impl)) {}
VideoFileWriter::~VideoFileWriter() = default;
Status VideoFileWriter::write(const RgbImageView&) { return Status::error(path_ + ": no video writer"); }
Status VideoFileWriter::close() { return Status::ok(); }

}  // namespace chromocap::eval
