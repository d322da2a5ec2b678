// Runs inside the VM (tests/vm/capture/vivid.sh) against the kernel's vivid driver, loaded
// with one capture node at CHROMOCAP_VIVID_DEVICE (default /dev/video0). Not a host test:
// it needs the driver and root (it unbinds and rebinds vivid to simulate an unplug).
#include "chromocap/platform/capture/frame_source_factory.h"
#include "chromocap/platform/capture/reconnecting_source.h"
#include "chromocap/platform/capture/recording.h"
#include "chromocap/platform/capture/v4l2_source.h"

#include <gtest/gtest.h>
#include <linux/videodev2.h>
#include <sys/ioctl.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <optional>

namespace chromocap::platform {
namespace {

std::string device() {
  const char* d = std::getenv("CHROMOCAP_VIVID_DEVICE");
  return d ? d : "/dev/video0";
}

std::string outDir() {
  const char* d = std::getenv("CHROMOCAP_VM_OUT");
  return d ? d : "/tmp";
}

std::unique_ptr<V4l2Source> openVivid(const std::string& format, int w = 640, int h = 480) {
  CaptureSettings s;
  s.width = w;
  s.height = h;
  s.fps = 30;
  if (format == "yuyv") s.format = PixelFormat::Yuyv;
  if (format == "nv12") s.format = PixelFormat::Nv12;
  if (format == "rgb24") s.format = PixelFormat::Rgb24;
  if (format == "grey") s.format = PixelFormat::Grey;
  auto r = V4l2Source::open(device(), s);
  EXPECT_TRUE(r) << r.message();
  return r ? std::move(r.value()) : nullptr;
}

// Finds one of vivid's private controls by its name.
std::optional<std::uint32_t> controlByName(int fd, const char* name) {
  v4l2_queryctrl q{};
  q.id = V4L2_CTRL_FLAG_NEXT_CTRL;
  while (ioctl(fd, VIDIOC_QUERYCTRL, &q) == 0) {
    if (std::strcmp(reinterpret_cast<const char*>(q.name), name) == 0) return q.id;
    q.id |= V4L2_CTRL_FLAG_NEXT_CTRL;
  }
  return std::nullopt;
}

void sysfsWrite(const std::string& path, const std::string& value) {
  std::ofstream f(path);
  f << value;
  f.close();
  ASSERT_TRUE(f.good()) << "writing " << value << " to " << path;
}

Frame grab(FrameSource& s) {
  Frame f;
  const int r = s.next(f, 3000);
  EXPECT_EQ(r, 0) << s.lastError();
  return f;
}

TEST(Vivid, EnumeratesTheCaptureNode) {
  const auto devices = enumerateV4l2Devices();
  auto it = std::find_if(devices.begin(), devices.end(), [](const V4l2DeviceInfo& d) { return d.path == device(); });
  ASSERT_NE(it, devices.end());
  EXPECT_EQ(it->driver, "vivid");
  EXPECT_NE(std::find(it->formats.begin(), it->formats.end(), PixelFormat::Yuyv), it->formats.end());
  EXPECT_NE(std::find(it->formats.begin(), it->formats.end(), PixelFormat::Nv12), it->formats.end());
}

TEST(Vivid, CapturesFramesWithIncreasingSequenceAndTimestamps) {
  auto source = openVivid("yuyv");
  ASSERT_TRUE(source);
  EXPECT_EQ(source->applied().width, 640);
  EXPECT_EQ(source->applied().height, 480);
  EXPECT_EQ(source->applied().format, PixelFormat::Yuyv);
  Frame previous = grab(*source);
  for (int i = 0; i < 15; ++i) {
    Frame f = grab(*source);
    EXPECT_GT(f.sequence, previous.sequence);
    EXPECT_GT(f.timestampNs, previous.timestampNs);
    EXPECT_EQ(f.image.width, 640);
    previous = f;
  }
  EXPECT_EQ(source->stats().delivered, 16u);
  EXPECT_EQ(source->stats().corrupt, 0u);
}

// vivid's default pattern is 75% colour bars (white, yellow, cyan, green, magenta, red, blue,
// black). RGB24 is what the driver drew; YUYV and NV12 go through our conversions and must
// land within rounding of it at the middle of each bar.
TEST(Vivid, ConvertedFormatsAgreeWithTheDriversRgb) {
  auto sample = [](const std::string& format) {
    std::vector<std::array<int, 3>> bars;
    auto source = openVivid(format);
    if (!source) return bars;
    Frame f = grab(*source);
    for (int bar = 0; bar < 8; ++bar) {
      const std::uint8_t* p = f.image.pixel((2 * bar + 1) * f.image.width / 16, f.image.height / 2);
      bars.push_back({p[0], p[1], p[2]});
    }
    return bars;
  };
  const auto rgb = sample("rgb24");
  ASSERT_EQ(rgb.size(), 8u);
  EXPECT_GT(rgb[5][0], 150);  // the red bar
  EXPECT_LT(rgb[5][1], 30);
  EXPECT_LT(rgb[5][2], 30);
  for (const char* format : {"yuyv", "nv12"}) {
    const auto converted = sample(format);
    ASSERT_EQ(converted.size(), 8u);
    for (int bar = 0; bar < 8; ++bar)
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(converted[bar][c], rgb[bar][c], 6) << format << " bar " << bar << " channel " << c;
  }
  const auto grey = sample("grey");
  ASSERT_EQ(grey.size(), 8u);
  EXPECT_EQ(grey[0][0], grey[0][1]);
  EXPECT_GT(grey[0][0], grey[7][0]);  // white bar brighter than black
}

// §6.1.2: auto gain is turned off and the manual gain applied; the controls vivid lacks
// (auto white balance, auto exposure, exposure) are reported as missing, not fatal.
TEST(Vivid, LocksAutoControlsAndReportsMissingOnes) {
  auto r = openFrameSource("v4l2:" + device() + "?width=640&height=480&format=yuyv&gain=37&exposure=100&reconnect=0");
  ASSERT_TRUE(r) << r.message();
  auto* source = dynamic_cast<V4l2Source*>(r->get());
  ASSERT_NE(source, nullptr);
  const AppliedSettings& a = source->applied();
  auto has = [](const std::vector<std::string>& v, const std::string& s) {
    return std::find(v.begin(), v.end(), s) != v.end();
  };
  EXPECT_TRUE(has(a.applied, "gain_auto=0")) << a.describe();
  EXPECT_TRUE(has(a.applied, "gain=37")) << a.describe();
  EXPECT_TRUE(has(a.missing, "white_balance_auto")) << a.describe();
  EXPECT_TRUE(has(a.missing, "exposure_auto")) << a.describe();
  EXPECT_TRUE(has(a.missing, "exposure")) << a.describe();
  v4l2_control c{};
  c.id = V4L2_CID_AUTOGAIN;
  ASSERT_EQ(ioctl(source->fd(), VIDIOC_G_CTRL, &c), 0);
  EXPECT_EQ(c.value, 0);
  c.id = V4L2_CID_GAIN;
  ASSERT_EQ(ioctl(source->fd(), VIDIOC_G_CTRL, &c), 0);
  EXPECT_EQ(c.value, 37);
  grab(*source);
}

TEST(Vivid, CountsDroppedFramesFromSequenceGaps) {
  auto source = openVivid("yuyv", 320, 240);
  ASSERT_TRUE(source);
  const auto id = controlByName(source->fd(), "Percentage of Dropped Buffers");
  ASSERT_TRUE(id) << "vivid has no 'Percentage of Dropped Buffers' control";
  v4l2_control c{*id, 50};
  ASSERT_EQ(ioctl(source->fd(), VIDIOC_S_CTRL, &c), 0);
  const Frame first = grab(*source);
  std::uint64_t last = first.sequence;
  for (int i = 0; i < 20; ++i) last = grab(*source).sequence;
  const CaptureStats& s = source->stats();
  EXPECT_GT(s.dropped, 0u);
  // Every sequence number between the first and last frame is either delivered or dropped.
  EXPECT_EQ(s.delivered - 1 + s.dropped, last - first.sequence);
}

// Unplug: vivid is unbound from its platform device while streaming, then bound again. The
// reconnecting wrapper reports the loss and resumes on the new node without a restart.
TEST(Vivid, ReconnectsAfterUnplug) {
  auto r = openFrameSource("v4l2:" + device() + "?width=320&height=240&format=yuyv&gain=20");
  ASSERT_TRUE(r) << r.message();
  auto* source = dynamic_cast<ReconnectingSource*>(r->get());
  ASSERT_NE(source, nullptr);
  for (int i = 0; i < 5; ++i) grab(*source);

  sysfsWrite("/sys/bus/platform/drivers/vivid/unbind", "vivid.0");
  Frame f;
  int result = 0;
  for (int i = 0; i < 10 && result != kErrNoDevice; ++i) result = source->next(f, 1000);
  ASSERT_EQ(result, kErrNoDevice) << source->lastError();
  EXPECT_FALSE(source->connected());
  EXPECT_EQ(source->disconnects(), 1u);
  // Still gone: the call waits its timeout retrying, then says so again.
  EXPECT_EQ(source->next(f, 300), kErrNoDevice);
  EXPECT_NE(source->lastError().find("waiting for the device"), std::string::npos) << source->lastError();

  sysfsWrite("/sys/bus/platform/drivers/vivid/bind", "vivid.0");
  result = kErrNoDevice;
  for (int i = 0; i < 20 && result != 0; ++i) result = source->next(f, 1000);
  ASSERT_EQ(result, 0) << source->lastError();
  EXPECT_TRUE(source->connected());
  EXPECT_EQ(source->reconnects(), 1u);
  EXPECT_EQ(f.image.width, 320);
  auto* inner = dynamic_cast<V4l2Source*>(source->inner());
  ASSERT_NE(inner, nullptr);
  v4l2_control c{V4L2_CID_GAIN, 0};
  ASSERT_EQ(ioctl(inner->fd(), VIDIOC_G_CTRL, &c), 0);
  EXPECT_EQ(c.value, 20);  // the settings were applied again to the returning device
  for (int i = 0; i < 5; ++i) grab(*source);
}

// A capture session recorded through the tee replays the same pixels, sequence numbers and
// timestamps.
TEST(Vivid, RecordingOfALiveSessionReplaysBitIdentically) {
  auto live = openFrameSource("v4l2:" + device() + "?width=320&height=240&format=yuyv&reconnect=0");
  ASSERT_TRUE(live) << live.message();
  // vivid's webcam input offers 320x180, not 320x240: record what was negotiated.
  const AppliedSettings applied = dynamic_cast<V4l2Source&>(**live).applied();
  const int w = applied.width, h = applied.height;
  EXPECT_EQ(w, 320);
  EXPECT_EQ(h, 180);
  const std::string path = outDir() + "/vivid_session.ccrec";
  RecordingTee tee(std::move(live.value()), path);  // created on the first frame
  std::vector<std::vector<std::uint8_t>> pixels;
  std::vector<std::uint64_t> seq, ts;
  for (int i = 0; i < 12; ++i) {
    Frame f = grab(tee);
    ASSERT_EQ(tee.recordingError(), "");
    ASSERT_EQ(f.image.stride, w * 3);
    pixels.emplace_back(f.image.data, f.image.data + w * h * 3);
    seq.push_back(f.sequence);
    ts.push_back(f.timestampNs);
  }
  ASSERT_TRUE(tee.finish());
  auto recording = RecordingSource::open(path);
  ASSERT_TRUE(recording) << recording.message();
  // The header carries the source and the camera settings it ran with.
  EXPECT_NE((*recording)->info().settings.find(device()), std::string::npos) << (*recording)->info().settings;
  EXPECT_NE((*recording)->info().settings.find("320x180 yuyv"), std::string::npos) << (*recording)->info().settings;
  std::unique_ptr<FrameSource> replay = std::move(recording.value());
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    Frame f;
    ASSERT_EQ(replay->next(f, 0), 0) << replay->lastError();
    EXPECT_EQ(f.sequence, seq[i]);
    EXPECT_EQ(f.timestampNs, ts[i]);
    EXPECT_EQ(0, std::memcmp(f.image.data, pixels[i].data(), pixels[i].size())) << "frame " << i;
  }
  Frame end;
  EXPECT_EQ(replay->next(end, 0), kErrEndOfStream);
}

}  // namespace
}  // namespace chromocap::platform
