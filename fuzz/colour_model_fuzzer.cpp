// parseColourModel on arbitrary text; what parses must survive formatColourModel unchanged
// (the header promises enough digits to return the same floats).
#include "chromocap/colour_model.h"
#include "fuzz_check.h"

#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto m = chromocap::parseColourModel(text, "fuzz-colours.txt");
  if (!m) return 0;
  auto again = chromocap::parseColourModel(chromocap::formatColourModel(*m), "formatted");
  FUZZ_CHECK(again.isOk());
  for (std::size_t c = 0; c < m->colours.size(); ++c) {
    FUZZ_CHECK(again->colours[c].mean == m->colours[c].mean);
    FUZZ_CHECK(again->colours[c].covariance == m->colours[c].covariance);
  }
  return 0;
}
