// One entry point from a capture URI (capture_uri.h) to a running frame source:
//   v4l2:<device>[?...]       V4l2Source, wrapped in a ReconnectingSource unless reconnect=0
//   libcamera:<index|id>[?...] LibcameraSource (when built with libcamera)
//   folder:<dir>[?fps=&loop=]  images via OpenCV
//   video:<file>[?loop=]       video via OpenCV
//   recording:<file>[?loop=]   a chromocap recording
// Unknown schemes, unknown or malformed fields, and backends missing from this build give an
// error naming the field or the missing library.
#pragma once

#include "chromocap/io.h"
#include "chromocap/platform/capture/capture_settings.h"
#include "chromocap/status.h"

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace chromocap::platform {

Result<std::unique_ptr<FrameSource>> openFrameSource(std::string_view uri);

// What a camera source (also inside a ReconnectingSource) was set to; nullptr for files,
// recordings and a disconnected camera.
const AppliedSettings* appliedSettings(FrameSource& source);

// The schemes this build can open (e.g. for --help): "v4l2", "folder", ...
std::vector<std::string> availableCaptureSchemes();

}  // namespace chromocap::platform
