// The vivid half of the end-to-end VM test: set up vivid's video loop (HDMI output -> HDMI
// capture, Documentation/admin-guide/media/vivid.rst "Video, Sliced VBI and HDMI CEC
// Looping"), play simulated glove frames into the output node through platform::V4l2Output,
// and prove that the capture node delivers exactly those pixels.
#include "e2e_vm_tool.h"

#include "chromocap/platform/capture/v4l2_output.h"
#include "chromocap/platform/capture/v4l2_source.h"
#include "chromocap/platform/png_file.h"

#include <fcntl.h>
#include <linux/videodev2.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <thread>

namespace chromocap::e2e {

namespace {

// A vivid control found by its name (the custom controls' IDs are driver-private).
std::uint32_t findControl(int fd, const char* name) {
  v4l2_queryctrl q{};
  q.id = V4L2_CTRL_FLAG_NEXT_CTRL;
  while (::ioctl(fd, VIDIOC_QUERYCTRL, &q) == 0) {
    if (std::strcmp(reinterpret_cast<const char*>(q.name), name) == 0) return q.id;
    q.id |= V4L2_CTRL_FLAG_NEXT_CTRL;
  }
  fail(std::string("vivid has no control '") + name + "'");
}

void setControl(int fd, const char* name, int value) {
  v4l2_control c{findControl(fd, name), value};
  if (::ioctl(fd, VIDIOC_S_CTRL, &c) != 0) fail(std::string("VIDIOC_S_CTRL ") + name + ": " + std::strerror(errno));
  v4l2_control back{c.id, 0};
  ::ioctl(fd, VIDIOC_G_CTRL, &back);
  check(back.value == value, std::string("control '") + name + "' = " + std::to_string(back.value));
}

// Selects the node's first input/output and checks it is HDMI: vivid loops only HDMI to
// HDMI (or S-Video to S-Video), so the module must have been loaded with HDMI types.
void selectHdmi(int fd, bool capture) {
  char name[32] = {};
  int index = 0;
  if (capture) {
    v4l2_input in{};
    if (::ioctl(fd, VIDIOC_ENUMINPUT, &in) != 0 || ::ioctl(fd, VIDIOC_S_INPUT, &index) != 0)
      fail("select capture input 0");
    std::memcpy(name, in.name, sizeof name - 1);
  } else {
    v4l2_output out{};
    if (::ioctl(fd, VIDIOC_ENUMOUTPUT, &out) != 0 || ::ioctl(fd, VIDIOC_S_OUTPUT, &index) != 0)
      fail("select output 0");
    std::memcpy(name, out.name, sizeof name - 1);
  }
  check(std::strncmp(name, "HDMI", 4) == 0, std::string(capture ? "input" : "output") + " 0 is " + name);
}

std::vector<RgbImage> loadFrames(const std::string& dir) {
  std::vector<std::string> paths;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".png") paths.push_back(e.path());
  std::sort(paths.begin(), paths.end());
  std::vector<RgbImage> frames;
  for (const std::string& p : paths) {
    Result<RgbImage> img = platform::readPng(p);
    if (!img) fail(img.message());
    frames.push_back(std::move(img.value()));
  }
  if (frames.empty()) fail("no PNG frames in " + dir);
  return frames;
}

void touch(const std::string& path) {
  if (std::FILE* f = std::fopen(path.c_str(), "w")) std::fclose(f);
}

bool samePixels(const RgbImageView& a, const RgbImage& b) {
  if (a.width != b.width() || a.height != b.height()) return false;
  for (int y = 0; y < a.height; ++y)
    if (std::memcmp(a.row(y), b.view().row(y), static_cast<std::size_t>(3 * a.width)) != 0) return false;
  return true;
}

}  // namespace

int setLoop(const std::string& captureNode, bool on) {
  const int cap = ::open(captureNode.c_str(), O_RDWR);
  if (cap < 0) fail("open " + captureNode);
  selectHdmi(cap, true);
  setControl(cap, "OSD Text Mode", 2);  // 2 = None: no counters drawn over the looped picture
  setControl(cap, "Loop Video", on ? 1 : 0);
  ::close(cap);
  return 0;
}

int play(const std::string& outputNode, const std::string& framesDir, int holdMs,
         const std::string& readyFile) {
  const std::vector<RgbImage> frames = loadFrames(framesDir);
  const int outFd = ::open(outputNode.c_str(), O_RDWR);
  if (outFd < 0) fail("open " + outputNode);
  selectHdmi(outFd, false);
  ::close(outFd);

  platform::V4l2OutputSettings settings;
  settings.width = frames[0].width();
  settings.height = frames[0].height();
  auto out = platform::V4l2Output::open(outputNode, settings);
  if (!out) fail(out.message());
  check(true, "output " + outputNode + ": " + std::to_string(settings.width) + "x" +
                  std::to_string(settings.height) + " rgb24, " + std::to_string(frames.size()) + " frames");
  // vivid shows the oldest queued output buffer and keeps the last one on screen until a
  // newer one is queued, so one write per simulated frame holds it for holdMs.
  for (std::size_t i = 0;; ++i) {
    const RgbImage& f = frames[i % frames.size()];
    if (int r = (*out)->write(f.view(), 2000); r != 0) fail("write: " + (*out)->lastError());
    if (i == 1) touch(readyFile);  // two frames queued: vivid is streaming
    std::this_thread::sleep_for(std::chrono::milliseconds(holdMs));
  }
}

int grab(const std::string& captureNode, const std::string& framesDir, int count, bool expectLooped) {
  const std::vector<RgbImage> frames = loadFrames(framesDir);
  platform::CaptureSettings settings;
  settings.width = frames[0].width();
  settings.height = frames[0].height();
  settings.format = platform::PixelFormat::Rgb24;
  auto source = platform::V4l2Source::open(captureNode, settings);
  if (!source) fail(source.message());
  int matched = 0;
  Frame f;
  for (int i = 0; i < count; ++i) {
    if ((*source)->next(f, 3000) != 0) fail("capture: " + (*source)->lastError());
    for (const RgbImage& want : frames) {
      if (samePixels(f.image, want)) {
        ++matched;
        break;
      }
    }
    if (!expectLooped && matched > 0) fail("with the loop off, a captured frame equals a written frame");
    if (expectLooped && matched <= i) {
      platform::writePng("unmatched-capture.png", f.image);
      fail("captured frame " + std::to_string(f.sequence) +
           " is none of the written frames (vivid draws its Noise pattern when the loop "
           "conditions fail; saved as unmatched-capture.png)");
    }
  }
  if (!expectLooped) {
    check(true, "loop off: " + std::to_string(count) + " captured frames are vivid's own pattern, none a written frame");
    return 0;
  }
  check(true, std::to_string(matched) + " captured frames equal written frames pixel for pixel");
  return 0;
}

}  // namespace chromocap::e2e
