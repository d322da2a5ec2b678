#include "chromocap/platform/output/hid_gadget.h"
#include "chromocap/platform/output/hid_report_sink.h"

namespace chromocap::platform {

Result<std::unique_ptr<PoseSink>> openHidGadgetSink(const HidGadgetOptions& options,
                                                     const MappingConfig& mapping) {
  auto gadget = HidGadget::create(options);
  if (!gadget) return gadget.status();
  HidChannels ch;
  auto openNode = [&](const char* function, std::optional<HidReportWriter>& slot) -> Status {
    const std::string path = (*gadget)->devicePath(function);
    if (path.empty()) return Status::ok();
    auto w = HidReportWriter::open(path);
    if (!w) return w.status();
    slot.emplace(std::move(*w));
    return Status::ok();
  };
  for (const auto& [fn, slot] :
       {std::pair<const char*, std::optional<HidReportWriter>*>{"gamepad", &ch.gamepad},
        {"mouse", &ch.mouse}, {"pose", &ch.pose}, {"keyboard", &ch.keyboard}}) {
    if (Status s = openNode(fn, *slot); !s) return s;
  }
  const std::string name = "hid gadget " + options.gadgetName + " on " + (*gadget)->udcName();
  return std::unique_ptr<PoseSink>(
      std::make_unique<HidReportSink>(name, std::move(ch), mapping, std::move(*gadget)));
}

}  // namespace chromocap::platform
