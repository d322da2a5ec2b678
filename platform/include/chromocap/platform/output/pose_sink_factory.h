// One entry point for every pose output, chosen by URI (sink_uri.h for the syntax):
//   hid:[udc]?gamepad=1&mouse=1&pose=1&keyboard=0&name=chromocap&vid=0x1209&pid=0x0001
//        &serial=0001&configfs=/sys/kernel/config
//                       the USB HID gadget (hid_gadget.h); udc empty = the first UDC
//   hidraw:/dev/hidgN?report=gamepad|mouse|pose|keyboard
//                       one report kind to a gadget node set up elsewhere (default gamepad)
//   can:<ifname>?fd=0|1&base=0x300&rate=<Hz, 0 = every pose>      SocketCAN (socketcan_sink.h)
//   uinput:gamepad | uinput:mouse | uinput:gamepad,mouse           virtual input devices
//   json:- | json:<file>                                           JSON lines (pose_json.h)
// Every error names the scheme and field ("can: base: ..."). A backend left out of this build
// (no libusbgx) fails with a message saying so.
#pragma once

#include "chromocap/io.h"
#include "chromocap/status.h"

#include <memory>
#include <string_view>

namespace chromocap::platform {

Result<std::unique_ptr<PoseSink>> openPoseSink(std::string_view uri);

}  // namespace chromocap::platform
