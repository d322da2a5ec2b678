// Runs inside the VM (tests/vm/capture/libcamera_vimc.sh) against vimc through libcamera's
// vimc pipeline handler. Not a host test: it needs the vimc driver.
#include "chromocap/platform/capture/frame_source_factory.h"
#include "chromocap/platform/capture/libcamera_source.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace chromocap::platform {
namespace {

TEST(LibcameraVimc, EnumeratesTheVimcCamera) {
  const auto cameras = enumerateLibcameraCameras();
  ASSERT_FALSE(cameras.empty()) << "libcamera found no camera (is vimc loaded, udev data faked?)";
  for (const auto& c : cameras) std::printf("libcamera camera: %s (%s)\n", c.id.c_str(), c.model.c_str());
}

// More frames than the source has buffers: requests must be recycled.
TEST(LibcameraVimc, StreamsRgbFramesThroughRecycledRequests) {
  auto source = openFrameSource("libcamera:0?width=640&height=480&exposure=10000&gain=2&red_gain=1.5&blue_gain=1.2");
  ASSERT_TRUE(source) << source.message();
  const AppliedSettings* applied = appliedSettings(**source);
  ASSERT_NE(applied, nullptr);
  std::printf("libcamera applied: %s\n", applied->describe().c_str());
  // Every requested control is either set or reported missing, never silently ignored.
  EXPECT_EQ(applied->applied.size() + applied->missing.size(), 5u) << applied->describe();
  Frame f, previous;
  int got = 0;
  for (int i = 0; i < 40 && got < 12; ++i) {
    const int r = (*source)->next(f, 5000);
    if (r == kErrAgain) continue;
    ASSERT_EQ(r, 0) << (*source)->lastError();
    if (got > 0) {
      EXPECT_GT(f.sequence, previous.sequence);
      EXPECT_GT(f.timestampNs, previous.timestampNs);
    }
    previous = f;
    ++got;
  }
  ASSERT_EQ(got, 12);
  // vimc's pipeline aligns the width down (640 -> 636); the frame has the negotiated size.
  EXPECT_LE(f.image.width, 640);
  EXPECT_GE(f.image.width, 600);
  EXPECT_EQ(f.image.height, 480);
  EXPECT_EQ(f.image.stride, 3 * f.image.width);
  // vimc's sensor draws a test pattern: the frame is neither blank nor flat.
  int lo = 255, hi = 0;
  for (int y = 0; y < f.image.height; y += 7)
    for (int x = 0; x < f.image.width; x += 5)
      for (int c = 0; c < 3; ++c) {
        lo = std::min<int>(lo, f.image.pixel(x, y)[c]);
        hi = std::max<int>(hi, f.image.pixel(x, y)[c]);
      }
  EXPECT_GT(hi - lo, 100);
}

TEST(LibcameraVimc, UnknownCamerasAreClearErrors) {
  auto byIndex = openFrameSource("libcamera:7");
  ASSERT_FALSE(byIndex);
  EXPECT_NE(byIndex.message().find("no camera 7"), std::string::npos) << byIndex.message();
  auto byId = openFrameSource("libcamera:/no/such/camera");
  ASSERT_FALSE(byId);
  EXPECT_NE(byId.message().find("no camera with id"), std::string::npos) << byId.message();
}

}  // namespace
}  // namespace chromocap::platform
