// HidGadget with libusbgx (compiled only when CHROMOCAP_HAVE_LIBUSBGX).
#include "chromocap/platform/output/hid_gadget.h"

#include "chromocap/platform/output/hid_reports.h"

#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <usbg/function/hid.h>
#include <usbg/usbg.h>

#include <fstream>
#include <map>
#include <vector>

namespace chromocap::platform {

struct HidGadget::Impl {
  usbg_state* state = nullptr;
  usbg_gadget* gadget = nullptr;
  bool enabled = false;
  bool persist = false;
  std::string udc;
  std::map<std::string, std::string, std::less<>> nodes;

  ~Impl() {
    if (gadget && !persist) {
      if (enabled) usbg_disable_gadget(gadget);
      usbg_rm_gadget(gadget, USBG_RM_RECURSE);
    }
    if (state) usbg_cleanup(state);
  }
};

namespace {

std::string usbgError(const std::string& step, int rc) {
  return "hid gadget: " + step + ": " + usbg_strerror(static_cast<usbg_error>(rc));
}

// /dev node of a character device, from sysfs' uevent (DEVNAME=hidg0). devtmpfs normally
// creates it; where /dev is not devtmpfs we create the node ourselves.
Result<std::string> nodeFor(dev_t dev) {
  const std::string sys = "/sys/dev/char/" + std::to_string(major(dev)) + ":" +
                          std::to_string(minor(dev)) + "/uevent";
  std::ifstream in(sys);
  std::string line, name;
  while (std::getline(in, line)) {
    if (line.rfind("DEVNAME=", 0) == 0) name = line.substr(8);
  }
  if (name.empty()) return Result<std::string>::error("hid gadget: no DEVNAME in " + sys);
  const std::string path = "/dev/" + name;
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0 && ::mknod(path.c_str(), S_IFCHR | 0600, dev) != 0) {
    return Result<std::string>::error("hid gadget: " + path + " missing and mknod failed");
  }
  return path;
}

void removeStale(usbg_state* s, const std::string& name) {
  if (usbg_gadget* old = usbg_get_gadget(s, name.c_str())) {
    usbg_disable_gadget(old);
    usbg_rm_gadget(old, USBG_RM_RECURSE);
  }
}

Status addFunction(HidGadget::Impl& g, usbg_config* config, const hid::HidFunctionSpec& spec,
                   std::vector<std::pair<std::string, usbg_function*>>& made) {
  std::vector<char> desc(spec.descriptor.begin(), spec.descriptor.end());
  usbg_f_hid_attrs attrs{};
  attrs.protocol = spec.protocol;
  attrs.subclass = spec.subclass;
  attrs.report_length = spec.reportLength;
  attrs.report_desc = {desc.data(), static_cast<unsigned>(desc.size())};
  usbg_function* f = nullptr;
  int rc = usbg_create_function(g.gadget, USBG_F_HID, spec.name, &attrs, &f);
  if (rc != USBG_SUCCESS) return Status::error(usbgError(std::string("create hid.") + spec.name, rc));
  rc = usbg_add_config_function(config, spec.name, f);
  if (rc != USBG_SUCCESS) return Status::error(usbgError(std::string("add ") + spec.name, rc));
  made.emplace_back(spec.name, f);
  return Status::ok();
}

Status buildGadget(HidGadget::Impl& g, const HidGadgetOptions& o) {
  removeStale(g.state, o.gadgetName);
  usbg_gadget_attrs ga{};
  ga.bcdUSB = 0x0200;
  ga.bMaxPacketSize0 = 64;
  ga.idVendor = o.vendorId;
  ga.idProduct = o.productId;
  ga.bcdDevice = usb::kDeviceBcd;
  std::string manufacturer = usb::kManufacturer, product = usb::kProduct, serial = o.serial;
  usbg_gadget_strs gs{manufacturer.data(), product.data(), serial.data()};
  int rc = usbg_create_gadget(g.state, o.gadgetName.c_str(), &ga, &gs, &g.gadget);
  if (rc != USBG_SUCCESS) return Status::error(usbgError("create gadget " + o.gadgetName, rc));

  std::string label = "chromocap";
  usbg_config_attrs ca{0x80, 50};  // bus-powered, 100 mA
  usbg_config_strs cs{label.data()};
  usbg_config* config = nullptr;
  rc = usbg_create_config(g.gadget, 1, "c", &ca, &cs, &config);
  if (rc != USBG_SUCCESS) return Status::error(usbgError("create config", rc));

  // Order fixes the interface numbers: gamepad 0, mouse 1, pose 2, keyboard 3.
  std::vector<std::pair<std::string, usbg_function*>> made;
  const std::pair<bool, const hid::HidFunctionSpec*> wanted[] = {
      {o.gamepad, &hid::kGamepadFunction}, {o.mouse, &hid::kMouseFunction},
      {o.pose, &hid::kPoseFunction}, {o.keyboard, &hid::kKeyboardFunction}};
  for (const auto& [on, spec] : wanted) {
    if (!on) continue;
    if (Status s = addFunction(g, config, *spec, made); !s) return s;
  }
  if (made.empty()) return Status::error("hid gadget: no function enabled");

  usbg_udc* udc = o.udc.empty() ? usbg_get_first_udc(g.state) : usbg_get_udc(g.state, o.udc.c_str());
  if (!udc) {
    return Status::error(o.udc.empty() ? "hid gadget: udc: no USB device controller "
                                         "(is a device-mode port or dummy_hcd loaded?)"
                                       : "hid gadget: udc: '" + o.udc + "' not found");
  }
  rc = usbg_enable_gadget(g.gadget, udc);
  if (rc != USBG_SUCCESS) return Status::error(usbgError("bind to UDC", rc));
  g.enabled = true;
  g.udc = usbg_get_udc_name(udc);

  for (const auto& [name, f] : made) {
    dev_t dev{};
    rc = usbg_f_hid_get_dev(usbg_to_hid_function(f), &dev);
    if (rc != USBG_SUCCESS) return Status::error(usbgError("read hid." + name + "/dev", rc));
    auto node = nodeFor(dev);
    if (!node) return node.status();
    g.nodes[name] = *node;
  }
  return Status::ok();
}

}  // namespace

HidGadget::HidGadget(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
HidGadget::~HidGadget() = default;

Result<std::unique_ptr<HidGadget>> HidGadget::create(const HidGadgetOptions& o) {
  auto impl = std::make_unique<Impl>();
  const int rc = usbg_init(o.configfsRoot.c_str(), &impl->state);
  if (rc != USBG_SUCCESS) {
    impl->state = nullptr;
    return Result<std::unique_ptr<HidGadget>>::error(
        usbgError("configfs at " + o.configfsRoot +
                      " (mounted? libcomposite loaded? root?)", rc));
  }
  if (Status s = buildGadget(*impl, o); !s) return s;  // ~Impl removes what was made
  return std::unique_ptr<HidGadget>(new HidGadget(std::move(impl)));
}

std::string HidGadget::devicePath(std::string_view function) const {
  const auto it = impl_->nodes.find(function);
  return it == impl_->nodes.end() ? std::string() : it->second;
}

const std::string& HidGadget::udcName() const { return impl_->udc; }

void HidGadget::persist() { impl_->persist = true; }

Status HidGadget::remove(const std::string& configfsRoot, const std::string& gadgetName) {
  usbg_state* state = nullptr;
  const int rc = usbg_init(configfsRoot.c_str(), &state);
  if (rc != USBG_SUCCESS) return Status::error(usbgError("configfs at " + configfsRoot, rc));
  removeStale(state, gadgetName);
  const bool gone = usbg_get_gadget(state, gadgetName.c_str()) == nullptr;
  usbg_cleanup(state);
  return gone ? Status::ok() : Status::error("hid gadget: could not remove " + gadgetName);
}

}  // namespace chromocap::platform
