#include "chromocap/platform/output/pose_sink_factory.h"

#include "chromocap/platform/output/hid_gadget.h"
#include "chromocap/platform/output/hid_report_sink.h"
#include "chromocap/platform/output/json_lines_sink.h"
#include "chromocap/platform/output/sink_uri.h"
#include "chromocap/platform/output/socketcan_sink.h"
#include "chromocap/platform/output/uinput_sink.h"

namespace chromocap::platform {
namespace {

using SinkResult = Result<std::unique_ptr<PoseSink>>;

template <typename T>
SinkResult upcast(Result<std::unique_ptr<T>> r) {
  if (!r) return r.status();
  return std::unique_ptr<PoseSink>(std::move(*r));
}

SinkResult openHid(const SinkUri& u) {
  if (Status s = u.checkKeys({"gamepad", "mouse", "pose", "keyboard", "name", "vid", "pid",
                              "serial", "configfs"});
      !s) {
    return s;
  }
  HidGadgetOptions o;
  o.udc = u.path();
  for (auto [key, flag] : {std::pair{"gamepad", &o.gamepad}, {"mouse", &o.mouse},
                           {"pose", &o.pose}, {"keyboard", &o.keyboard}}) {
    auto v = u.getBool(key, *flag);
    if (!v) return v.status();
    *flag = *v;
  }
  for (auto [key, id] : {std::pair{"vid", &o.vendorId}, {"pid", &o.productId}}) {
    auto v = u.getInt(key, *id, 0, 0xFFFF);
    if (!v) return v.status();
    *id = static_cast<std::uint16_t>(*v);
  }
  o.gadgetName = u.get("name").value_or(o.gadgetName);
  o.serial = u.get("serial").value_or(o.serial);
  o.configfsRoot = u.get("configfs").value_or(o.configfsRoot);
  if (o.gadgetName.empty() || o.gadgetName.find('/') != std::string::npos) {
    return SinkResult::error("hid: name: '" + o.gadgetName + "' is not a configfs name");
  }
  return openHidGadgetSink(o, MappingConfig{});
}

SinkResult openHidraw(const SinkUri& u) {
  if (Status s = u.checkKeys({"report"}); !s) return s;
  if (u.path().empty()) return SinkResult::error("hidraw: path: empty (e.g. hidraw:/dev/hidg0)");
  const std::string report = u.get("report").value_or("gamepad");
  HidChannels ch;
  std::optional<HidReportWriter>* slot = report == "gamepad"    ? &ch.gamepad
                                         : report == "mouse"    ? &ch.mouse
                                         : report == "pose"     ? &ch.pose
                                         : report == "keyboard" ? &ch.keyboard
                                                                : nullptr;
  if (!slot) {
    return SinkResult::error("hidraw: report: expected gamepad, mouse, pose or keyboard, got '" +
                             report + "'");
  }
  auto w = HidReportWriter::open(u.path());
  if (!w) return w.status();
  slot->emplace(std::move(*w));
  return std::unique_ptr<PoseSink>(std::make_unique<HidReportSink>(
      "hidraw " + u.path() + " (" + report + ")", std::move(ch), MappingConfig{}));
}

SinkResult openCan(const SinkUri& u) {
  if (Status s = u.checkKeys({"fd", "base", "rate"}); !s) return s;
  CanSinkOptions o;
  o.interface = u.path();
  if (o.interface.empty()) return SinkResult::error("can: interface: empty (e.g. can:vcan0)");
  auto fd = u.getBool("fd", false);
  if (!fd) return fd.status();
  auto base = u.getInt("base", can::kDefaultBaseId, 0, can::kMaxStandardId - (can::kIdSpan - 1));
  if (!base) return base.status();
  auto rate = u.getDouble("rate", 0.0, 0.0, 10000.0);
  if (!rate) return rate.status();
  o.fd = *fd;
  o.baseId = static_cast<std::uint32_t>(*base);
  o.rateHz = *rate;
  return upcast(SocketCanSink::open(o));
}

SinkResult openUinput(const SinkUri& u) {
  if (Status s = u.checkKeys({}); !s) return s;
  UinputOptions o;
  o.gamepad = o.mouse = false;
  std::string_view rest = u.path();
  while (!rest.empty()) {
    const auto comma = rest.find(',');
    const std::string_view dev = rest.substr(0, comma);
    if (dev == "gamepad") o.gamepad = true;
    else if (dev == "mouse") o.mouse = true;
    else return SinkResult::error("uinput: device: expected gamepad or mouse, got '" +
                                  std::string(dev) + "'");
    rest = comma == std::string_view::npos ? std::string_view{} : rest.substr(comma + 1);
  }
  if (!o.gamepad && !o.mouse) return SinkResult::error("uinput: device: empty (gamepad, mouse)");
  return upcast(UinputSink::open(o));
}

}  // namespace

Result<std::unique_ptr<PoseSink>> openPoseSink(std::string_view uri) {
  auto parsed = SinkUri::parse(uri);
  if (!parsed) return parsed.status();
  const SinkUri& u = *parsed;
  if (u.scheme() == "hid") return openHid(u);
  if (u.scheme() == "hidraw") return openHidraw(u);
  if (u.scheme() == "can") return openCan(u);
  if (u.scheme() == "uinput") return openUinput(u);
  if (u.scheme() == "json") {
    if (Status s = u.checkKeys({}); !s) return s;
    return upcast(JsonLinesSink::open(u.path()));
  }
  return SinkResult::error("sink: scheme: unknown '" + u.scheme() +
                           "' (hid, hidraw, can, uinput, json)");
}

}  // namespace chromocap::platform
