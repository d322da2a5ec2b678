// Private helpers shared by the V4L2 files.
#pragma once

#include "chromocap/platform/capture/capture_settings.h"

#include <linux/videodev2.h>

#include <cstdint>
#include <optional>
#include <string>

namespace chromocap::platform::v4l2 {

// ioctl that retries on EINTR; returns 0 or -errno.
int xioctl(int fd, unsigned long request, void* arg);
std::string errnoText(int negErrno);

std::optional<PixelFormat> fromFourcc(std::uint32_t fourcc);
std::uint32_t toFourcc(PixelFormat format);

// Locks the automatic controls and sets the manual values (§6.1.2), recording in `applied`
// what was set, what the device lacks and what it refused.
void applyControls(int fd, const CaptureSettings& settings, AppliedSettings& applied);

}  // namespace chromocap::platform::v4l2
