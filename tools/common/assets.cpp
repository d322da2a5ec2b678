#include "assets.h"

#include "chromocap/platform/atomic_file.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#ifndef CHROMOCAP_SOURCE_DATA_DIR
#error "CHROMOCAP_SOURCE_DATA_DIR must point at deploy/"
#endif

namespace chromocap::eval {

std::string dataDirectory() {
  if (const char* dir = std::getenv("CHROMOCAP_DATA_DIR"); dir != nullptr && *dir != '\0') return dir;
  return CHROMOCAP_SOURCE_DATA_DIR;
}

std::string defaultGarmentPath() { return dataDirectory() + "/garments/glove20.garment"; }

std::string defaultIkCovariancesPath() {
  const std::string path = dataDirectory() + "/tracker/ik.covariances";
  return std::ifstream(path).good() ? path : std::string();
}

Result<std::string> readTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::error(path + ": cannot open: " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return Status::error(path + ": read failed");
  return text.str();
}

Result<Garment> loadGarment(const std::string& path) {
  Result<std::string> text = readTextFile(path);
  if (!text) return text.status();
  return parseGarment(*text, path);
}

Result<ColourModel> loadColourModel(const std::string& path) {
  Result<std::string> text = readTextFile(path);
  if (!text) return text.status();
  return parseColourModel(*text, path);
}

Status writeTextFile(const std::string& path, const std::string& text) {
  return platform::writeFileAtomically(
      path, std::span<const std::byte>(reinterpret_cast<const std::byte*>(text.data()), text.size()));
}

}  // namespace chromocap::eval
