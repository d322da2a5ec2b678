#include "chromocap/platform/capture/capture_uri.h"

#include <charconv>
#include <cstdlib>

namespace chromocap::platform {

namespace {

Result<int> parseInt(const std::string& key, const std::string& v, int lo, int hi) {
  int out = 0;
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
  if (ec != std::errc() || end != v.data() + v.size())
    return Status::error("field '" + key + "': '" + v + "' is not an integer");
  if (out < lo || out > hi)
    return Status::error("field '" + key + "': " + v + " is outside [" + std::to_string(lo) + ", " +
                         std::to_string(hi) + "]");
  return out;
}

Result<double> parseNumber(const std::string& key, const std::string& v, double lo, double hi) {
  char* end = nullptr;
  const double out = v.empty() ? 0 : std::strtod(v.c_str(), &end);
  if (v.empty() || end != v.c_str() + v.size())
    return Status::error("field '" + key + "': '" + v + "' is not a number");
  if (!(out >= lo && out <= hi))
    return Status::error("field '" + key + "': " + v + " is outside [" + std::to_string(lo) + ", " +
                         std::to_string(hi) + "]");
  return out;
}

Result<bool> parseBool(const std::string& key, const std::string& v) {
  if (v == "1" || v == "true" || v == "yes" || v == "on") return true;
  if (v == "0" || v == "false" || v == "no" || v == "off") return false;
  return Status::error("field '" + key + "': '" + v + "' is not a boolean (0 or 1)");
}

Result<std::optional<PixelFormat>> parseFormat(const std::string& v) {
  if (v == "auto") return std::optional<PixelFormat>();
  for (PixelFormat f : {PixelFormat::Yuyv, PixelFormat::Mjpeg, PixelFormat::Nv12, PixelFormat::Grey,
                        PixelFormat::Rgb24, PixelFormat::Bgr24})
    if (v == pixelFormatName(f)) return std::optional<PixelFormat>(f);
  return Status::error("field 'format': '" + v + "' is not one of auto, yuyv, mjpeg, nv12, grey, rgb24, bgr24");
}

}  // namespace

Result<CaptureUri> parseCaptureUri(std::string_view uri) {
  const std::string text(uri);
  const auto colon = text.find(':');
  if (colon == std::string::npos || colon == 0)
    return Status::error("capture URI '" + text + "': expected <scheme>:<target>[?key=value&...]");
  CaptureUri out;
  out.scheme = text.substr(0, colon);
  const auto query = text.find('?', colon + 1);
  out.target = text.substr(colon + 1, query == std::string::npos ? std::string::npos : query - colon - 1);
  if (out.target.empty()) return Status::error("capture URI '" + text + "': the " + out.scheme + " target is empty");
  if (query == std::string::npos) return out;
  std::string_view rest(text);
  rest.remove_prefix(query + 1);
  while (!rest.empty()) {
    const auto amp = rest.find('&');
    const std::string_view pair = rest.substr(0, amp);
    rest = amp == std::string_view::npos ? std::string_view() : rest.substr(amp + 1);
    const auto eq = pair.find('=');
    if (pair.empty() || eq == std::string_view::npos || eq == 0)
      return Status::error("capture URI '" + text + "': field '" + std::string(pair) + "' is not key=value");
    std::string key(pair.substr(0, eq));
    for (const auto& kv : out.params)
      if (kv.first == key) return Status::error("capture URI '" + text + "': field '" + key + "' given twice");
    out.params.emplace_back(std::move(key), std::string(pair.substr(eq + 1)));
  }
  return out;
}

Result<CaptureSettings> cameraSettingsFromUri(const CaptureUri& uri) {
  CaptureSettings s;
  for (const auto& [key, value] : uri.params) {
    Status bad = Status::ok();
    auto take = [&](auto result, auto&& apply) {
      if (!result) bad = result.status(); else apply(*result);
    };
    if (key == "width") take(parseInt(key, value, 16, 16384), [&](int v) { s.width = v; });
    else if (key == "height") take(parseInt(key, value, 16, 16384), [&](int v) { s.height = v; });
    else if (key == "fps") take(parseInt(key, value, 1, 1000), [&](int v) { s.fps = v; });
    else if (key == "format") take(parseFormat(value), [&](std::optional<PixelFormat> v) { s.format = v; });
    else if (key == "lock") take(parseBool(key, value), [&](bool v) { s.lockAuto = v; });
    else if (key == "exposure") take(parseInt(key, value, 1, 100'000'000), [&](int v) { s.exposure = v; });
    else if (key == "gain") take(parseNumber(key, value, 0, 1e6), [&](double v) { s.gain = v; });
    else if (key == "wb") take(parseInt(key, value, 1000, 20000), [&](int v) { s.whiteBalanceKelvin = v; });
    else if (key == "red_gain") take(parseNumber(key, value, 0, 1e6), [&](double v) { s.redGain = v; });
    else if (key == "blue_gain") take(parseNumber(key, value, 0, 1e6), [&](double v) { s.blueGain = v; });
    else if (key == "buffers") take(parseInt(key, value, 2, 32), [&](int v) { s.buffers = v; });
    else if (key == "reconnect" && uri.scheme == "v4l2") take(parseBool(key, value), [](bool) {});
    else bad = Status::error("field '" + key + "': unknown for " + uri.scheme + " URIs");
    if (!bad) return Status::error(uri.scheme + ":" + uri.target + ": " + bad.message());
  }
  return s;
}

}  // namespace chromocap::platform
