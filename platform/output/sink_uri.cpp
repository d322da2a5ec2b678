#include "chromocap/platform/output/sink_uri.h"

#include <algorithm>
#include <charconv>
#include <cstdlib>

namespace chromocap::platform {
namespace {

std::string fieldError(const SinkUri& u, std::string_view key, std::string_view what,
                       std::string_view got) {
  return u.scheme() + ": " + std::string(key) + ": " + std::string(what) + ", got '" +
         std::string(got) + "'";
}

}  // namespace

Result<SinkUri> SinkUri::parse(std::string_view uri) {
  SinkUri u;
  const auto colon = uri.find(':');
  if (colon == std::string_view::npos || colon == 0) {
    return Result<SinkUri>::error("sink '" + std::string(uri) +
                                  "': expected scheme:path (hid:, hidraw:, can:, uinput:, json:)");
  }
  u.scheme_ = std::string(uri.substr(0, colon));
  std::string_view rest = uri.substr(colon + 1);
  const auto q = rest.find('?');
  u.path_ = std::string(rest.substr(0, q));
  if (q == std::string_view::npos) return u;
  std::string_view query = rest.substr(q + 1);
  while (!query.empty()) {
    const auto amp = query.find('&');
    const std::string_view item = query.substr(0, amp);
    query = amp == std::string_view::npos ? std::string_view{} : query.substr(amp + 1);
    if (item.empty()) continue;
    const auto eq = item.find('=');
    if (eq == 0) return Result<SinkUri>::error(u.scheme_ + ": empty parameter name in '" +
                                               std::string(item) + "'");
    if (eq == std::string_view::npos) {
      u.params_.emplace_back(std::string(item), "1");  // a bare flag: "?keyboard"
    } else {
      u.params_.emplace_back(std::string(item.substr(0, eq)), std::string(item.substr(eq + 1)));
    }
  }
  return u;
}

std::optional<std::string> SinkUri::get(std::string_view key) const {
  for (auto it = params_.rbegin(); it != params_.rend(); ++it) {
    if (it->first == key) return it->second;
  }
  return std::nullopt;
}

Result<std::int64_t> SinkUri::getInt(std::string_view key, std::int64_t fallback,
                                     std::int64_t lo, std::int64_t hi) const {
  const auto text = get(key);
  if (!text) return fallback;
  std::string_view s = *text;
  int base = 10;
  if (s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) {
    s.remove_prefix(2);
    base = 16;
  }
  std::int64_t v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v, base);
  if (r.ec != std::errc{} || r.ptr != s.data() + s.size()) {
    return Result<std::int64_t>::error(fieldError(*this, key, "expected an integer", *text));
  }
  if (v < lo || v > hi) {
    return Result<std::int64_t>::error(fieldError(
        *this, key, "must be in " + std::to_string(lo) + ".." + std::to_string(hi), *text));
  }
  return v;
}

Result<double> SinkUri::getDouble(std::string_view key, double fallback, double lo,
                                  double hi) const {
  const auto text = get(key);
  if (!text) return fallback;
  char* end = nullptr;
  const double v = std::strtod(text->c_str(), &end);
  if (text->empty() || end != text->c_str() + text->size()) {
    return Result<double>::error(fieldError(*this, key, "expected a number", *text));
  }
  if (!(v >= lo && v <= hi)) {
    return Result<double>::error(fieldError(
        *this, key, "must be in " + std::to_string(lo) + ".." + std::to_string(hi), *text));
  }
  return v;
}

Result<bool> SinkUri::getBool(std::string_view key, bool fallback) const {
  const auto text = get(key);
  if (!text) return fallback;
  if (*text == "1" || *text == "true" || *text == "yes" || *text == "on") return true;
  if (*text == "0" || *text == "false" || *text == "no" || *text == "off") return false;
  return Result<bool>::error(fieldError(*this, key, "expected 0 or 1", *text));
}

Status SinkUri::checkKeys(std::initializer_list<std::string_view> known) const {
  for (const auto& [k, v] : params_) {
    if (std::find(known.begin(), known.end(), k) == known.end()) {
      std::string list;
      for (auto n : known) list += (list.empty() ? "" : ", ") + std::string(n);
      return Status::error(scheme_ + ": unknown parameter '" + k + "' (known: " + list + ")");
    }
  }
  return Status::ok();
}

}  // namespace chromocap::platform
