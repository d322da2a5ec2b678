#include "session_file.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>

namespace chromocap::exporting {
namespace {

std::string at(std::string_view source, int line) {
  return std::string(source) + ":" + std::to_string(line) + ": ";
}

}  // namespace

Result<std::vector<SessionFrame>> parseSession(std::string_view text, std::string_view sourceName) {
  using R = Result<std::vector<SessionFrame>>;
  std::vector<SessionFrame> frames;
  std::istringstream in{std::string(text)};
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const nlohmann::json j = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
    if (j.is_discarded() || !j.is_object()) return R::error(at(sourceName, number) + "not a JSON object");
    SessionFrame f;
    for (const char* key : {"frame", "timestampNs", "found", "dofs"})
      if (!j.contains(key)) return R::error(at(sourceName, number) + "missing \"" + key + "\"");
    if (!j["frame"].is_number_unsigned() || !j["timestampNs"].is_number_unsigned())
      return R::error(at(sourceName, number) + "\"frame\" and \"timestampNs\" must be unsigned integers");
    if (!j["found"].is_boolean()) return R::error(at(sourceName, number) + "\"found\" must be true or false");
    f.frame = j["frame"].get<std::uint64_t>();
    f.timestampNs = j["timestampNs"].get<std::uint64_t>();
    f.found = j["found"].get<bool>();
    const nlohmann::json& dofs = j["dofs"];
    if (!dofs.is_array() || dofs.size() != static_cast<std::size_t>(kDofCount))
      return R::error(at(sourceName, number) + "\"dofs\" must be an array of " + std::to_string(kDofCount) + " numbers");
    for (int i = 0; i < kDofCount; ++i) {
      const nlohmann::json& v = dofs[static_cast<std::size_t>(i)];
      if (v.is_number()) {
        f.pose[i] = v.get<float>();
      } else if (v.is_null() && !f.found) {
        f.pose[i] = 0.0f;
      } else {
        return R::error(at(sourceName, number) + "\"dofs\"[" + std::to_string(i) + "] is not a number");
      }
    }
    if (!frames.empty() && f.frame <= frames.back().frame)
      return R::error(at(sourceName, number) + "frame " + std::to_string(f.frame) + " does not follow frame " +
                      std::to_string(frames.back().frame));
    frames.push_back(f);
  }
  if (frames.empty()) return R::error(std::string(sourceName) + ": no frames");
  return frames;
}

Result<HandPose> poseFromNumbers(const std::vector<double>& numbers) {
  if (numbers.size() != static_cast<std::size_t>(kDofCount))
    return Result<HandPose>::error("a pose is " + std::to_string(kDofCount) + " numbers (got " +
                                   std::to_string(numbers.size()) + ")");
  HandPose q;
  for (int i = 0; i < kDofCount; ++i) {
    if (!std::isfinite(numbers[static_cast<std::size_t>(i)]))
      return Result<HandPose>::error("pose number " + std::to_string(i) + " is not finite");
    q[i] = static_cast<float>(numbers[static_cast<std::size_t>(i)]);
  }
  return q;
}

Result<std::vector<HandPose>> parsePoses(std::string_view text, std::string_view sourceName) {
  using R = Result<std::vector<HandPose>>;
  std::vector<HandPose> poses;
  std::istringstream in{std::string(text)};
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    for (char& c : line)
      if (c == ',') c = ' ';
    std::istringstream words(line);
    std::vector<double> values;
    std::string word;
    while (words >> word) {
      char* end = nullptr;
      const double v = std::strtod(word.c_str(), &end);
      if (end == word.c_str() || *end != '\0') return R::error(at(sourceName, number) + "'" + word + "' is not a number");
      values.push_back(v);
    }
    if (values.empty()) continue;
    Result<HandPose> q = poseFromNumbers(values);
    if (!q) return R::error(at(sourceName, number) + q.message());
    poses.push_back(*q);
  }
  if (poses.empty()) return R::error(std::string(sourceName) + ": no poses");
  return poses;
}

std::vector<double> frameTimes(const std::vector<SessionFrame>& frames, double fps) {
  std::vector<double> t;
  bool increasing = frames.size() > 1;
  for (std::size_t i = 1; i < frames.size(); ++i)
    if (frames[i].timestampNs <= frames[i - 1].timestampNs) increasing = false;
  for (const SessionFrame& f : frames) {
    t.push_back(increasing ? static_cast<double>(f.timestampNs - frames.front().timestampNs) * 1e-9
                           : static_cast<double>(f.frame - frames.front().frame) / fps);
  }
  return t;
}

Result<std::vector<HandPose>> heldPoses(const std::vector<SessionFrame>& frames,
                                        std::string_view sourceName) {
  std::size_t first = 0;
  while (first < frames.size() && !frames[first].found) ++first;
  if (first == frames.size())
    return Result<std::vector<HandPose>>::error(std::string(sourceName) + ": no frame found the glove");
  std::vector<HandPose> poses;
  HandPose held = frames[first].pose;
  for (const SessionFrame& f : frames) {
    if (f.found) held = f.pose;
    poses.push_back(held);
  }
  return poses;
}

}  // namespace chromocap::exporting
