#include "colours_capture.h"

#include "uniformity_locator.h"

#include "chromocap/platform/png_file.h"

#include <algorithm>
#include <chrono>
#include <cstring>

namespace chromocap::cli {

RgbImage withBox(const RgbImageView& frame, const ImageRegion& box) {
  RgbImage out(frame.width, frame.height);
  for (int y = 0; y < frame.height; ++y) std::memcpy(out.pixel(0, y), frame.row(y), 3 * static_cast<std::size_t>(frame.width));
  const ImageRegion b = box.clippedTo(frame.width, frame.height);
  if (b.empty()) return out;
  auto paint = [&](int x, int y, std::uint8_t v) {
    if (x < 0 || y < 0 || x >= frame.width || y >= frame.height) return;
    std::uint8_t* p = out.pixel(x, y);
    p[0] = p[1] = p[2] = v;
  };
  for (int ring = 0; ring < 4; ++ring) {  // white inner rings, black outer: visible on any scene
    const std::uint8_t v = ring < 2 ? 255 : 0;
    const int x0 = b.x0 + 1 - ring, y0 = b.y0 + 1 - ring, x1 = b.x1 - 2 + ring, y1 = b.y1 - 2 + ring;
    for (int x = x0; x <= x1; ++x) paint(x, y0, v), paint(x, y1, v);
    for (int y = y0; y <= y1; ++y) paint(x0, y, v), paint(x1, y, v);
  }
  return out;
}

Result<GloveCapture> captureGlovePhoto(FrameSource& source, const GloveCaptureOptions& options,
                                       const std::function<void(const std::string&)>& progress) {
  if (options.frames < 1) return Status::error("--countdown: must be at least 1 frame");
  using Clock = std::chrono::steady_clock;
  GloveCapture out;
  Frame frame;
  Clock::time_point lastFrame = Clock::now();
  const auto timeout = std::chrono::duration<double>(options.timeoutSeconds);
  while (out.frames < options.frames) {
    const int rc = source.next(frame, 200);
    if (rc == kErrAgain) {
      if (Clock::now() - lastFrame > timeout)
        return Status::error(source.name() + ": no frame for " + std::to_string(static_cast<int>(options.timeoutSeconds)) +
                             " s (after " + std::to_string(out.frames) + " frames)");
      continue;
    }
    if (rc == kErrEndOfStream)
      return Status::error(source.name() + ": the stream ended after " + std::to_string(out.frames) + " of the " +
                           std::to_string(options.frames) + " countdown frames (use --countdown " +
                           std::to_string(std::max(out.frames, 1)) + ")");
    if (rc == kErrNoDevice)
      return Status::error(source.name() + ": the device vanished (" + source.lastError() + ") after " +
                           std::to_string(out.frames) + " frames");
    if (rc != 0) return Status::error(source.name() + ": " + source.lastError());
    lastFrame = Clock::now();
    ++out.frames;
    const bool last = out.frames == options.frames;
    if (!options.preview.empty() && (last || out.frames % options.previewEvery == 1)) {
      ImageRegion box = options.box.value_or(ImageRegion{});
      if (!options.box) {
        Result<calib::LocatedGlove> located = calib::locateGloveByUniformity(frame.image);
        if (located) box = located->box;  // nothing located yet: the preview shows no box
      }
      if (Status s = platform::writePng(options.preview, withBox(frame.image, box).view()); !s)
        return Status::error("--preview: " + s.message());
    }
    if (progress && (out.frames % 30 == 0 || last))
      progress(std::to_string(options.frames - out.frames) + " frames to go: hold the open hand in the box");
    if (last) {
      out.photo = RgbImage(frame.image.width, frame.image.height);
      for (int y = 0; y < frame.image.height; ++y)
        std::memcpy(out.photo.pixel(0, y), frame.image.row(y), 3 * static_cast<std::size_t>(frame.image.width));
    }
  }
  return out;
}

}  // namespace chromocap::cli
