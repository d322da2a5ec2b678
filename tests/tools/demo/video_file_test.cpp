// The overlay video round trip: frames written by VideoFileWriter come back from OpenCV's
// VideoCapture with the same count, size and (within the codec's loss) content; a path that
// cannot be written is refused up front with a message naming it.
#include "video_file.h"

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include <unistd.h>

namespace chromocap {
namespace {

std::filesystem::path scratchDir() {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("chromocap-video-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

// Frame i: a grey level that rises with i and a white square moving right.
RgbImage testFrame(int width, int height, int i) {
  RgbImage image(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      const bool square = x >= 8 * i && x < 8 * i + 32 && y >= 40 && y < 72;
      p[0] = square ? 255 : static_cast<std::uint8_t>(10 * i);
      p[1] = square ? 255 : 60;
      p[2] = square ? 255 : 120;
    }
  return image;
}

void roundTrip(const std::string& name) {
  const std::string path = (scratchDir() / name).string();
  constexpr int kWidth = 320, kHeight = 240, kFrames = 17;
  auto writer = eval::VideoFileWriter::open(path, kWidth, kHeight, 30.0);
  ASSERT_TRUE(writer) << writer.message();
  for (int i = 0; i < kFrames; ++i) ASSERT_TRUE((*writer)->write(testFrame(kWidth, kHeight, i).view()));
  ASSERT_TRUE((*writer)->close());
  EXPECT_EQ((*writer)->framesWritten(), kFrames);

  cv::VideoCapture capture(path);
  ASSERT_TRUE(capture.isOpened()) << path;
  EXPECT_EQ(static_cast<int>(capture.get(cv::CAP_PROP_FRAME_WIDTH)), kWidth);
  EXPECT_EQ(static_cast<int>(capture.get(cv::CAP_PROP_FRAME_HEIGHT)), kHeight);
  EXPECT_EQ(static_cast<int>(capture.get(cv::CAP_PROP_FRAME_COUNT)), kFrames);
  int read = 0;
  cv::Mat bgr;
  while (capture.read(bgr)) {
    ASSERT_EQ(bgr.cols, kWidth);
    ASSERT_EQ(bgr.rows, kHeight);
    // Background: B = 120, G = 60 (BGR order); the square's centre white.
    const cv::Vec3b background = bgr.at<cv::Vec3b>(200, 300);
    EXPECT_NEAR(background[0], 120, 12) << "frame " << read;
    EXPECT_NEAR(background[1], 60, 12) << "frame " << read;
    const cv::Vec3b square = bgr.at<cv::Vec3b>(56, 8 * read + 16);
    EXPECT_GT(square[1], 200) << "frame " << read;
    ++read;
  }
  EXPECT_EQ(read, kFrames);
  std::filesystem::remove(path);
}

TEST(VideoFile, Mp4RoundTrip) { roundTrip("overlay.mp4"); }
TEST(VideoFile, AviRoundTrip) { roundTrip("overlay.avi"); }

TEST(VideoFile, MissingDirectoryIsRefusedNamingTheFile) {
  const std::string path = (scratchDir() / "no-such-dir" / "demo.mp4").string();
  auto writer = eval::VideoFileWriter::open(path, 320, 240, 30.0);
  ASSERT_FALSE(writer);
  EXPECT_NE(writer.message().find(path), std::string::npos) << writer.message();
  EXPECT_NE(writer.message().find("does not exist"), std::string::npos) << writer.message();
}

TEST(VideoFile, UnknownContainerAndOddSizeAreRefused) {
  const std::string dir = scratchDir().string();
  auto png = eval::VideoFileWriter::open(dir + "/demo.png", 320, 240, 30.0);
  ASSERT_FALSE(png);
  EXPECT_NE(png.message().find("demo.png: unknown video container"), std::string::npos) << png.message();
  auto odd = eval::VideoFileWriter::open(dir + "/odd.mp4", 321, 240, 30.0);
  ASSERT_FALSE(odd);
  EXPECT_NE(odd.message().find("odd.mp4"), std::string::npos) << odd.message();
}

TEST(VideoFile, FrameOfAnotherSizeIsRefused) {
  const std::string path = (scratchDir() / "size.mp4").string();
  auto writer = eval::VideoFileWriter::open(path, 320, 240, 30.0);
  ASSERT_TRUE(writer) << writer.message();
  const Status s = (*writer)->write(testFrame(160, 120, 0).view());
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("160x120 in a 320x240 video"), std::string::npos) << s.message();
  EXPECT_EQ((*writer)->framesWritten(), 0);
}

}  // namespace
}  // namespace chromocap
