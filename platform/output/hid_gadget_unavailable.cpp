// HidGadget in a build without libusbgx: asking for it is an error that says so.
#include "chromocap/platform/output/hid_gadget.h"

namespace chromocap::platform {

struct HidGadget::Impl {
  std::string udc;
};

HidGadget::HidGadget(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
HidGadget::~HidGadget() = default;

Result<std::unique_ptr<HidGadget>> HidGadget::create(const HidGadgetOptions&) {
  return Result<std::unique_ptr<HidGadget>>::error(
      "hid gadget: this build has no libusbgx (install libusbgx-dev and rebuild); "
      "hidraw:/dev/hidgN still works with a gadget set up elsewhere");
}

std::string HidGadget::devicePath(std::string_view) const { return {}; }
const std::string& HidGadget::udcName() const { return impl_->udc; }
void HidGadget::persist() {}
Status HidGadget::remove(const std::string&, const std::string&) {
  return Status::error("hid gadget: this build has no libusbgx");
}

}  // namespace chromocap::platform
