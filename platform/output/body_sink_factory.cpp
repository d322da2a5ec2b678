#include "chromocap/platform/output/body_sink.h"

#include "chromocap/platform/output/body_can.h"
#include "chromocap/platform/output/json_lines_sink.h"
#include "chromocap/platform/output/sink_uri.h"
#include "chromocap/platform/output/socketcan_sink.h"

#include <string>

namespace chromocap::platform {
namespace {

using BodySinkResult = Result<std::unique_ptr<BodySink>>;

template <typename T>
BodySinkResult upcast(Result<std::unique_ptr<T>> r) {
  if (!r) return r.status();
  return std::unique_ptr<BodySink>(std::move(*r));
}

BodySinkResult openCan(const SinkUri& u) {
  if (Status s = u.checkKeys({"fd", "base", "rate"}); !s) return s;
  CanSinkOptions o;
  o.interface = u.path();
  if (o.interface.empty()) return BodySinkResult::error("can: interface: empty (e.g. can:vcan0)");
  auto base = u.getInt("base", can::kDefaultBaseId, 0, can::kMaxBodyBaseId);
  if (!base) return base.status();
  auto fd = u.getBool("fd", false);  // the body's frames are classic either way (body_can.h)
  if (!fd) return fd.status();
  auto rate = u.getDouble("rate", 0.0, 0.0, 10000.0);
  if (!rate) return rate.status();
  o.baseId = static_cast<std::uint32_t>(*base);
  o.fd = *fd;
  o.rateHz = *rate;
  return upcast(SocketCanSink::open(o));
}

}  // namespace

Result<std::unique_ptr<BodySink>> openBodySink(std::string_view uri) {
  auto parsed = SinkUri::parse(uri);
  if (!parsed) return parsed.status();
  const SinkUri& u = *parsed;
  if (u.scheme() == "can") return openCan(u);
  if (u.scheme() == "json") {
    if (Status s = u.checkKeys({}); !s) return s;
    return upcast(JsonLinesSink::open(u.path()));
  }
  if (u.scheme() == "hid" || u.scheme() == "hidraw" || u.scheme() == "uinput")
    return BodySinkResult::error(u.scheme() + ": the body has no HID or input-device mapping (the vendor pose report "
                                 "and the gamepad, mouse and keyboard mappings are a hand's; docs/BODY.md): use json: or can:");
  return BodySinkResult::error("sink: scheme: unknown '" + u.scheme() + "' (a body goes to json or can)");
}

}  // namespace chromocap::platform
