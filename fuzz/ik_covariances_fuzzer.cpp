// parseIkCovariances on arbitrary text; what parses must survive formatIkCovariances unchanged.
#include "chromocap/ik_covariances.h"
#include "fuzz_check.h"

#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto c = chromocap::parseIkCovariances(text, "fuzz.covariances");
  if (!c) return 0;
  auto again = chromocap::parseIkCovariances(chromocap::formatIkCovariances(*c), "formatted");
  FUZZ_CHECK(again.isOk());
  FUZZ_CHECK(again->constraint == c->constraint);
  FUZZ_CHECK(again->prior == c->prior);
  FUZZ_CHECK(again->temporal == c->temporal);
  return 0;
}
