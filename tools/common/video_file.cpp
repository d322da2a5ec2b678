#include "video_file.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <filesystem>
#include <system_error>

namespace chromocap::eval {

struct VideoFileWriter::Impl {
  cv::VideoWriter writer;
  cv::Mat bgr;
  int width = 0, height = 0;
};

namespace {

// The FOURCC for the container the file name asks for, or 0.
int fourccFor(const std::filesystem::path& path) {
  const std::string ext = path.extension().string();
  if (ext == ".mp4" || ext == ".MP4") return cv::VideoWriter::fourcc('m', 'p', '4', 'v');
  if (ext == ".avi" || ext == ".AVI") return cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
  return 0;
}

}  // namespace

VideoFileWriter::VideoFileWriter(std::string path, std::unique_ptr<Impl> impl)
    : path_(std::move(path)), impl_(std::move(impl)) {}

VideoFileWriter::~VideoFileWriter() {
  if (impl_) impl_->writer.release();
}

Result<std::unique_ptr<VideoFileWriter>> VideoFileWriter::open(const std::string& path, int width,
                                                               int height, double fps) {
  const std::filesystem::path p(path);
  const int fourcc = fourccFor(p);
  if (fourcc == 0)
    return Result<std::unique_ptr<VideoFileWriter>>::error(
        path + ": unknown video container (name the file .mp4 or .avi)");
  std::error_code ec;
  const std::filesystem::path dir = p.parent_path().empty() ? std::filesystem::path(".") : p.parent_path();
  if (!std::filesystem::is_directory(dir, ec))
    return Result<std::unique_ptr<VideoFileWriter>>::error(
        path + ": cannot write the video: directory '" + dir.string() + "' does not exist");
  if (width <= 0 || height <= 0 || width % 2 != 0 || height % 2 != 0)
    return Result<std::unique_ptr<VideoFileWriter>>::error(
        path + ": cannot write a " + std::to_string(width) + "x" + std::to_string(height) +
        " video (the encoders need an even, non-zero width and height)");
  if (!(fps > 0.0))
    return Result<std::unique_ptr<VideoFileWriter>>::error(path + ": frame rate must be positive");
  auto impl = std::make_unique<Impl>();
  impl->width = width;
  impl->height = height;
  try {
    impl->writer.open(path, cv::CAP_FFMPEG, fourcc, fps, cv::Size(width, height), true);
    if (!impl->writer.isOpened())  // no FFmpeg backend: let OpenCV pick another one
      impl->writer.open(path, fourcc, fps, cv::Size(width, height), true);
  } catch (const cv::Exception& e) {
    return Result<std::unique_ptr<VideoFileWriter>>::error(path + ": OpenCV cannot write the video: " + e.what());
  }
  if (!impl->writer.isOpened())
    return Result<std::unique_ptr<VideoFileWriter>>::error(
        path + ": OpenCV cannot open a " + p.extension().string() +
        " writer (no FFmpeg video backend or no encoder for this container, or the file is not writable)");
  return std::unique_ptr<VideoFileWriter>(new VideoFileWriter(path, std::move(impl)));
}

Status VideoFileWriter::write(const RgbImageView& frame) {
  if (!impl_->writer.isOpened()) return Status::error(path_ + ": the video is closed");
  if (frame.width != impl_->width || frame.height != impl_->height)
    return Status::error(path_ + ": frame of " + std::to_string(frame.width) + "x" +
                         std::to_string(frame.height) + " in a " + std::to_string(impl_->width) +
                         "x" + std::to_string(impl_->height) + " video");
  const cv::Mat rgb(frame.height, frame.width, CV_8UC3, const_cast<std::uint8_t*>(frame.data),
                    static_cast<std::size_t>(frame.stride));
  cv::cvtColor(rgb, impl_->bgr, cv::COLOR_RGB2BGR);
  try {
    impl_->writer.write(impl_->bgr);
  } catch (const cv::Exception& e) {
    return Status::error(path_ + ": writing frame " + std::to_string(frames_) + ": " + e.what());
  }
  ++frames_;
  return Status::ok();
}

Status VideoFileWriter::close() {
  if (!impl_->writer.isOpened()) return Status::ok();
  impl_->writer.release();
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(path_, ec);
  if (ec || (frames_ > 0 && bytes == 0))
    return Status::error(path_ + ": the video was not written (" + (ec ? ec.message() : "empty file") + ")");
  return Status::ok();
}

}  // namespace chromocap::eval
