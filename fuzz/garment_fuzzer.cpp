// parseGarment on arbitrary text; what parses must survive formatGarment (the header's
// promise: parseGarment(formatGarment(g)) == g).
#include "chromocap/garment.h"
#include "fuzz_check.h"

#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto g = chromocap::parseGarment(text, "fuzz.garment");
  if (!g) return 0;
  auto again = chromocap::parseGarment(chromocap::formatGarment(*g), "formatted");
  FUZZ_CHECK(again.isOk());
  FUZZ_CHECK(*again == *g);
  return 0;
}
