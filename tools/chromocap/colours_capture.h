// `colours fit --source URI`: the set-up photograph from a live camera (§5.2's semi-automatic
// path). The user holds the open hand in the box; every frame of a short countdown is written to
// a preview PNG with the box outlined (the §5.1-located box with --box auto, found again on each
// frame) so the user, watching the preview, sees where to hold the hand; the last frame of the
// countdown is the photograph the colours are fitted on.
#pragma once

#include "chromocap/image.h"
#include "chromocap/io.h"
#include "chromocap/status.h"

#include <functional>
#include <optional>
#include <string>

namespace chromocap::cli {

struct GloveCaptureOptions {
  int frames = 90;                  // the countdown: about 3 s at 30 fps
  double timeoutSeconds = 30;       // a source that delivers nothing for this long is an error
  std::string preview;              // PNG rewritten every previewEvery frames (empty: none)
  int previewEvery = 5;
  std::optional<ImageRegion> box;   // the drawn box; empty: located by §5.1 on each frame
};

struct GloveCapture {
  RgbImage photo;                   // the last frame of the countdown
  int frames = 0;                   // frames read
};

// Reads options.frames frames from `source`. Fails, naming source.name(), when the source
// fails (a camera unplugged), ends early or delivers nothing for timeoutSeconds, and when the
// preview cannot be written (naming the file). `progress` gets one line a second or so.
Result<GloveCapture> captureGlovePhoto(FrameSource& source, const GloveCaptureOptions& options,
                                       const std::function<void(const std::string&)>& progress = {});

// The frame with `box` outlined in white over black (two pixels wide, inside the frame).
RgbImage withBox(const RgbImageView& frame, const ImageRegion& box);

}  // namespace chromocap::cli
