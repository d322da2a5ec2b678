// The versioned text form of the colour model (format documented in colour_model.h).
#include "chromocap/colour_model.h"

#include "vision/colour_statement.h"

#include <array>
#include <charconv>
#include <string>
#include <vector>

namespace chromocap {
namespace {

constexpr std::string_view kMagic = "chromocap-colour-model";
constexpr int kVersion = 1;

}  // namespace

namespace colour_text {

std::string readColour(text::StatementReader& r, ColourModel& model, std::array<bool, kColourCount>& seen) {
  int id = 0;
  if (std::string e = r.index("colour", "an id", 1, kColourCount, id); !e.empty()) return e;
  const auto k = static_cast<std::size_t>(id - 1);
  if (seen[k]) return r.where("colour") + "id " + std::to_string(id) + " appears twice";
  std::array<float, 3> mean{};
  std::array<float, 6> cov{};
  if (std::string e = r.named("mean", std::span(mean)); !e.empty()) return e;
  if (std::string e = r.named("covariance", std::span(cov)); !e.empty()) return e;
  if (std::string e = r.finished("covariance"); !e.empty()) return e;
  ColourGaussian& g = model.colours[k];
  g.mean = Vec3f(mean[0], mean[1], mean[2]);
  g.covariance << cov[0], cov[1], cov[2], cov[1], cov[3], cov[4], cov[2], cov[4], cov[5];
  if (Status s = validateColourGaussian(g); !s) return r.where("covariance") + s.message();
  seen[k] = true;
  return {};
}

std::string missingColour(std::string_view source, const std::array<bool, kColourCount>& seen) {
  for (int c = 0; c < kColourCount; ++c) {
    if (!seen[static_cast<std::size_t>(c)])
      return std::string(source) + ": field 'colour': id " + std::to_string(c + 1) + " is missing";
  }
  return {};
}

}  // namespace colour_text

Result<ColourModel> parseColourModel(std::string_view text, std::string_view sourceName) {
  ColourModel model;
  std::array<bool, kColourCount> seen{};
  std::string error = text::readStatements(text, sourceName, kMagic, kVersion, [&](text::StatementReader& r) {
    if (r.keyword() != "colour") return r.where(r.keyword()) + "unknown keyword (expected 'colour')";
    return colour_text::readColour(r, model, seen);
  });
  if (error.empty()) error = colour_text::missingColour(sourceName, seen);
  if (!error.empty()) return Result<ColourModel>::error(error);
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
