// parseApplianceConfig (firmware/appliance_config.cpp) on arbitrary text: an error or a
// config, never a crash; an error always names the source.
#include "appliance_config.h"
#include "fuzz_check.h"

#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  chromocap::firmware::ApplianceConfig config;
  const chromocap::Status s = chromocap::firmware::parseApplianceConfig(text, "fuzz.conf", config);
  if (!s) FUZZ_CHECK(s.message().rfind("fuzz.conf:", 0) == 0);
  return 0;
}
