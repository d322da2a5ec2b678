// Capture URIs: what parses, and that every error names the offending field.
#include "chromocap/platform/capture/capture_uri.h"

#include "chromocap/platform/capture/frame_source_factory.h"

#include <gtest/gtest.h>

namespace chromocap::platform {
namespace {

void expectError(std::string_view uri, const std::string& mentions) {
  auto r = openFrameSource(uri);
  ASSERT_FALSE(r) << uri;
  EXPECT_NE(r.message().find(mentions), std::string::npos) << uri << " -> " << r.message();
}

TEST(CaptureUri, SplitsSchemeTargetAndFields) {
  auto r = parseCaptureUri("v4l2:/dev/video0?width=640&height=480&format=mjpeg");
  ASSERT_TRUE(r) << r.message();
  EXPECT_EQ(r->scheme, "v4l2");
  EXPECT_EQ(r->target, "/dev/video0");
  ASSERT_EQ(r->params.size(), 3u);
  EXPECT_EQ(r->params[2].first, "format");
  EXPECT_EQ(r->params[2].second, "mjpeg");
  auto bare = parseCaptureUri("libcamera:0");
  ASSERT_TRUE(bare);
  EXPECT_EQ(bare->target, "0");
  EXPECT_TRUE(bare->params.empty());
}

TEST(CaptureUri, CameraSettingsFromFields) {
  auto uri = parseCaptureUri(
      "v4l2:/dev/video2?width=320&height=240&fps=60&format=nv12&exposure=150&gain=12.5&wb=4500"
      "&red_gain=3&blue_gain=4&lock=0&buffers=6");
  ASSERT_TRUE(uri);
  auto s = cameraSettingsFromUri(*uri);
  ASSERT_TRUE(s) << s.message();
  EXPECT_EQ(s->width, 320);
  EXPECT_EQ(s->height, 240);
  EXPECT_EQ(s->fps, 60);
  EXPECT_EQ(s->format, PixelFormat::Nv12);
  EXPECT_EQ(s->exposure, 150);
  EXPECT_DOUBLE_EQ(*s->gain, 12.5);
  EXPECT_EQ(s->whiteBalanceKelvin, 4500);
  EXPECT_DOUBLE_EQ(*s->redGain, 3);
  EXPECT_DOUBLE_EQ(*s->blueGain, 4);
  EXPECT_FALSE(s->lockAuto);
  EXPECT_EQ(s->buffers, 6);
  auto defaults = cameraSettingsFromUri(*parseCaptureUri("v4l2:/dev/video0?format=auto"));
  ASSERT_TRUE(defaults);
  EXPECT_FALSE(defaults->format.has_value());
  EXPECT_TRUE(defaults->lockAuto);  // §6.1.2: locked unless asked otherwise
}

TEST(CaptureUri, SyntaxErrors) {
  expectError("", "expected <scheme>:<target>");
  expectError("/dev/video0", "expected <scheme>:<target>");
  expectError("v4l2:", "target is empty");
  expectError("v4l2:?width=3", "target is empty");
  expectError("v4l2:/dev/video0?width", "field 'width' is not key=value");
  expectError("v4l2:/dev/video0?width=1&&height=2", "field '' is not key=value");
  expectError("v4l2:/dev/video0?width=640&width=320", "field 'width' given twice");
  expectError("webcam:/dev/video0", "unknown scheme 'webcam'");
}

TEST(CaptureUri, FieldErrorsNameTheField) {
  expectError("v4l2:/dev/video0?width=abc", "field 'width'");
  expectError("v4l2:/dev/video0?width=640x", "field 'width'");
  expectError("v4l2:/dev/video0?height=0", "field 'height': 0 is outside");
  expectError("v4l2:/dev/video0?fps=-1", "field 'fps'");
  expectError("v4l2:/dev/video0?format=h264", "field 'format': 'h264'");
  expectError("v4l2:/dev/video0?exposure=", "field 'exposure'");
  expectError("v4l2:/dev/video0?gain=lots", "field 'gain'");
  expectError("v4l2:/dev/video0?lock=maybe", "field 'lock'");
  expectError("v4l2:/dev/video0?reconnect=2", "field 'reconnect'");
  expectError("v4l2:/dev/video0?colour=red", "field 'colour': unknown for v4l2");
  expectError("libcamera:0?reconnect=1", "field 'reconnect': unknown for libcamera");
  expectError("folder:/tmp?fps=0", "field 'fps'");
  expectError("folder:/tmp?width=3", "field 'width': unknown for folder");
  expectError("video:/x.mp4?fps=30", "field 'fps': unknown for video");
  expectError("recording:/x.ccrec?loop=yes", "field 'loop'");
}

TEST(CaptureUri, MissingTargetsAreReportedByPath) {
  expectError("v4l2:/dev/chromocap-no-such-video?reconnect=0", "/dev/chromocap-no-such-video: cannot open");
  expectError("v4l2:/dev/chromocap-no-such-video", "/dev/chromocap-no-such-video: cannot open");
  expectError("recording:/nonexistent/x.ccrec", "/nonexistent/x.ccrec: cannot open");
  expectError("video:/nonexistent/x.mp4", "/nonexistent/x.mp4");
  expectError("folder:/nonexistent/frames", "/nonexistent/frames");
}

}  // namespace
}  // namespace chromocap::platform
