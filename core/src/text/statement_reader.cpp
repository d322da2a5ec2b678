#include "text/statement_reader.h"

namespace chromocap::text {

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

std::string StatementReader::where(std::string_view field) const {
  return std::string(source_) + ":" + std::to_string(line_) + ": field '" + std::string(field) + "': ";
}

std::string StatementReader::missing(std::string_view field) const {
  const std::string got = at_ < tokens_.size() ? "'" + std::string(tokens_[at_]) + "'" : "end of line";
  return where(field) + "missing (expected '" + std::string(field) + "', got " + got + ")";
}

std::string StatementReader::tooFew(std::string_view field, std::size_t count) const {
  const std::size_t found = tokens_.size() > at_ ? tokens_.size() - at_ : 0;
  return where(field) + "expected " + std::to_string(count) + " number" + (count == 1 ? "" : "s") + ", found " +
         std::to_string(found);
}

std::string StatementReader::notANumber(std::string_view field) const {
  return where(field) + "'" + std::string(tokens_[at_]) + "' is not a number";
}

std::string StatementReader::index(std::string_view field, std::string_view what, int lo, int hi, int& out) {
  if (at_ >= tokens_.size() || !parseNumber(tokens_[at_], out) || out < lo || out > hi)
    return where(field) + "expected " + std::string(what) + " " + std::to_string(lo) + ".." + std::to_string(hi);
  ++at_;
  return {};
}

std::string StatementReader::finished(std::string_view lastField) const {
  if (at_ >= tokens_.size()) return {};
  return where(lastField) + "unexpected '" + std::string(tokens_[at_]) + "' after the last field";
}

std::string checkHeader(const StatementReader& r, std::string_view magic, int version) {
  const std::vector<std::string_view>& t = r.tokens();
  double v = 0;
  if (t.size() != 2 || t[0] != magic || !parseNumber(t[1], v))
    return r.where("header") + "expected '" + std::string(magic) + " " + std::to_string(version) + "'";
  if (v != version)
    return r.where("header") + "unsupported version " + std::string(t[1]) + " (this build reads version " +
           std::to_string(version) + ")";
  return {};
}

}  // namespace chromocap::text
