// chromocap evaluate --stereo: one camera against two on the built-in sequences (§8.2.1).
#pragma once

#include "session.h"
#include "sim_options.h"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace chromocap::cli {

struct StereoEvaluateOptions {
  bool enabled = false;
  std::vector<double> offsetsMs{0.0, 15.0, 30.0};  // camera 2 this much after camera 1
  double baselineMm = 300.0;  // the simulated rig without a profile's stereo statement
  bool compensateOffset = true;
  int rounds = 2;             // StereoTrackerConfig::rounds
  std::string profile;        // the session's --profile: its stereo extrinsics when given
};

void addStereoOptions(CLI::App& command, StereoEvaluateOptions& options);

// Every sequence at every offset; prints (and with `markdown` writes) one table; with
// `picturePrefix` writes <prefix>-<sequence>-<offset>ms.png (two views side by side).
int runStereoEvaluate(eval::Session& session, const StereoEvaluateOptions& options,
                      const std::vector<std::string>& sequences, const SimOptions& sim, bool perFrame,
                      const std::string& picturePrefix, const std::string& markdown,
                      const std::string& database);

}  // namespace chromocap::cli
