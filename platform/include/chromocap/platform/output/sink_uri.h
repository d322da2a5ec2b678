// Parses the pose-sink URIs that platform::openPoseSink() accepts:
//   scheme:path?key=value&key=value
// e.g. "can:vcan0?fd=1&base=0x300&rate=50", "hid:?keyboard=1", "json:-". Errors name the
// field ("can: rate: expected a number, got 'fast'"), as every set-up error should.
#pragma once

#include "chromocap/status.h"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace chromocap::platform {

class SinkUri {
 public:
  static Result<SinkUri> parse(std::string_view uri);

  const std::string& scheme() const { return scheme_; }
  const std::string& path() const { return path_; }

  // A parameter's raw text, if given (the last one wins when repeated).
  std::optional<std::string> get(std::string_view key) const;
  // Typed getters: the default when absent, an error naming `key` when malformed or out of
  // [lo, hi]. Integers accept decimal and 0x-prefixed hex.
  Result<std::int64_t> getInt(std::string_view key, std::int64_t fallback, std::int64_t lo,
                              std::int64_t hi) const;
  Result<double> getDouble(std::string_view key, double fallback, double lo, double hi) const;
  Result<bool> getBool(std::string_view key, bool fallback) const;
  // Fails naming the first parameter not in `known` (a typo must not be silently ignored).
  Status checkKeys(std::initializer_list<std::string_view> known) const;

 private:
  std::string scheme_, path_;
  std::vector<std::pair<std::string, std::string>> params_;
};

}  // namespace chromocap::platform
