// platform::V4l2Output's checks that need no device: settings refused up front with the
// field named, and a node that is not a V4L2 output refused with the device named. Writing
// real frames is covered on vivid by the vm_end_to_end VM test (end_to_end.sh).
#include "chromocap/platform/capture/v4l2_output.h"

#include <gtest/gtest.h>

namespace chromocap::platform {
namespace {

TEST(V4l2Output, RefusesFormatsItCannotWriteUnconverted) {
  V4l2OutputSettings s;
  s.format = PixelFormat::Yuyv;
  auto out = V4l2Output::open("/dev/null", s);
  ASSERT_FALSE(out);
  EXPECT_NE(out.message().find("yuyv"), std::string::npos) << out.message();
}

TEST(V4l2Output, RefusesAnEmptySize) {
  V4l2OutputSettings s;
  s.height = 0;
  auto out = V4l2Output::open("/dev/null", s);
  ASSERT_FALSE(out);
  EXPECT_NE(out.message().find("size"), std::string::npos) << out.message();
}

TEST(V4l2Output, NamesTheNodeThatIsNotAV4l2Device) {
  auto out = V4l2Output::open("/dev/null", V4l2OutputSettings{});
  ASSERT_FALSE(out);
  EXPECT_NE(out.message().find("/dev/null: not a V4L2 device"), std::string::npos) << out.message();
}

TEST(V4l2Output, NamesAMissingNode) {
  auto out = V4l2Output::open("/dev/chromocap-no-such-video", V4l2OutputSettings{});
  ASSERT_FALSE(out);
  EXPECT_NE(out.message().find("/dev/chromocap-no-such-video: cannot open"), std::string::npos) << out.message();
}

}  // namespace
}  // namespace chromocap::platform
