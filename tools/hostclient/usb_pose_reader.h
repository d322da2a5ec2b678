// Finds a chromocap gadget with libusb, claims its vendor pose interface (identified by its
// HID report descriptor: usage page 0xFF00, usage 1 — not by a fixed interface number) and
// reads VendorPoseReports from its interrupt IN endpoint.
#pragma once

#include "chromocap/platform/output/hid_reports.h"

#include <libusb.h>

#include <cstdint>
#include <memory>
#include <string>

namespace chromocap::hostclient {

enum class OpenError { kNone, kNoDevice, kAccess, kNoPoseInterface, kOther };
enum class ReadResult { kReport, kTimeout, kDisconnected, kMalformed, kError };

class UsbPoseReader {
 public:
  ~UsbPoseReader();
  // On failure returns null with `error` and a message in `message`.
  static std::unique_ptr<UsbPoseReader> open(std::uint16_t vid, std::uint16_t pid,
                                             OpenError& error, std::string& message);

  ReadResult read(platform::hid::VendorPoseReport& out, int timeoutMs, std::string& message);
  const std::string& description() const { return description_; }

 private:
  UsbPoseReader() = default;
  libusb_context* ctx_ = nullptr;
  libusb_device_handle* handle_ = nullptr;
  int interface_ = -1;
  unsigned char endpoint_ = 0;
  std::string description_;
};

}  // namespace chromocap::hostclient
