// The chromocap USB HID gadget, set up through Linux configfs with libusbgx: a composite
// device (usb_ids.h) with the functions of hid_reports.h (gamepad, mouse, vendor pose, and a
// boot keyboard only when asked for), bound to a UDC. Needs root, configfs mounted at
// `configfsRoot` and the libcomposite + usb_f_hid modules; on a desktop without a device-mode
// port, dummy_hcd provides a UDC (dummy_udc.0) whose host side is this same machine.
//
// Set-up is all-or-nothing: on any failure what was created is removed again and the error
// names the step. A gadget of the same name left behind by a crashed run is removed first.
// The destructor unbinds the UDC and removes the gadget from configfs.
// Built only with libusbgx (CHROMOCAP_HAVE_LIBUSBGX); without it create() says so.
#pragma once

#include "chromocap/io.h"
#include "chromocap/platform/output/input_mapping.h"
#include "chromocap/platform/output/usb_ids.h"
#include "chromocap/status.h"

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

namespace chromocap::platform {

struct HidGadgetOptions {
  std::string udc;                       // empty: the first UDC the kernel lists
  std::string gadgetName = "chromocap";  // configfs: usb_gadget/<gadgetName>
  std::string configfsRoot = "/sys/kernel/config";
  bool gamepad = true, mouse = true, pose = true, keyboard = false;
  std::uint16_t vendorId = usb::kVendorId;
  std::uint16_t productId = usb::kProductId;
  std::string serial = "0001";
};

class HidGadget {
 public:
  static Result<std::unique_ptr<HidGadget>> create(const HidGadgetOptions& options);
  ~HidGadget();
  HidGadget(const HidGadget&) = delete;
  HidGadget& operator=(const HidGadget&) = delete;

  // The /dev/hidgN node of a function ("gamepad", "mouse", "pose", "keyboard"); empty when
  // that function was not created.
  std::string devicePath(std::string_view function) const;
  const std::string& udcName() const;
  // Leaves the gadget bound in configfs when this object is destroyed: the root-only set-up
  // program (firmware/gadget_main.cpp) creates it and exits; the unprivileged service then
  // writes to its /dev/hidgN nodes.
  void persist();
  // Unbinds and removes a gadget left in configfs (by persist()); ok when there is none.
  static Status remove(const std::string& configfsRoot, const std::string& gadgetName);

  struct Impl;

 private:
  explicit HidGadget(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// Creates the gadget and a HidReportSink writing to its nodes.
Result<std::unique_ptr<PoseSink>> openHidGadgetSink(const HidGadgetOptions& options,
                                                     const MappingConfig& mapping);

}  // namespace chromocap::platform
