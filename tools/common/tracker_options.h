// The tracker's tuning flags (the §4.3 IK's terms, the rotation search, the IK hypotheses, the
// silhouette gate, the touch cut and the static camera), defined once for every program that
// runs a Tracker from the command line: `chromocap evaluate` and bench/tracker_frame.
#pragma once

#include "chromocap/tracker.h"

#include <CLI/CLI.hpp>

namespace chromocap::eval {

// Adds the flags to `command`; each writes into `config` when given. `config`'s values at the
// call are the printed defaults, so `config` must outlive the parse.
void addTrackerOptions(CLI::App& command, TrackerConfig& config);

}  // namespace chromocap::eval
