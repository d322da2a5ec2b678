// The versioned text form of IkCovariances (format in ik_covariances.h), read with the shared
// statement reader (text/statement_reader.h).
#include "chromocap/ik_covariances.h"

#include "text/statement_reader.h"

#include <array>
#include <charconv>
#include <string>
#include <vector>

namespace chromocap {
namespace {

constexpr std::string_view kMagic = "chromocap-ik-covariances";
constexpr int kVersion = 1;

struct Parsed {
  IkCovariances value;
  bool haveConstraint = false;
  std::array<bool, kDofCount> priorRows{}, temporalRows{};
};

std::string parseRow(text::StatementReader& r, PoseCovariance& m, std::array<bool, kDofCount>& seen) {
  const std::string field(r.keyword());
  int row = -1;
  if (std::string e = r.index(field, "a row", 0, kDofCount - 1, row); !e.empty()) return e;
  const std::string rowField = field + " row " + std::to_string(row);
  if (seen[static_cast<std::size_t>(row)]) return r.where(rowField) + "appears twice";
  std::array<double, kDofCount> v{};
  if (std::string e = r.rest(rowField, std::span(v)); !e.empty()) return e;
  for (int c = 0; c < kDofCount; ++c) m(row, c) = v[static_cast<std::size_t>(c)];
  seen[static_cast<std::size_t>(row)] = true;
  return {};
}

std::string parseLine(text::StatementReader& r, Parsed& p) {
  if (r.keyword() == "constraint") {
    if (p.haveConstraint) return r.where("constraint") + "appears twice";
    std::array<double, 3> v{};
    if (std::string e = r.rest("constraint", std::span(v)); !e.empty()) return e;
    p.value.constraint << v[0], v[1], v[1], v[2];
    p.haveConstraint = true;
    return {};
  }
  if (r.keyword() == "prior") return parseRow(r, p.value.prior, p.priorRows);
  if (r.keyword() == "temporal") return parseRow(r, p.value.temporal, p.temporalRows);
  return r.where(r.keyword()) + "unknown keyword (expected 'constraint', 'prior' or 'temporal')";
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
  if (std::string e = text::readStatements(text, sourceName, kMagic, kVersion,
                                           [&p](text::StatementReader& r) { return parseLine(r, p); });
      !e.empty())
    return Result<IkCovariances>::error(e);
  const std::string source(sourceName);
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
