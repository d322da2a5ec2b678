#include "database/tiny_runs.h"

#include <algorithm>

namespace chromocap::detail {

void appendTinyRuns(const TinyImage& tiny, std::vector<std::byte>& out) {
  for (int y = 0; y < kTinySize; ++y) {
    int first = 0, last = kTinySize - 1;
    while (first < kTinySize && tiny.at(first, y) == kBackground) ++first;
    if (first == kTinySize) {
      out.push_back(std::byte{kEmptyTinyRow});
      continue;
    }
    while (tiny.at(last, y) == kBackground) --last;
    out.push_back(static_cast<std::byte>(first));
    out.push_back(static_cast<std::byte>(last - first + 1));
    for (int x = first; x <= last;) {
      const std::uint8_t id = tiny.at(x, y);
      int length = 1;
      while (x + length <= last && length < kMaxTinyRun && tiny.at(x + length, y) == id) ++length;
      out.push_back(static_cast<std::byte>((id << 4) | (length - 1)));
      x += length;
    }
  }
}

std::string tinyRunsProblem(std::span<const std::byte> record) {
  std::size_t at = 0;
  auto byte = [&] { return std::to_integer<unsigned>(record[at++]); };
  auto row = [](int y, const std::string& what) { return "row " + std::to_string(y) + ": " + what; };
  for (int y = 0; y < kTinySize; ++y) {
    if (at == record.size()) return row(y, "the record ends before it");
    const unsigned x0 = byte();
    if (x0 == kEmptyTinyRow) continue;
    if (x0 >= static_cast<unsigned>(kTinySize)) return row(y, "first column " + std::to_string(x0) + " is outside 0..39");
    if (at == record.size()) return row(y, "the record ends inside it");
    const unsigned span = byte();
    if (span == 0 || x0 + span > static_cast<unsigned>(kTinySize))
      return row(y, "span " + std::to_string(span) + " from column " + std::to_string(x0) + " leaves the image");
    for (unsigned x = x0; x < x0 + span;) {
      if (at == record.size()) return row(y, "the record ends inside it");
      const unsigned b = byte(), id = b >> 4, length = (b & 0xFu) + 1;
      if (id > static_cast<unsigned>(kColourCount))
        return row(y, "invalid colour id " + std::to_string(id) + " at column " + std::to_string(x));
      if (x + length > x0 + span) return row(y, "a run at column " + std::to_string(x) + " overruns the span");
      x += length;
    }
  }
  if (at != record.size()) return std::to_string(record.size() - at) + " bytes after row 39";
  return {};
}

void decodeTinyRuns(std::span<const std::byte> record, TinyImage& out) {
  out.ids.fill(kBackground);
  forEachTinyRun(record, [&out](int y, int x, int length, std::uint8_t id) {
    std::fill_n(out.ids.begin() + y * kTinySize + x, length, id);
  });
}

}  // namespace chromocap::detail
