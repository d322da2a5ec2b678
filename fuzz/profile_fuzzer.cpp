// parseProfile on arbitrary text; what parses must survive formatProfile unchanged (profile.h
// promises that it reads back to the same numbers).
#include "chromocap/profile.h"
#include "fuzz_check.h"

#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto p = chromocap::parseProfile(text, "fuzz.profile");
  if (!p) return 0;
  const std::string formatted = chromocap::formatProfile(*p);
  auto again = chromocap::parseProfile(formatted, "formatted");
  FUZZ_CHECK(again.isOk());
  FUZZ_CHECK(chromocap::formatProfile(*again) == formatted);
  return 0;
}
