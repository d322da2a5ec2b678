// chromocap: build pose databases, simulate the glove, track video and evaluate the tracker.
#include "body_commands.h"
#include "commands.h"

#include "chromocap/config.h"

int main(int argc, char** argv) {
  CLI::App app{"chromocap " CHROMOCAP_VERSION
               " - colour-glove hand tracking (Wang, Practical Color-Based Motion Capture, 2011).\n"
               "Run 'chromocap <command> --help' for a command's options."};
  app.require_subcommand(1);
  int exitCode = 0;
  chromocap::cli::addDatabaseCommands(app, exitCode);
  chromocap::cli::addColoursCommand(app, exitCode);
  chromocap::cli::addCalibrateCommand(app, exitCode);
  chromocap::cli::addSimulateCommand(app, exitCode);
  chromocap::cli::addTrackCommand(app, exitCode);
  chromocap::cli::addEvaluateCommand(app, exitCode);
  chromocap::cli::addFigureCommand(app, exitCode);
  chromocap::cli::addIkCommand(app, exitCode);
  chromocap::cli::addGarmentCommand(app, exitCode);
  chromocap::cli::addExportCommand(app, exitCode);
  chromocap::cli::addBodyCommand(app, exitCode);
  CLI11_PARSE(app, argc, argv);
  return exitCode;
}
