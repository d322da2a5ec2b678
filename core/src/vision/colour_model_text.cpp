// The versioned text form of the colour model (format documented in colour_model.h).
#include "chromocap/colour_model.h"

#include <array>
#include <charconv>
#include <string>
#include <vector>

namespace chromocap {
namespace {

constexpr std::string_view kMagic = "chromocap-colour-model";
constexpr int kVersion = 1;

// Splits a line into whitespace-separated tokens, dropping a trailing '#' comment.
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

bool parseFloat(std::string_view token, float& out) {
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, out);
  return ec == std::errc() && ptr == end;
}

bool parseInt(std::string_view token, int& out) {
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, out);
  return ec == std::errc() && ptr == end;
}

class LineParser {
 public:
  LineParser(std::string_view source, int line) : source_(source), line_(line) {}

  std::string where(std::string_view field) const {
    return std::string(source_) + ":" + std::to_string(line_) + ": field '" +
           std::string(field) + "': ";
  }

  // Reads `count` floats after the keyword `field` at tokens[at]; returns "" or an error.
  std::string numbers(const std::vector<std::string_view>& tokens, std::size_t at,
                      std::string_view field, float* out, std::size_t count) const {
    if (at >= tokens.size() || tokens[at] != field) {
      return where(field) + "missing (expected '" + std::string(field) + "')";
    }
    if (at + count >= tokens.size()) {
      return where(field) + "expected " + std::to_string(count) + " numbers";
    }
    for (std::size_t k = 0; k < count; ++k) {
      if (!parseFloat(tokens[at + 1 + k], out[k])) {
        return where(field) + "'" + std::string(tokens[at + 1 + k]) + "' is not a number";
      }
    }
    return {};
  }

 private:
  std::string_view source_;
  int line_;
};

// Parses "colour <id> mean r g b covariance rr rg rb gg gb bb" into `model`.
std::string parseColourLine(const std::vector<std::string_view>& tokens, const LineParser& p,
                            ColourModel& model, std::array<bool, kColourCount>& seen) {
  int id = 0;
  if (tokens.size() < 2 || !parseInt(tokens[1], id) || id < 1 || id > kColourCount) {
    return p.where("colour") + "expected an id 1.." + std::to_string(kColourCount);
  }
  if (seen[static_cast<std::size_t>(id - 1)]) {
    return p.where("colour") + "id " + std::to_string(id) + " appears twice";
  }
  std::array<float, 3> mean{};
  std::array<float, 6> cov{};
  if (std::string e = p.numbers(tokens, 2, "mean", mean.data(), 3); !e.empty()) return e;
  if (std::string e = p.numbers(tokens, 6, "covariance", cov.data(), 6); !e.empty()) return e;
  if (tokens.size() != 13) return p.where("covariance") + "unexpected text after 6 numbers";
  ColourGaussian& g = model.colours[static_cast<std::size_t>(id - 1)];
  g.mean = Vec3f(mean[0], mean[1], mean[2]);
  g.covariance << cov[0], cov[1], cov[2], cov[1], cov[3], cov[4], cov[2], cov[4], cov[5];
  if (Status s = validateColourGaussian(g); !s) return p.where("covariance") + s.message();
  seen[static_cast<std::size_t>(id - 1)] = true;
  return {};
}

std::string header(const std::vector<std::string_view>& tokens, const LineParser& p) {
  int version = 0;
  if (tokens.size() != 2 || tokens[0] != kMagic || !parseInt(tokens[1], version)) {
    return p.where("header") + "expected '" + std::string(kMagic) + " " +
           std::to_string(kVersion) + "'";
  }
  if (version != kVersion) {
    return p.where("header") + "unsupported version " + std::to_string(version) +
           " (this build reads version " + std::to_string(kVersion) + ")";
  }
  return {};
}

}  // namespace

Result<ColourModel> parseColourModel(std::string_view text, std::string_view sourceName) {
  ColourModel model;
  std::array<bool, kColourCount> seen{};
  bool haveHeader = false;
  int lineNumber = 0;
  while (!text.empty()) {
    const std::size_t nl = text.find('\n');
    const std::string_view line = text.substr(0, nl);
    text = nl == std::string_view::npos ? std::string_view() : text.substr(nl + 1);
    ++lineNumber;
    const std::vector<std::string_view> tokens = tokenize(line);
    if (tokens.empty()) continue;
    const LineParser p(sourceName, lineNumber);
    std::string error;
    if (!haveHeader) {
      error = header(tokens, p);
      haveHeader = error.empty();
    } else if (tokens[0] == "colour") {
      error = parseColourLine(tokens, p, model, seen);
    } else {
      error = p.where(tokens[0]) + "unknown keyword (expected 'colour')";
    }
    if (!error.empty()) return Result<ColourModel>::error(error);
  }
  if (!haveHeader) {
    return Result<ColourModel>::error(std::string(sourceName) + ": empty, expected '" +
                                      std::string(kMagic) + " " + std::to_string(kVersion) + "'");
  }
  for (int c = 0; c < kColourCount; ++c) {
    if (!seen[static_cast<std::size_t>(c)]) {
      return Result<ColourModel>::error(std::string(sourceName) + ": field 'colour': id " +
                                        std::to_string(c + 1) + " is missing");
    }
  }
  return model;
}

std::string formatColourModel(const ColourModel& model) {
  std::string out = std::string(kMagic) + " " + std::to_string(kVersion) + "\n";
  out += "# colour <id> mean <r> <g> <b> covariance <rr> <rg> <rb> <gg> <gb> <bb> (RGB 0..255)\n";
  auto put = [&out](float v) {
    std::array<char, 32> buf{};
    const auto [ptr, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);  // shortest
    out += ' ';
    out.append(buf.data(), ec == std::errc() ? ptr : buf.data());
  };
  for (int c = 0; c < kColourCount; ++c) {
    const ColourGaussian& g = model.colours[static_cast<std::size_t>(c)];
    out += "colour " + std::to_string(c + 1) + " mean";
    for (int i = 0; i < 3; ++i) put(g.mean[i]);
    out += " covariance";
    const Mat3f& s = g.covariance;
    for (const float v : {s(0, 0), s(0, 1), s(0, 2), s(1, 1), s(1, 2), s(2, 2)}) put(v);
    out += '\n';
  }
  return out;
}

}  // namespace chromocap
