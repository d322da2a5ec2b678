// Reading one statement of a line-oriented text format: "<keyword> <name> <numbers...> ...",
// with errors that name the source, the line and the field. Shared by the profile parser.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace chromocap::profile_detail {

// Splits a line into whitespace-separated tokens, dropping a trailing '#' comment.
std::vector<std::string_view> tokenize(std::string_view line);

bool parseDouble(std::string_view token, double& out);

class StatementReader {
 public:
  StatementReader(std::string_view source, int line, std::vector<std::string_view> tokens)
      : source_(source), line_(line), tokens_(std::move(tokens)) {}

  // "<source>:<line>: field '<field>': "
  std::string where(std::string_view field) const;
  const std::vector<std::string_view>& tokens() const { return tokens_; }

  // Reads the field name `field` at the cursor followed by out.size() numbers; on failure
  // returns the error (missing field, too few numbers, not a number), else "".
  std::string named(std::string_view field, std::span<double> out);
  // Reads out.size() numbers at the cursor without a field name (reported as `field`).
  std::string unnamed(std::string_view field, std::span<double> out);
  // "" when every token was consumed, else an error naming the first extra one.
  std::string finished(std::string_view lastField) const;
  void skip(std::size_t n) { at_ += n; }

 private:
  std::string_view source_;
  int line_;
  std::vector<std::string_view> tokens_;
  std::size_t at_ = 1;  // after the keyword
};

}  // namespace chromocap::profile_detail
