// The gamepad and/or mouse of input_mapping.h as virtual input devices through /dev/uinput,
// for running chromocap on a desktop Linux host (no USB gadget needed). Axes, buttons and
// hat carry the same codes the kernel's hid-input gives the USB gamepad (ABS_X..ABS_RZ
// -32767..32767, ABS_HAT0X/Y, buttons 1..16 = BTN_GAMEPAD + 0..15), so a game sees one
// controller either way. Writes are non-blocking; a failed write is counted.
#pragma once

#include "chromocap/io.h"
#include "chromocap/platform/output/input_mapping.h"
#include "chromocap/status.h"

#include <cstdint>
#include <memory>
#include <string>

namespace chromocap::platform {

struct UinputOptions {
  bool gamepad = true;
  bool mouse = false;
  std::string uinputPath = "/dev/uinput";
  MappingConfig mapping;
};

class UinputSink : public PoseSink {
 public:
  static Result<std::unique_ptr<UinputSink>> open(const UinputOptions& options);
  ~UinputSink() override;

  int publish(const TrackedPose& pose) override;
  std::string name() const override;
  std::string lastError() const override { return lastError_; }

  // /sys/class/input/inputN of each virtual device ("" when not created).
  const std::string& gamepadSysfs() const { return gamepadSys_; }
  const std::string& mouseSysfs() const { return mouseSys_; }
  std::uint64_t writeErrors() const { return writeErrors_; }

 private:
  explicit UinputSink(const UinputOptions& o) : options_(o), mouseMapper_(o.mapping) {}
  int emitGamepad(const TrackedPose& pose);
  int emitMouse(const TrackedPose& pose);

  UinputOptions options_;
  MouseMapper mouseMapper_;
  int gamepadFd_ = -1, mouseFd_ = -1;
  std::string gamepadSys_, mouseSys_, lastError_;
  std::uint64_t writeErrors_ = 0;
};

}  // namespace chromocap::platform
