// chromocap evaluate --hands 2: the two-hand sequences (tools/poses/two_hand_sequence.h)
// tracked by the MultiHandTracker, with per-hand error and identity (two_hand_run.h).
#pragma once

#include "sim_options.h"
#include "two_hand_session.h"

#include <string>
#include <vector>

namespace chromocap::cli {

struct TwoHandEvaluateArgs {
  std::string secondDatabase;  // --db2
  std::string secondGarment;   // --garment2
  std::string picture;         // --picture PREFIX: <prefix>-<sequence>.png
  std::vector<int> pictureFrames;  // --picture-frames: these frames (default six evenly spread)
  int challenge = MultiHandConfig{}.challengeInterval;  // --challenge N (multi_hand_tracker.h)
};

// `sequences` empty: all two-hand sequences. Exit code: 0, 1 (output failed), 2 (bad input).
int runTwoHandEvaluate(const eval::SessionOptions& first, const TwoHandEvaluateArgs& args,
                       std::vector<std::string> sequences, const SimOptions& sim, bool perFrame,
                       const std::string& markdown);

}  // namespace chromocap::cli
