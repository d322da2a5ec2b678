// The versioned text form of IkCovariances (format in ik_covariances.h), in the manner of
// vision/colour_model_text.cpp.
#include "chromocap/ik_covariances.h"

#include <array>
#include <charconv>
#include <string>
#include <vector>

namespace chromocap {
namespace {

constexpr std::string_view kMagic = "chromocap-ik-covariances";
constexpr int kVersion = 1;

std::vector<std::string_view> tokenize(std::string_view line) {
  if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) {
    line = line.substr(0, hash);
  }
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) tokens.push_back(line.substr(start, i - start));
  }
  return tokens;
}

template <typename T>
bool parseNumber(std::string_view token, T& out) {
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, out);
  return ec == std::errc() && ptr == end;
}

struct Where {
  std::string_view source;
  int line = 0;
  std::string operator()(std::string_view field) const {
    return std::string(source) + ":" + std::to_string(line) + ": field '" + std::string(field) +
           "': ";
  }
};

// Reads tokens[first .. first + count) as numbers into out.
std::string numbers(const std::vector<std::string_view>& tokens, std::size_t first,
                    std::size_t count, const std::string& where, double* out) {
  if (tokens.size() != first + count) {
    return where + "expected " + std::to_string(count) + " numbers, found " +
           std::to_string(tokens.size() > first ? tokens.size() - first : 0);
  }
  for (std::size_t k = 0; k < count; ++k) {
    if (!parseNumber(tokens[first + k], out[k])) {
      return where + "'" + std::string(tokens[first + k]) + "' is not a number";
    }
  }
  return {};
}

struct Parsed {
  IkCovariances value;
  bool haveConstraint = false;
  std::array<bool, kDofCount> priorRows{}, temporalRows{};
};

std::string parseRow(const std::vector<std::string_view>& tokens, const Where& where,
                     PoseCovariance& m, std::array<bool, kDofCount>& seen) {
  const std::string field(tokens[0]);
  int row = -1;
  if (tokens.size() < 2 || !parseNumber(tokens[1], row) || row < 0 || row >= kDofCount)
    return where(field) + "expected a row 0.." + std::to_string(kDofCount - 1);
  const std::string rowField = field + " row " + std::to_string(row);
  if (seen[static_cast<std::size_t>(row)]) return where(rowField) + "appears twice";
  std::array<double, kDofCount> v{};
  if (std::string e = numbers(tokens, 2, kDofCount, where(rowField), v.data()); !e.empty())
    return e;
  for (int c = 0; c < kDofCount; ++c) m(row, c) = v[static_cast<std::size_t>(c)];
  seen[static_cast<std::size_t>(row)] = true;
  return {};
}

std::string parseLine(const std::vector<std::string_view>& tokens, const Where& where,
                      Parsed& p) {
  if (tokens[0] == "constraint") {
    if (p.haveConstraint) return where("constraint") + "appears twice";
    std::array<double, 3> v{};
    if (std::string e = numbers(tokens, 1, 3, where("constraint"), v.data()); !e.empty()) return e;
    p.value.constraint << v[0], v[1], v[1], v[2];
    p.haveConstraint = true;
    return {};
  }
  if (tokens[0] == "prior") return parseRow(tokens, where, p.value.prior, p.priorRows);
  if (tokens[0] == "temporal") return parseRow(tokens, where, p.value.temporal, p.temporalRows);
  return where(tokens[0]) + "unknown keyword (expected 'constraint', 'prior' or 'temporal')";
}

std::string header(const std::vector<std::string_view>& tokens, const Where& where) {
  int version = 0;
  if (tokens.size() != 2 || tokens[0] != kMagic || !parseNumber(tokens[1], version)) {
    return where("header") + "expected '" + std::string(kMagic) + " " +
           std::to_string(kVersion) + "'";
  }
  if (version != kVersion) {
    return where("header") + "unsupported version " + std::to_string(version) +
           " (this build reads version " + std::to_string(kVersion) + ")";
  }
  return {};
}

std::string missingRow(const std::array<bool, kDofCount>& seen, std::string_view field) {
  for (int r = 0; r < kDofCount; ++r) {
    if (!seen[static_cast<std::size_t>(r)])
      return "field '" + std::string(field) + "': row " + std::to_string(r) + " is missing";
  }
  return {};
}

void put(std::string& out, double v) {
  std::array<char, 32> buf{};
  const auto [ptr, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);  // shortest
  out += ' ';
  out.append(buf.data(), ec == std::errc() ? ptr : buf.data());
}

}  // namespace

Result<IkCovariances> parseIkCovariances(std::string_view text, std::string_view sourceName) {
  Parsed p;
  bool haveHeader = false;
  int lineNumber = 0;
  while (!text.empty()) {
    const std::size_t nl = text.find('\n');
    const std::string_view line = text.substr(0, nl);
    text = nl == std::string_view::npos ? std::string_view() : text.substr(nl + 1);
    ++lineNumber;
    const std::vector<std::string_view> tokens = tokenize(line);
    if (tokens.empty()) continue;
    const Where where{sourceName, lineNumber};
    std::string error;
    if (!haveHeader) {
      error = header(tokens, where);
      haveHeader = error.empty();
    } else {
      error = parseLine(tokens, where, p);
    }
    if (!error.empty()) return Result<IkCovariances>::error(error);
  }
  const std::string source(sourceName);
  if (!haveHeader)
    return Result<IkCovariances>::error(source + ": empty, expected '" + std::string(kMagic) +
                                        " " + std::to_string(kVersion) + "'");
  if (!p.haveConstraint)
    return Result<IkCovariances>::error(source + ": field 'constraint': missing");
  for (const auto& [seen, field] : {std::pair{&p.priorRows, "prior"},
                                    std::pair{&p.temporalRows, "temporal"}}) {
    if (std::string e = missingRow(*seen, field); !e.empty())
      return Result<IkCovariances>::error(source + ": " + e);
  }
  if (Status s = validateIkCovariances(p.value); !s)
    return Result<IkCovariances>::error(source + ": " + s.message());
  return p.value;
}

std::string formatIkCovariances(const IkCovariances& c) {
  std::string out = std::string(kMagic) + " " + std::to_string(kVersion) + "\n";
  out += "# constraint <rxx> <rxy> <ryy>: R, px^2 for a constraint of weight 1\n";
  out += "constraint";
  put(out, c.constraint(0, 0));
  put(out, c.constraint(0, 1));
  put(out, c.constraint(1, 1));
  out += '\n';
  out += "# prior/temporal <row> <26 numbers>: Q and P over (tx ty tz mm, rotation rad, 20 angles rad)\n";
  for (const auto& [m, name] : {std::pair{&c.prior, "prior"}, std::pair{&c.temporal, "temporal"}}) {
    for (int r = 0; r < kDofCount; ++r) {
      out += std::string(name) + " " + std::to_string(r);
      for (int col = 0; col < kDofCount; ++col) put(out, (*m)(r, col));
      out += '\n';
    }
  }
  return out;
}

}  // namespace chromocap
