#include "chromocap/platform/capture/file_sources.h"

#include "chromocap/config.h"

#if CHROMOCAP_HAVE_OPENCV
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <filesystem>
#endif

namespace chromocap::platform {

#if CHROMOCAP_HAVE_OPENCV

namespace {

// Converts an 8-bit BGR/grey/BGRA picture into the source's RGB buffer (sized by the first).
int toRgb(const cv::Mat& picture, cv::Mat& rgb, const std::string& what, std::string& error) {
  if (picture.empty() || picture.depth() != CV_8U) {
    error = what + ": not an 8-bit picture";
    return kErrInvalid;
  }
  if (!rgb.empty() && (picture.cols != rgb.cols || picture.rows != rgb.rows)) {
    error = what + ": is " + std::to_string(picture.cols) + "x" + std::to_string(picture.rows) +
            ", the stream is " + std::to_string(rgb.cols) + "x" + std::to_string(rgb.rows);
    return kErrInvalid;
  }
  const int code = picture.channels() == 1 ? cv::COLOR_GRAY2RGB
                 : picture.channels() == 4 ? cv::COLOR_BGRA2RGB : cv::COLOR_BGR2RGB;
  cv::cvtColor(picture, rgb, code);  // reuses rgb's buffer once it has the size
  return 0;
}

RgbImageView viewOf(const cv::Mat& rgb) {
  return {rgb.data, rgb.cols, rgb.rows, static_cast<int>(rgb.step[0])};
}

class ImageFolderSource final : public FrameSource {
 public:
  ImageFolderSource(std::string dir, std::vector<std::string> files, FileSourceOptions options)
      : dir_(std::move(dir)), files_(std::move(files)), options_(options) {}

  int next(Frame& out, int) override {
    if (index_ >= files_.size()) {
      if (!options_.loop) {
        error_ = dir_ + ": end of images";
        return kErrEndOfStream;
      }
      index_ = 0;
    }
    const std::string& file = files_[index_];
    const std::uint64_t sequence = served_++;
    ++index_;
    if (int r = toRgb(cv::imread(file, cv::IMREAD_UNCHANGED), rgb_, file, error_); r != 0) return r;
    out.image = viewOf(rgb_);
    out.sequence = sequence;
    out.timestampNs = static_cast<std::uint64_t>(static_cast<double>(sequence) * 1e9 / options_.fps);
    return 0;
  }
  std::string name() const override { return dir_; }
  std::string lastError() const override { return error_; }

 private:
  std::string dir_;
  std::vector<std::string> files_;
  FileSourceOptions options_;
  std::size_t index_ = 0;
  std::uint64_t served_ = 0;
  cv::Mat rgb_;
  std::string error_;
};

class VideoFileSource final : public FrameSource {
 public:
  VideoFileSource(std::string path, FileSourceOptions options) : path_(std::move(path)), options_(options) {}
  bool open() { return capture_.open(path_); }

  int next(Frame& out, int) override {
    if (!capture_.read(bgr_)) {
      if (!options_.loop || served_ == 0 || !capture_.open(path_) || !capture_.read(bgr_)) {
        error_ = path_ + ": end of video";
        return kErrEndOfStream;
      }
      base_ = lastNs_ + frameNs();
    }
    if (int r = toRgb(bgr_, rgb_, path_, error_); r != 0) return r;
    const double ms = capture_.get(cv::CAP_PROP_POS_MSEC);
    lastNs_ = base_ + (ms > 0 ? static_cast<std::uint64_t>(ms * 1e6) : served_ * frameNs());
    out.image = viewOf(rgb_);
    out.sequence = served_++;
    out.timestampNs = lastNs_;
    return 0;
  }
  std::string name() const override { return path_; }
  std::string lastError() const override { return error_; }

 private:
  std::uint64_t frameNs() const {
    const double fps = capture_.get(cv::CAP_PROP_FPS);
    return static_cast<std::uint64_t>(1e9 / (fps > 0 ? fps : options_.fps));
  }
  std::string path_;
  FileSourceOptions options_;
  cv::VideoCapture capture_;
  cv::Mat bgr_, rgb_;
  std::uint64_t served_ = 0, base_ = 0, lastNs_ = 0;
  std::string error_;
};

}  // namespace

Result<std::unique_ptr<FrameSource>> openImageFolder(const std::string& dir, const FileSourceOptions& options) {
  namespace fs = std::filesystem;
  if (!(options.fps > 0)) return Status::error(dir + ": fps must be positive");
  std::error_code ec;
  std::vector<std::string> files;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    std::string ext = it->path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp") files.push_back(it->path().string());
  }
  if (ec) return Status::error(dir + ": cannot list: " + ec.message());
  if (files.empty()) return Status::error(dir + ": no .png, .jpg, .jpeg or .bmp images");
  std::sort(files.begin(), files.end());
  return std::unique_ptr<FrameSource>(new ImageFolderSource(dir, std::move(files), options));
}

Result<std::unique_ptr<FrameSource>> openVideoFile(const std::string& path, const FileSourceOptions& options) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return Status::error(path + ": no such video file");
  auto source = std::make_unique<VideoFileSource>(path, options);
  if (!source->open()) return Status::error(path + ": OpenCV cannot open this video");
  return std::unique_ptr<FrameSource>(std::move(source));
}

#else

Result<std::unique_ptr<FrameSource>> openImageFolder(const std::string& dir, const FileSourceOptions&) {
  return Status::error(dir + ": image folders need OpenCV, which this build lacks");
}
Result<std::unique_ptr<FrameSource>> openVideoFile(const std::string& path, const FileSourceOptions&) {
  return Status::error(path + ": video files need OpenCV, which this build lacks");
}

#endif

}  // namespace chromocap::platform
