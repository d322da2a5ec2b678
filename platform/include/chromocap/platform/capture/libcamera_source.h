// A camera through libcamera (Debian 12 ships 0.0.3): a processed stream at the requested
// size in an RGB format, with AWB and AE turned off and exposure, analogue gain and colour
// gains set manually (§6.1.2). Requests are recycled; the frame buffer is mapped once and
// converted (or, for packed RGB888, copied) into a buffer the source owns.
// Compiled when libcamera is found (CHROMOCAP_HAVE_LIBCAMERA); open() says so otherwise.
#pragma once

#include "chromocap/io.h"
#include "chromocap/platform/capture/capture_settings.h"
#include "chromocap/status.h"

#include <memory>
#include <string>
#include <vector>

namespace chromocap::platform {

struct LibcameraCameraInfo {
  std::string id;
  std::string model;
};

// Cameras libcamera sees (empty when libcamera is absent or finds none).
std::vector<LibcameraCameraInfo> enumerateLibcameraCameras();

// `camera` is an index into enumerateLibcameraCameras() or a camera id.
Result<std::unique_ptr<FrameSource>> openLibcameraSource(const std::string& camera,
                                                         const CaptureSettings& settings);

}  // namespace chromocap::platform
