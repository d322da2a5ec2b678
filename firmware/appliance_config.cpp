#include "appliance_config.h"

#include <charconv>
#include <cstdlib>
#include <utility>
#include <vector>

namespace chromocap::firmware {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

bool parseInt(std::string_view text, int min, int max, int& out) {
  int value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || value < min || value > max) return false;
  out = value;
  return true;
}

bool parseDouble(const std::string& text, double min, double max, double& out) {
  char* end = nullptr;
  const double value = text.empty() ? 0 : std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !(value >= min && value <= max)) return false;
  out = value;
  return true;
}

bool parseBool(std::string_view text, bool& out) {
  if (text == "true" || text == "yes" || text == "1") out = true;
  else if (text == "false" || text == "no" || text == "0") out = false;
  else return false;
  return true;
}

}  // namespace

bool sameSessionSettings(const ApplianceConfig& a, const ApplianceConfig& b) {
  const auto sim = [](const std::string& s) { return s.rfind("sim:", 0) == 0; };
  return a.database == b.database && a.garment == b.garment && a.database2 == b.database2 &&
         a.garment2 == b.garment2 && a.source2.empty() == b.source2.empty() && sim(a.source) == sim(b.source) && a.colours == b.colours &&
         a.profile == b.profile && a.scaleHand == b.scaleHand && a.neighbours == b.neighbours && a.lookup == b.lookup && a.rerank == b.rerank &&
         a.staticCamera == b.staticCamera && a.hypothesisCluster == b.hypothesisCluster &&
         a.hypothesisPrevious == b.hypothesisPrevious;
}

// "cluster", "previous", both comma-separated, or "none".
bool parseHypotheses(std::string_view text, bool& cluster, bool& previous) {
  cluster = previous = false;
  while (true) {
    const std::size_t comma = text.find(',');
    const std::string_view name = trim(text.substr(0, comma));
    if (name == "cluster") cluster = true;
    else if (name == "previous") previous = true;
    else if (name != "none") return false;
    if (comma == std::string_view::npos) return true;
    text.remove_prefix(comma + 1);
  }
}

bool parseLookupMethod(std::string_view text, LookupMethod& out) {
  if (text == "auto") out = LookupMethod::Auto;
  else if (text == "hamming") out = LookupMethod::Hamming;
  else if (text == "brute-force") out = LookupMethod::BruteForce;
  else return false;
  return true;
}

Status parseApplianceConfig(std::string_view text, std::string_view sourceName, ApplianceConfig& config) {
  int lineNumber = 0;
  // A key set twice is a mistake (last-wins would hide it): every key but `sink` appears once.
  std::vector<std::pair<std::string, int>> seen;
  while (!text.empty()) {
    const std::size_t eol = text.find('\n');
    std::string_view line = text.substr(0, eol);
    text = eol == std::string_view::npos ? std::string_view() : text.substr(eol + 1);
    ++lineNumber;
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    line = trim(line);
    if (line.empty()) continue;
    const std::string where = std::string(sourceName) + ":" + std::to_string(lineNumber) + ": ";
    const std::size_t eq = line.find('=');
    if (eq == std::string_view::npos) return Status::error(where + "expected 'key = value'");
    const std::string_view key = trim(line.substr(0, eq));
    const std::string value(trim(line.substr(eq + 1)));
    if (value.empty()) return Status::error(where + std::string(key) + ": empty value");
    if (key != "sink") {
      for (const auto& [name, line0] : seen)
        if (name == key)
          return Status::error(where + "duplicate key '" + std::string(key) + "' (first set on line " +
                               std::to_string(line0) + ")");
      seen.emplace_back(key, lineNumber);
    }
    if (key == "database") config.database = value;
    else if (key == "garment") config.garment = value;
    else if (key == "colours") config.colours = value;
    else if (key == "profile") config.profile = value;
    else if (key == "scale_hand") {
      if (!parseBool(value, config.scaleHand))
        return Status::error(where + "scale_hand: '" + value + "' is not true or false");
    }
    else if (key == "source") config.source = value;
    else if (key == "database2") config.database2 = value;
    else if (key == "garment2") config.garment2 = value;
    else if (key == "source2") config.source2 = value;
    else if (key == "sink") config.sinks.push_back(value);
    else if (key == "sequence") config.sequence = value;
    else if (key == "strip") config.strip = value;
    else if (key == "overlay") config.overlay = value;
    else if (key == "frames") {
      if (!parseInt(value, 0, 1 << 30, config.frames))
        return Status::error(where + "frames: '" + value + "' is not a count >= 0");
    } else if (key == "neighbours") {
      if (!parseInt(value, 1, 32, config.neighbours))
        return Status::error(where + "neighbours: '" + value + "' is not within 1..32");
    } else if (key == "lookup") {
      if (!parseLookupMethod(value, config.lookup))
        return Status::error(where + "lookup: '" + value + "' is not auto, hamming or brute-force");
    } else if (key == "rerank") {
      if (!parseInt(value, 1, static_cast<int>(kHammingMaxK), config.rerank))
        return Status::error(where + "rerank: '" + value + "' is not within 1.." + std::to_string(kHammingMaxK));
    } else if (key == "static_camera") {
      if (!parseBool(value, config.staticCamera))
        return Status::error(where + "static_camera: '" + value + "' is not true or false");
    } else if (key == "hypotheses") {
      if (!parseHypotheses(value, config.hypothesisCluster, config.hypothesisPrevious))
        return Status::error(where + "hypotheses: '" + value + "' is not cluster, previous, both (comma-separated) or none");
    } else if (key == "record") {
      config.record = value;
    } else if (key == "record2") {
      config.record2 = value;
    } else if (key == "record_max_mb") {
      if (!parseInt(value, 0, 1 << 20, config.recordMaxMb))
        return Status::error(where + "record_max_mb: '" + value + "' is not a size in MiB >= 0");
    } else if (key == "record_keep") {
      if (!parseInt(value, 0, 1 << 20, config.recordKeep))
        return Status::error(where + "record_keep: '" + value + "' is not a count >= 0");
    } else if (key == "record_codec") {
      if (value == "deflate") config.recordRaw = false;
      else if (value == "raw") config.recordRaw = true;
      else return Status::error(where + "record_codec: '" + value + "' is not deflate or raw");
    } else if (key == "pace") {
      if (!parseDouble(value, 0.0, 1000.0, config.pace))
        return Status::error(where + "pace: '" + value + "' is not a frame rate within 0..1000");
    } else if (key == "stats") {
      if (!parseInt(value, 0, 86400, config.statsSeconds))
        return Status::error(where + "stats: '" + value + "' is not a period in seconds within 0..86400");
    } else {
      return Status::error(where + "unknown key '" + std::string(key) +
                           "' (known: database, garment, database2, garment2, colours, profile, scale_hand, source, source2, sink, sequence, frames, "
                           "neighbours, lookup, rerank, static_camera, hypotheses, strip, overlay, record, record2, record_max_mb, record_keep, record_codec, "
                           "pace, stats)");
    }
  }
  return Status::ok();
}

}  // namespace chromocap::firmware
