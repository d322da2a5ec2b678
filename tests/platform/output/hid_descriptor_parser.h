// A small HID report-descriptor parser for the tests (HID 1.11 §6.2.2): short items only,
// global/local state, main items. It computes, per report ID and kind, the fields with their
// bit offsets as a host's parser would, so tests can check our descriptors against our
// packed structs without trusting the code that wrote either.
#pragma once

#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

namespace chromocap::test {

struct HidField {
  std::uint16_t usagePage = 0;
  std::vector<std::uint32_t> usages;  // explicit usages, or the expanded min..max range
  int bitOffset = 0;                  // within the report, after the report-ID byte
  int size = 0, count = 0;
  std::int32_t logicalMin = 0, logicalMax = 0;
  std::uint32_t flags = 0;            // main item data: bit 0 constant, 1 variable, 2 relative
};

struct HidReport {
  std::vector<HidField> fields;
  int bits = 0;
};

struct HidCollection {
  std::uint8_t type = 0;
  std::uint16_t usagePage = 0;
  std::uint32_t usage = 0;
};

struct ParsedDescriptor {
  bool ok = true;
  std::string error;
  bool usesReportIds = false;
  std::map<std::uint8_t, HidReport> input, output, feature;  // by report ID (0 = none)
  std::vector<HidCollection> collections;
};

inline ParsedDescriptor parseHidDescriptor(std::span<const std::uint8_t> d) {
  ParsedDescriptor p;
  struct Globals {
    std::uint16_t page = 0;
    std::int32_t lmin = 0, lmax = 0;
    int size = 0, count = 0;
    std::uint8_t id = 0;
  } g;
  std::vector<Globals> stack;
  std::vector<std::uint32_t> usages;
  std::uint32_t umin = 0, umax = 0;
  bool haveRange = false;
  int depth = 0;
  auto fail = [&](std::string e) {
    p.ok = false;
    p.error = std::move(e);
    return p;
  };
  for (std::size_t i = 0; i < d.size();) {
    const std::uint8_t prefix = d[i];
    if (prefix == 0xFE) return fail("long items are not used by chromocap");
    const int n = (prefix & 3) == 3 ? 4 : (prefix & 3);
    if (i + 1 + static_cast<std::size_t>(n) > d.size()) return fail("item past the end");
    std::uint32_t u = 0;
    for (int k = 0; k < n; ++k) u |= static_cast<std::uint32_t>(d[i + 1 + k]) << (8 * k);
    std::int32_t s = static_cast<std::int32_t>(u);
    if (n == 1) s = static_cast<std::int8_t>(u);
    if (n == 2) s = static_cast<std::int16_t>(u);
    const int type = (prefix >> 2) & 3, tag = prefix >> 4;
    i += 1 + static_cast<std::size_t>(n);
    if (type == 1) {  // global
      switch (tag) {
        case 0: g.page = static_cast<std::uint16_t>(u); break;
        case 1: g.lmin = s; break;
        case 2: g.lmax = s; break;
        case 7: g.size = static_cast<int>(u); break;
        case 8:
          if (u == 0) return fail("report ID 0");
          g.id = static_cast<std::uint8_t>(u);
          p.usesReportIds = true;
          break;
        case 9: g.count = static_cast<int>(u); break;
        case 10: stack.push_back(g); break;
        case 11:
          if (stack.empty()) return fail("pop without push");
          g = stack.back();
          stack.pop_back();
          break;
        default: break;  // physical min/max, unit, exponent: no effect on layout
      }
    } else if (type == 2) {  // local
      const std::uint32_t full = n == 4 ? u : (static_cast<std::uint32_t>(g.page) << 16) | u;
      if (tag == 0) usages.push_back(full);
      if (tag == 1) { umin = full; haveRange = true; }
      if (tag == 2) umax = full;
    } else if (type == 0) {  // main
      if (tag == 8 || tag == 9 || tag == 11) {
        auto& reports = tag == 8 ? p.input : (tag == 9 ? p.output : p.feature);
        HidReport& r = reports[g.id];
        HidField f;
        f.usagePage = g.page;
        f.usages = usages;
        if (haveRange) {
          for (std::uint32_t k = umin; k <= umax; ++k) f.usages.push_back(k);
        }
        f.bitOffset = r.bits;
        f.size = g.size;
        f.count = g.count;
        f.logicalMin = g.lmin;
        f.logicalMax = g.lmax;
        f.flags = u;
        if (g.size <= 0 || g.count <= 0) return fail("main item with zero size or count");
        r.bits += g.size * g.count;
        r.fields.push_back(f);
      } else if (tag == 10) {
        HidCollection c;
        c.type = static_cast<std::uint8_t>(u);
        c.usagePage = g.page;
        c.usage = usages.empty() ? 0 : usages.front() & 0xFFFF;
        p.collections.push_back(c);
        ++depth;
      } else if (tag == 12) {
        if (--depth < 0) return fail("end collection without collection");
      } else {
        return fail("unknown main item");
      }
      usages.clear();
      haveRange = false;
    } else {
      return fail("reserved item type");
    }
  }
  if (depth != 0) return fail("unbalanced collections");
  return p;
}

}  // namespace chromocap::test
