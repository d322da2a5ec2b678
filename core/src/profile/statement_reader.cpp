#include "statement_reader.h"

#include <charconv>
#include <cmath>

namespace chromocap::profile_detail {

std::vector<std::string_view> tokenize(std::string_view line) {
  if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  auto space = [&line](std::size_t k) { return line[k] == ' ' || line[k] == '\t' || line[k] == '\r'; };
  while (i < line.size()) {
    while (i < line.size() && space(i)) ++i;
    const std::size_t start = i;
    while (i < line.size() && !space(i)) ++i;
    if (i > start) tokens.push_back(line.substr(start, i - start));
  }
  return tokens;
}

bool parseDouble(std::string_view token, double& out) {
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, out);
  return ec == std::errc() && ptr == end && std::isfinite(out);
}

std::string StatementReader::where(std::string_view field) const {
  return std::string(source_) + ":" + std::to_string(line_) + ": field '" + std::string(field) + "': ";
}

std::string StatementReader::named(std::string_view field, std::span<double> out) {
  if (at_ >= tokens_.size() || tokens_[at_] != field) {
    const std::string got = at_ < tokens_.size() ? "'" + std::string(tokens_[at_]) + "'" : "end of line";
    return where(field) + "missing (expected '" + std::string(field) + "', got " + got + ")";
  }
  ++at_;
  return unnamed(field, out);
}

std::string StatementReader::unnamed(std::string_view field, std::span<double> out) {
  if (at_ + out.size() > tokens_.size()) {
    return where(field) + "expected " + std::to_string(out.size()) + " number" +
           (out.size() == 1 ? "" : "s") + ", got " + std::to_string(tokens_.size() - at_);
  }
  for (double& v : out) {
    if (!parseDouble(tokens_[at_], v)) return where(field) + "'" + std::string(tokens_[at_]) + "' is not a number";
    ++at_;
  }
  return {};
}

std::string StatementReader::finished(std::string_view lastField) const {
  if (at_ >= tokens_.size()) return {};
  return where(lastField) + "unexpected '" + std::string(tokens_[at_]) + "' after the last field";
}

}  // namespace chromocap::profile_detail
