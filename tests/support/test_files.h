// What the tests that run a program and read back its files share: the environment the CMake
// test set-up passes (databases, the source tree), a temporary folder per test, whole-file reads
// and writes. Header-only; link chromocap_test_files for the include path and GoogleTest.
#pragma once

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

namespace chromocap::testing {

// The variable's value, or "" when it is not set.
inline std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

// A garment file of the source tree's deploy/garments (CHROMOCAP_SOURCE_DIR).
inline std::string garmentPath(const std::string& name) {
  return env("CHROMOCAP_SOURCE_DIR") + "/deploy/garments/" + name;
}

// A fresh folder for the running test, named after its suite, its name and this process (test
// programs run in parallel under ctest), short enough for a Unix socket inside it, removed with everything in it at the end.
struct TempDir {
  TempDir() {
    const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
    // At most ~50 characters, so that a socket path inside stays within sun_path's 108.
    const std::string name = std::string(test->test_suite_name()) + "." + test->name();
    path = std::filesystem::temp_directory_path() /
           ("cc_" + name.substr(0, 32) + "." + std::to_string(std::hash<std::string>{}(name) % 100000) + "." +
            std::to_string(::getpid()));
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string file(const std::string& name) const { return (path / name).string(); }
  std::filesystem::path path;
};

// The whole file ("" when it cannot be read).
inline std::string readAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void writeText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

}  // namespace chromocap::testing
