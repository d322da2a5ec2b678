// `chromocap body ...` (ch. 6): the shirt's database, simulated two-camera sequences and the
// §6.3 evaluation. `chromocap db build --garment <a kind body garment>` lands here too.
#pragma once

#include "body_database.h"

#include <CLI/CLI.hpp>

#include <string>

namespace chromocap::cli {

struct BodyDatabaseArgs {
  std::string output;
  std::string garment;
  BodyShape shape;
  dbbuild::BodyBuildOptions options;
  bool quiet = false;
};
int runBodyDatabaseBuild(const BodyDatabaseArgs& args);

void addBodyCommand(CLI::App& app, int& exitCode);
// `chromocap evaluate --db D --garment G` with a body garment: the body evaluation's defaults.
int runBodyEvaluation(const std::string& database, const std::string& garment);

}  // namespace chromocap::cli
