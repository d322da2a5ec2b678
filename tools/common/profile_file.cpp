#include "profile_file.h"

#include "assets.h"

#include <filesystem>

namespace chromocap::eval {

Result<CalibrationProfile> loadProfile(const std::string& path) {
  Result<std::string> text = readTextFile(path);
  if (!text) return text.status();
  return parseProfile(*text, path);
}

Status saveProfile(const std::string& path, const CalibrationProfile& profile) {
  if (Status s = validateProfile(profile); !s) return Status::error(path + ": " + s.message());
  return writeTextFile(path, formatProfile(profile));
}

Result<std::optional<ColourModel>> profileColours(const CalibrationProfile& profile, const std::string& profilePath) {
  if (profile.colours) return std::optional<ColourModel>(*profile.colours);
  if (profile.colourModelPath.empty()) return std::optional<ColourModel>();
  std::filesystem::path p(profile.colourModelPath);
  if (p.is_relative()) p = std::filesystem::path(profilePath).parent_path() / p;
  Result<ColourModel> model = loadColourModel(p.string());
  if (!model) return Result<std::optional<ColourModel>>::error(profilePath + ": colour-model: " + model.message());
  return std::optional<ColourModel>(*model);
}

}  // namespace chromocap::eval

namespace chromocap::eval {

Result<std::optional<SessionProfile>> loadSessionProfile(const std::string& path) {
  if (path.empty()) return std::optional<SessionProfile>();
  Result<CalibrationProfile> profile = loadProfile(path);
  if (!profile) return profile.status();
  Result<std::optional<ColourModel>> colours = profileColours(*profile, path);
  if (!colours) return colours.status();
  return std::optional<SessionProfile>(SessionProfile{profile->camera, *colours, profile->whiteBalance, profile->handLengthMm});
}

}  // namespace chromocap::eval
