// Runs the chromocap command (CHROMOCAP_CLI, set by CMake) with its output captured.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

namespace chromocap::testing {

struct CliRun {
  int status;
  std::string output;
};

// Runs a whole shell command line (its program quoted by the caller) with its output captured.
inline CliRun runCommand(const std::string& command) {
  const std::string log =
      (std::filesystem::temp_directory_path() / ("chromocap_cli_test_" + std::to_string(::getpid()) + ".log")).string();
  const int rc = std::system((command + " > '" + log + "' 2>&1").c_str());
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, text.str()};
}

inline CliRun runCli(const std::string& args) {
  // Quoted: the build tree may be in a path with spaces (a clone under "/tmp/a b").
  return runCommand("'" + std::string(CHROMOCAP_CLI) + "' " + args);
}

}  // namespace chromocap::testing
