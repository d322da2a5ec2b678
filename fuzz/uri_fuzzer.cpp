// The capture and sink URI parsers (platform/capture/capture_uri.cpp, platform/output/
// sink_uri.cpp) on arbitrary text, with every typed getter the factories call. Only the
// parsers: opening a device or file is not what is fuzzed here.
#include "chromocap/platform/capture/capture_uri.h"
#include "chromocap/platform/output/sink_uri.h"
#include "fuzz_check.h"

#include <cstdint>
#include <string_view>

using namespace chromocap::platform;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  if (auto uri = parseCaptureUri(text)) {
    FUZZ_CHECK(!uri->scheme.empty() && !uri->target.empty());
    (void)cameraSettingsFromUri(*uri);
  }
  if (auto sink = SinkUri::parse(text)) {
    for (std::string_view key : {"fd", "base", "rate", "keyboard", "x", ""}) {
      (void)sink->get(key);
      (void)sink->getInt(key, 0, -1000, 1000);
      (void)sink->getDouble(key, 0.0, -1e3, 1e3);
      (void)sink->getBool(key, false);
    }
    (void)sink->checkKeys({"fd", "base", "rate"});
  }
  return 0;
}
