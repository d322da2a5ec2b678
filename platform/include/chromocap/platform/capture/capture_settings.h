// What a capture backend is asked for. The thesis locks the camera's automatic white balance,
// exposure and gain so a glove colour maps to the same pixel values all session (§6.1.2);
// `lockAuto` does that, and the optional manual values are set after locking.
#pragma once

#include "chromocap/platform/capture/pixel_convert.h"

#include <optional>
#include <string>
#include <vector>

namespace chromocap::platform {

struct CaptureSettings {
  int width = 640;
  int height = 480;
  int fps = 30;
  std::optional<PixelFormat> format;  // empty: the first the device offers of YUYV, MJPEG, NV12, RGB24, GREY
  bool lockAuto = true;               // auto white balance, auto exposure and auto gain off
  // V4L2 units: exposure in 100 µs (V4L2_CID_EXPOSURE_ABSOLUTE); libcamera: microseconds.
  std::optional<int> exposure;
  std::optional<double> gain;               // V4L2: the driver's gain units; libcamera: analogue gain
  std::optional<int> whiteBalanceKelvin;    // V4L2_CID_WHITE_BALANCE_TEMPERATURE
  std::optional<double> redGain, blueGain;  // V4L2 red/blue balance; libcamera ColourGains
  int buffers = 4;                          // driver buffers in the mmap ring
};

// What the device actually did with the settings: for the log, the recording header and the
// appliance's status page. A camera that lacks a control is reported, not an error.
struct AppliedSettings {
  int width = 0;
  int height = 0;
  double fps = 0;
  PixelFormat format = PixelFormat::Yuyv;
  std::vector<std::string> applied;  // "exposure_auto=manual", "gain=40", ...
  std::vector<std::string> missing;  // controls the device does not have
  std::vector<std::string> failed;   // controls it has but refused, with the reason
  std::string describe() const;      // one line
};

// Implemented by the camera sources (V4L2, libcamera) so callers holding a FrameSource can
// log or record what the camera was set to.
class CaptureInfo {
 public:
  virtual ~CaptureInfo() = default;
  virtual const AppliedSettings& applied() const = 0;
};

}  // namespace chromocap::platform
