#include "chromocap/garment.h"

#include "chromocap/body_layout.h"
#include "chromocap/patch_layout.h"

#include <charconv>
#include <string>
#include <vector>

namespace chromocap {

const char* toString(GarmentKind kind) { return kind == GarmentKind::kBody ? "body" : "hand"; }

const std::array<std::string_view, kPatchCount>& garmentPatchNames(GarmentKind kind) {
  return kind == GarmentKind::kBody ? kBodyPatchNames : kPatchNames;
}

namespace {

constexpr std::string_view kMagic = "chromocap-garment";
constexpr int kVersion = 1;
constexpr std::size_t kMaxTokens = 6;

// Splits a line (comment already removed) into whitespace-separated tokens. Returns the count,
// or kMaxTokens + 1 when there are too many.
std::size_t tokenize(std::string_view line, std::array<std::string_view, kMaxTokens>& out) {
  std::size_t n = 0;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    if (i == line.size()) break;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
    if (n == kMaxTokens) return kMaxTokens + 1;
    out[n++] = line.substr(i, j - i);
    i = j;
  }
  return n;
}

bool parseInt(std::string_view s, int& out) {
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && p == s.data() + s.size();
}

class Parser {
 public:
  explicit Parser(std::string_view source) : source_(source) {}

  Status line(int number, std::string_view text);
  Result<Garment> finish();

 private:
  Status fail(std::string what) const {
    return Status::error(std::string(source_) + ":" + std::to_string(line_) + ": " + what);
  }
  Status integer(std::string_view token, std::string_view field, int lo, int hi, int& out) const;
  Status header(const std::array<std::string_view, kMaxTokens>& t, std::size_t n);
  Status colour(const std::array<std::string_view, kMaxTokens>& t, std::size_t n);
  Status patch(const std::array<std::string_view, kMaxTokens>& t, std::size_t n);

  std::string_view source_;
  int line_ = 0;
  bool sawHeader_ = false;
  int nameLine_ = 0;
  int kindLine_ = 0;
  int firstPatchLine_ = 0;
  std::array<int, kColourCount> colourLine_{};
  std::array<int, kPatchCount> patchLine_{};
  Garment g_;
};

Status Parser::integer(std::string_view token, std::string_view field, int lo, int hi,
                       int& out) const {
  if (!parseInt(token, out)) {
    return fail(std::string(field) + " '" + std::string(token) + "' is not an integer");
  }
  if (out < lo || out > hi) {
    return fail(std::string(field) + " " + std::to_string(out) + " out of range " +
                std::to_string(lo) + ".." + std::to_string(hi));
  }
  return Status::ok();
}

Status Parser::header(const std::array<std::string_view, kMaxTokens>& t, std::size_t n) {
  int version = 0;
  if (n != 2 || t[0] != kMagic || !parseInt(t[1], version)) {
    return fail("not a garment file (expected first line 'chromocap-garment 1')");
  }
  if (version != kVersion) {
    return fail("format version " + std::to_string(version) + " not supported (only 1)");
  }
  sawHeader_ = true;
  return Status::ok();
}

Status Parser::colour(const std::array<std::string_view, kMaxTokens>& t, std::size_t n) {
  if (n != 6) return fail("colour needs 5 fields: <id> <name> <r> <g> <b>");
  int id = 0;
  if (Status s = integer(t[1], "colour", 1, kColourCount, id); !s) return s;
  const auto k = static_cast<std::size_t>(id - 1);
  if (colourLine_[k] != 0) {
    return fail("colour " + std::to_string(id) + " defined twice (first on line " +
                std::to_string(colourLine_[k]) + ")");
  }
  static constexpr std::array<std::string_view, 3> kChannel = {"red", "green", "blue"};
  for (std::size_t c = 0; c < 3; ++c) {
    int v = 0;
    if (Status s = integer(t[3 + c], std::string("colour ") + std::to_string(id) + " " +
                                              std::string(kChannel[c]), 0, 255, v); !s) {
      return s;
    }
    g_.albedo[k][c] = static_cast<std::uint8_t>(v);
  }
  g_.colourNames[k] = std::string(t[2]);
  colourLine_[k] = line_;
  return Status::ok();
}

Status Parser::patch(const std::array<std::string_view, kMaxTokens>& t, std::size_t n) {
  if (n != 4) return fail("patch needs 3 fields: <id> <name> <colour id>");
  int id = 0;
  if (Status s = integer(t[1], "patch", 1, kPatchCount, id); !s) return s;
  const auto k = static_cast<std::size_t>(id - 1);
  if (patchLine_[k] != 0) {
    return fail("patch " + std::to_string(id) + " assigned twice (first on line " +
                std::to_string(patchLine_[k]) + ")");
  }
  const auto& names = garmentPatchNames(g_.kind);
  if (t[2] != names[k]) {
    return fail("patch " + std::to_string(id) + " is named '" + std::string(names[k]) +
                "', not '" + std::string(t[2]) + "'");
  }
  int colourId = 0;
  if (Status s = integer(t[3], "patch " + std::to_string(id) + " colour", 1, kColourCount,
                         colourId); !s) {
    return s;
  }
  g_.patchColour[k] = static_cast<std::uint8_t>(colourId);
  patchLine_[k] = line_;
  if (firstPatchLine_ == 0) firstPatchLine_ = line_;
  return Status::ok();
}

Status Parser::line(int number, std::string_view text) {
  line_ = number;
  if (const std::size_t hash = text.find('#'); hash != std::string_view::npos) {
    text = text.substr(0, hash);
  }
  std::array<std::string_view, kMaxTokens> t;
  const std::size_t n = tokenize(text, t);
  if (!sawHeader_) {
    // The magic line must come first; only comments and blank lines may precede it.
    return n == 0 ? Status::ok() : header(t, n);
  }
  if (n == 0) return Status::ok();
  if (n > kMaxTokens) return fail("too many fields");
  if (t[0] == "colour") return colour(t, n);
  if (t[0] == "patch") return patch(t, n);
  if (t[0] == "kind") {
    if (n != 2 || (t[1] != "hand" && t[1] != "body")) return fail("kind must be 'hand' or 'body'");
    if (kindLine_ != 0) {
      return fail("kind given twice (first on line " + std::to_string(kindLine_) + ")");
    }
    if (firstPatchLine_ != 0) {
      return fail("kind must come before the patches (first patch on line " +
                  std::to_string(firstPatchLine_) + ")");
    }
    g_.kind = t[1] == "body" ? GarmentKind::kBody : GarmentKind::kHand;
    kindLine_ = line_;
    return Status::ok();
  }
  if (t[0] == "name") {
    if (n != 2) return fail("name needs exactly one token");
    if (nameLine_ != 0) {
      return fail("name given twice (first on line " + std::to_string(nameLine_) + ")");
    }
    g_.name = std::string(t[1]);
    nameLine_ = line_;
    return Status::ok();
  }
  return fail("unknown keyword '" + std::string(t[0]) + "'");
}

Result<Garment> Parser::finish() {
  const std::string prefix = std::string(source_) + ": ";
  if (!sawHeader_) return Result<Garment>::error(prefix + "empty file (no 'chromocap-garment 1')");
  if (nameLine_ == 0) return Result<Garment>::error(prefix + "missing 'name'");
  for (int c = 1; c <= kColourCount; ++c) {
    if (colourLine_[static_cast<std::size_t>(c - 1)] == 0) {
      return Result<Garment>::error(prefix + "colour " + std::to_string(c) + " not defined");
    }
  }
  std::array<int, kColourCount> uses{};
  for (int p = 1; p <= kPatchCount; ++p) {
    const auto k = static_cast<std::size_t>(p - 1);
    if (patchLine_[k] == 0) {
      return Result<Garment>::error(prefix + "patch " + std::to_string(p) + " (" +
                                    std::string(garmentPatchNames(g_.kind)[k]) + ") not assigned");
    }
    ++uses[static_cast<std::size_t>(g_.patchColour[k] - 1)];
  }
  for (int c = 1; c <= kColourCount; ++c) {
    const int u = uses[static_cast<std::size_t>(c - 1)];
    if (u != 2) {
      return Result<Garment>::error(prefix + "colour " + std::to_string(c) + " (" +
                                    g_.colourNames[static_cast<std::size_t>(c - 1)] +
                                    ") used by " + std::to_string(u) +
                                    " patches; each colour must cover exactly two (§3.3)");
    }
  }
  return g_;
}

}  // namespace

Result<Garment> parseGarment(std::string_view text, std::string_view sourceName) {
  Parser parser(sourceName);
  int number = 0;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    if (Status s = parser.line(++number, text.substr(start, end - start)); !s) return s;
    start = end + 1;
  }
  return parser.finish();
}

}  // namespace chromocap
