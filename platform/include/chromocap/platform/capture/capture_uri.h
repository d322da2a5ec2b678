// Capture URIs: "<scheme>:<target>[?key=value&key=value...]", e.g.
//   v4l2:/dev/video0?width=640&height=480&fps=30&format=mjpeg&exposure=100&gain=40
//   libcamera:0            libcamera:/base/i2c@... (a camera id)
//   folder:/data/frames?fps=30&loop=1     video:/data/take1.mp4     recording:/data/s.ccrec
// Parsing checks the syntax and every field up front; errors name the field.
#pragma once

#include "chromocap/platform/capture/capture_settings.h"
#include "chromocap/status.h"

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace chromocap::platform {

struct CaptureUri {
  std::string scheme;
  std::string target;
  std::vector<std::pair<std::string, std::string>> params;  // in order, keys unique
};

// Syntax only: a scheme, a non-empty target, well-formed unique key=value pairs.
Result<CaptureUri> parseCaptureUri(std::string_view uri);

// The parameters of a camera URI (v4l2, libcamera) as settings. Keys: width, height, fps,
// format (auto|yuyv|mjpeg|nv12|grey|rgb24|bgr24), lock (0|1), exposure, gain, wb (kelvin),
// red_gain, blue_gain, buffers, and reconnect (0|1, v4l2 only; read by the factory).
Result<CaptureSettings> cameraSettingsFromUri(const CaptureUri& uri);

}  // namespace chromocap::platform
