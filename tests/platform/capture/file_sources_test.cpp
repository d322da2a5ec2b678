// Image folders and video files through OpenCV, opened through the factory.
#include "chromocap/platform/capture/file_sources.h"

#include "chromocap/platform/capture/frame_source_factory.h"
#include "chromocap/platform/png_file.h"
#include "test_dir.h"

#include <gtest/gtest.h>
#include <opencv2/videoio.hpp>

namespace chromocap::platform {
namespace {

RgbImage solid(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  RgbImage img(w, h);
  for (int i = 0; i < w * h; ++i) {
    img.data()[3 * i] = r;
    img.data()[3 * i + 1] = g;
    img.data()[3 * i + 2] = b;
  }
  return img;
}

TEST(ImageFolder, ReadsPngsInNameOrderAsRgbWithSyntheticTimestamps) {
  testing::TestDir dir;
  ASSERT_TRUE(writePng(dir.file("b.png"), solid(6, 4, 0, 0, 255).view()));
  ASSERT_TRUE(writePng(dir.file("a.png"), solid(6, 4, 255, 0, 0).view()));
  ASSERT_TRUE(writePng(dir.file("c.PNG"), solid(6, 4, 1, 2, 3).view()));
  auto source = openFrameSource("folder:" + dir.path().string() + "?fps=10");
  ASSERT_TRUE(source) << source.message();
  Frame f;
  ASSERT_EQ((*source)->next(f, 0), 0);
  EXPECT_EQ(f.image.width, 6);
  EXPECT_EQ(f.image.pixel(2, 2)[0], 255);  // a.png, red, as RGB not BGR
  EXPECT_EQ(f.image.pixel(2, 2)[2], 0);
  EXPECT_EQ(f.timestampNs, 0u);
  ASSERT_EQ((*source)->next(f, 0), 0);
  EXPECT_EQ(f.image.pixel(0, 0)[2], 255);  // b.png
  EXPECT_EQ(f.sequence, 1u);
  EXPECT_EQ(f.timestampNs, 100'000'000u);
  ASSERT_EQ((*source)->next(f, 0), 0);
  EXPECT_EQ(f.image.pixel(5, 3)[1], 2);
  EXPECT_EQ((*source)->next(f, 0), kErrEndOfStream);
}

TEST(ImageFolder, RefusesAnImageOfAnotherSizeAndEmptyFolders) {
  testing::TestDir dir;
  EXPECT_FALSE(openFrameSource("folder:" + dir.path().string()));
  ASSERT_TRUE(writePng(dir.file("1.png"), solid(6, 4, 0, 0, 0).view()));
  ASSERT_TRUE(writePng(dir.file("2.png"), solid(8, 4, 0, 0, 0).view()));
  auto source = openFrameSource("folder:" + dir.path().string());
  ASSERT_TRUE(source);
  Frame f;
  EXPECT_EQ((*source)->next(f, 0), 0);
  EXPECT_EQ((*source)->next(f, 0), kErrInvalid);
  EXPECT_NE((*source)->lastError().find("2.png"), std::string::npos);
}

TEST(VideoFile, ReadsFramesWrittenByOpenCv) {
  testing::TestDir dir;
  const std::string path = dir.file("clip.avi");
  {
    cv::VideoWriter writer(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 25, cv::Size(32, 16));
    ASSERT_TRUE(writer.isOpened());
    for (int i = 0; i < 3; ++i) writer.write(cv::Mat(16, 32, CV_8UC3, cv::Scalar(255, 0, 0)));  // BGR blue
  }
  auto source = openFrameSource("video:" + path);
  ASSERT_TRUE(source) << source.message();
  Frame f;
  int frames = 0;
  while ((*source)->next(f, 0) == 0) {
    EXPECT_EQ(f.image.width, 32);
    EXPECT_GT(f.image.pixel(10, 8)[2], 200);  // blue channel in RGB order
    EXPECT_LT(f.image.pixel(10, 8)[0], 50);
    ++frames;
  }
  EXPECT_EQ(frames, 3);
}

}  // namespace
}  // namespace chromocap::platform
