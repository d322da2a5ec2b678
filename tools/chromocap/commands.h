// The `chromocap` command-line tool: one function per subcommand, each registering its options
// on the CLI11 app and running when chosen.
#pragma once

#include "session.h"

#include <CLI/CLI.hpp>

namespace chromocap::cli {

// Each adds its subcommand to `app`; the callback runs it and sets the process exit code.
void addDatabaseCommands(CLI::App& app, int& exitCode);
void addColoursCommand(CLI::App& app, int& exitCode);
void addCalibrateCommand(CLI::App& app, int& exitCode);
void addSimulateCommand(CLI::App& app, int& exitCode);
void addTrackCommand(CLI::App& app, int& exitCode);
void addEvaluateCommand(CLI::App& app, int& exitCode);
void addFigureCommand(CLI::App& app, int& exitCode);
void addIkCommand(CLI::App& app, int& exitCode);
void addGarmentCommand(CLI::App& app, int& exitCode);
void addExportCommand(CLI::App& app, int& exitCode);
// garment study, registered under `garment` (garment_study_command.cpp).
void addGarmentStudyCommand(CLI::App& garmentCommand, int& exitCode);
// garment twin, registered under `garment` (garment_twin_command.cpp).
void addGarmentTwinCommand(CLI::App& garmentCommand, int& exitCode);

// --db, --garment, --colours, -k: shared by track and evaluate.
void addSessionOptions(CLI::App& command, eval::SessionOptions& session);

}  // namespace chromocap::cli
