// Reads back a JSON-lines file (the json: sinks of chromocap track and chromocapd, the
// simulators' truth.jsonl): one object per non-empty line. A line that does not parse throws
// (nlohmann::json::parse_error), which fails the test that read it.
#pragma once

#include <nlohmann/json.hpp>

#include <fstream>
#include <string>
#include <vector>

namespace chromocap::testing {

inline std::vector<nlohmann::json> readJsonLines(const std::string& path) {
  std::vector<nlohmann::json> out;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(nlohmann::json::parse(line));
  return out;
}

}  // namespace chromocap::testing
