// The one reader of chromocap's line-oriented text formats (the colour model, the IK
// covariances, the calibration profile): a "<magic> <version>" header line, then one statement
// per line, "<keyword> <name> <numbers...> ...", '#' comments and blank lines ignored. Errors
// name the source, the line and the field: "<source>:<line>: field '<field>': <what>"; the
// file as a whole: "<source>: <what>". Set-up code, not the frame path: it allocates.
#pragma once

#include <charconv>
#include <cmath>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace chromocap::text {

// Splits a line into whitespace-separated tokens, dropping a trailing '#' comment.
std::vector<std::string_view> tokenize(std::string_view line);

// The whole token as a finite number (floats and doubles) or an integer.
template <typename T>
bool parseNumber(std::string_view token, T& out) {
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, out);
  if (ec != std::errc() || ptr != end) return false;
  if constexpr (std::is_floating_point_v<T>) return std::isfinite(out);
  return true;
}

class StatementReader {
 public:
  StatementReader(std::string_view source, int line, std::vector<std::string_view> tokens)
      : source_(source), line_(line), tokens_(std::move(tokens)) {}

  // "<source>:<line>: field '<field>': "
  std::string where(std::string_view field) const;
  const std::vector<std::string_view>& tokens() const { return tokens_; }
  std::string_view keyword() const { return tokens_.front(); }

  // Reads the field name `field` at the cursor followed by out.size() numbers; on failure
  // returns the error (missing field, too few numbers, not a number), else "".
  template <typename T, std::size_t N>
  std::string named(std::string_view field, std::span<T, N> out) {
    if (at_ >= tokens_.size() || tokens_[at_] != field) return missing(field);
    ++at_;
    return unnamed(field, out);
  }
  // Reads out.size() numbers at the cursor without a field name (reported as `field`).
  template <typename T, std::size_t N>
  std::string unnamed(std::string_view field, std::span<T, N> out) {
    if (at_ + out.size() > tokens_.size()) return tooFew(field, out.size());
    for (T& v : out) {
      if (!parseNumber(tokens_[at_], v)) return notANumber(field);
      ++at_;
    }
    return {};
  }
  // Exactly out.size() numbers from the cursor to the end of the line.
  template <typename T, std::size_t N>
  std::string rest(std::string_view field, std::span<T, N> out) {
    if (at_ + out.size() != tokens_.size()) return tooFew(field, out.size());
    return unnamed(field, out);
  }
  // A whole number lo..hi at the cursor; else "expected <what> lo..hi" (e.g. "an id", "a row").
  std::string index(std::string_view field, std::string_view what, int lo, int hi, int& out);
  // "" when every token was consumed, else an error naming the first extra one.
  std::string finished(std::string_view lastField) const;
  void skip(std::size_t n) { at_ += n; }

 private:
  std::string missing(std::string_view field) const;
  std::string tooFew(std::string_view field, std::size_t count) const;
  std::string notANumber(std::string_view field) const;

  std::string_view source_;
  int line_;
  std::vector<std::string_view> tokens_;
  std::size_t at_ = 1;  // after the keyword
};

// The header line: "" when it is "<magic> <version>", else the error (field 'header').
std::string checkHeader(const StatementReader& r, std::string_view magic, int version);

// Reads `text` line by line: the first statement must be the header, then `statement` is
// called with a reader for each further one (a callable StatementReader& -> std::string error).
// Returns the first error, "<source>: empty, expected '<magic> <version>'" when there is no
// statement at all, else "".
template <typename Statement>
std::string readStatements(std::string_view text, std::string_view source, std::string_view magic, int version,
                           Statement&& statement) {
  bool haveHeader = false;
  int lineNumber = 0;
  while (!text.empty()) {
    const std::size_t nl = text.find('\n');
    const std::string_view line = text.substr(0, nl);
    text = nl == std::string_view::npos ? std::string_view() : text.substr(nl + 1);
    ++lineNumber;
    std::vector<std::string_view> tokens = tokenize(line);
    if (tokens.empty()) continue;
    StatementReader reader(source, lineNumber, std::move(tokens));
    std::string error = haveHeader ? statement(reader) : checkHeader(reader, magic, version);
    if (!error.empty()) return error;
    haveHeader = true;
  }
  if (!haveHeader)
    return std::string(source) + ": empty, expected '" + std::string(magic) + " " + std::to_string(version) + "'";
  return {};
}

}  // namespace chromocap::text
