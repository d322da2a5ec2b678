// DatabaseView::open on arbitrary bytes, both verification levels. Whatever opens must be
// readable through every accessor without leaving the buffer (ASan checks the reads); a
// header-only open must accept whatever a full open accepts.
#include "chromocap/database.h"
#include "fuzz_check.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

using namespace chromocap;

namespace {

void readEverything(const DatabaseView& v) {
  TinyImage tiny;
  const std::size_t n = std::min<std::size_t>(v.size(), 4096);
  for (std::size_t i = 0; i < n; ++i) {
    (void)v.pose(i);
    (void)v.geometry(i);
    (void)v.centroids(i);
    v.tinyImage(i, tiny);
    if (v.hasCodes()) (void)v.code(i);
  }
  if (v.hasCodes())
    for (std::uint32_t b = 0; b < v.codeBits(); ++b) (void)v.stumpThreshold(b);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // The view needs 8-byte alignment (as a mapping gives); exactly `size` bytes, so ASan sees
  // a read past the end.
  std::vector<std::uint64_t> storage((size + 7) / 8);
  auto* bytes = reinterpret_cast<std::byte*>(storage.data());
  if (size) std::memcpy(bytes, data, size);
  std::vector<std::byte> exact(bytes, bytes + size);  // heap block of exactly `size` bytes
  const bool aligned = reinterpret_cast<std::uintptr_t>(exact.data()) % 8 == 0;  // operator new: 16
  const std::span<const std::byte> span = aligned ? std::span<const std::byte>(exact) : std::span<const std::byte>(bytes, size);
  auto full = DatabaseView::open(span, "fuzz.chromodb", Verify::Full);
  auto header = DatabaseView::open(span, "fuzz.chromodb", Verify::HeaderOnly);
  if (full) FUZZ_CHECK(header.isOk());
  if (full) readEverything(*full);
  if (header) readEverything(*header);
  return 0;
}
