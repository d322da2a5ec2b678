#include "usb_pose_reader.h"

#include "chromocap/platform/output/pose_report_codec.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <span>

namespace chromocap::hostclient {
namespace {

constexpr int kControlTimeoutMs = 1000;

// The interrupt IN endpoint of an interface, or 0.
unsigned char interruptIn(const libusb_interface_descriptor& alt) {
  for (int e = 0; e < alt.bNumEndpoints; ++e) {
    const auto& ep = alt.endpoint[e];
    if ((ep.bmAttributes & 3) == LIBUSB_TRANSFER_TYPE_INTERRUPT &&
        (ep.bEndpointAddress & LIBUSB_ENDPOINT_IN)) {
      return ep.bEndpointAddress;
    }
  }
  return 0;
}

// Asks the claimed interface for its HID report descriptor and checks it is ours.
bool isPoseInterface(libusb_device_handle* h, int iface) {
  std::array<unsigned char, 512> desc{};
  const int n = libusb_control_transfer(
      h, 0x81,  // device-to-host, standard request, recipient interface
      LIBUSB_REQUEST_GET_DESCRIPTOR, 0x2200, static_cast<std::uint16_t>(iface), desc.data(),
      desc.size(), kControlTimeoutMs);
  const auto& ours = platform::hid::kPoseDescriptor;
  return n == static_cast<int>(sizeof ours) && std::memcmp(desc.data(), ours, sizeof ours) == 0;
}

libusb_device* findDevice(libusb_device** list, ssize_t n, std::uint16_t vid, std::uint16_t pid) {
  for (ssize_t i = 0; i < n; ++i) {
    libusb_device_descriptor d{};
    if (libusb_get_device_descriptor(list[i], &d) == 0 && d.idVendor == vid &&
        d.idProduct == pid) {
      return list[i];
    }
  }
  return nullptr;
}

}  // namespace

UsbPoseReader::~UsbPoseReader() {
  if (handle_) {
    if (interface_ >= 0) libusb_release_interface(handle_, interface_);  // re-attaches usbhid
    libusb_close(handle_);
  }
  if (ctx_) libusb_exit(ctx_);
}

std::unique_ptr<UsbPoseReader> UsbPoseReader::open(std::uint16_t vid, std::uint16_t pid,
                                                   OpenError& error, std::string& message) {
  std::unique_ptr<UsbPoseReader> r(new UsbPoseReader());
  error = OpenError::kOther;
  if (int rc = libusb_init(&r->ctx_); rc != 0) {
    r->ctx_ = nullptr;
    message = std::string("libusb_init: ") + libusb_strerror(rc);
    return nullptr;
  }
  libusb_device** list = nullptr;
  const ssize_t n = libusb_get_device_list(r->ctx_, &list);
  libusb_device* dev = n > 0 ? findDevice(list, n, vid, pid) : nullptr;
  if (!dev) {
    libusb_free_device_list(list, 1);
    error = OpenError::kNoDevice;
    return nullptr;
  }
  char where[64];
  std::snprintf(where, sizeof where, "/dev/bus/usb/%03u/%03u", libusb_get_bus_number(dev),
                libusb_get_device_address(dev));
  r->description_ = where;
  const int rc = libusb_open(dev, &r->handle_);
  libusb_config_descriptor* config = nullptr;
  if (rc == 0) libusb_get_active_config_descriptor(dev, &config);
  libusb_free_device_list(list, 1);
  if (rc != 0) {
    r->handle_ = nullptr;
    error = rc == LIBUSB_ERROR_ACCESS ? OpenError::kAccess : OpenError::kOther;
    message = std::string("open ") + where + ": " + libusb_strerror(rc);
    return nullptr;
  }
  libusb_set_auto_detach_kernel_driver(r->handle_, 1);
  for (int i = 0; config && i < config->bNumInterfaces && r->interface_ < 0; ++i) {
    const auto& alt = config->interface[i].altsetting[0];
    const unsigned char ep = interruptIn(alt);
    if (alt.bInterfaceClass != LIBUSB_CLASS_HID || ep == 0) continue;
    if (libusb_claim_interface(r->handle_, alt.bInterfaceNumber) != 0) continue;
    if (isPoseInterface(r->handle_, alt.bInterfaceNumber)) {
      r->interface_ = alt.bInterfaceNumber;
      r->endpoint_ = ep;
    } else {
      libusb_release_interface(r->handle_, alt.bInterfaceNumber);
    }
  }
  if (config) libusb_free_config_descriptor(config);
  if (r->interface_ < 0) {
    error = OpenError::kNoPoseInterface;
    message = std::string(where) + ": no interface with the chromocap pose report descriptor "
              "(gadget created with pose=0, or another program holds it)";
    return nullptr;
  }
  error = OpenError::kNone;
  return r;
}

ReadResult UsbPoseReader::read(platform::hid::VendorPoseReport& out, int timeoutMs,
                               std::string& message) {
  std::array<unsigned char, 1024> buf{};
  int got = 0;
  const int rc = libusb_interrupt_transfer(handle_, endpoint_, buf.data(), buf.size(), &got,
                                           static_cast<unsigned>(timeoutMs));
  if (rc == LIBUSB_ERROR_TIMEOUT) return ReadResult::kTimeout;
  if (rc == LIBUSB_ERROR_NO_DEVICE || rc == LIBUSB_ERROR_PIPE || rc == LIBUSB_ERROR_IO) {
    message = description_ + ": " + libusb_strerror(rc);
    return ReadResult::kDisconnected;
  }
  if (rc != 0) {
    message = std::string("read: ") + libusb_strerror(rc);
    return ReadResult::kError;
  }
  auto parsed = platform::hid::parsePoseReport(
      std::span<const std::uint8_t>(buf.data(), static_cast<std::size_t>(got)));
  if (!parsed) {
    message = parsed.message();
    return ReadResult::kMalformed;
  }
  out = *parsed;
  return ReadResult::kReport;
}

}  // namespace chromocap::hostclient
