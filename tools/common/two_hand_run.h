// Runs a two-hand sequence through a MultiHandTracker and measures it: §6.2's measures per
// hand (metrics.h) and identity, with a picture of whole frames showing both estimates.
//
// Identity: a frame in which hand h is found keeps h's identity when its estimated 2-D joints
// are nearer (mean over the 21 joints) hand h's true joints than the other hand's.
#pragma once

#include "metrics.h"

#include "chromocap/multi_hand_tracker.h"
#include "sim/two_hand_simulator.h"
#include "two_hand_sequence.h"

#include <array>
#include <ostream>
#include <string>
#include <vector>

namespace chromocap::eval {

struct TwoHandMetrics {
  std::string name;
  int frames = 0;
  std::array<SequenceMetrics, 2> hands;  // per hand, as the one-hand evaluation
  std::array<int, 2> identityKept{};     // found frames nearer the hand's own truth
  std::array<int, 2> yielded{};          // frames a hand lost a duplicate resolution
  std::array<double, 2> worstJointErrorMm{};  // the largest root-relative joint error of a found frame
  std::uint64_t medianFrameNs = 0;       // both trackers together
  double identityRate(int hand) const {
    const int found = hands[static_cast<std::size_t>(hand)].found;
    return found > 0 ? static_cast<double>(identityKept[static_cast<std::size_t>(hand)]) / found : 0.0;
  }
};

struct TwoHandRunOptions {
  std::ostream* perFrame = nullptr;  // one line per frame when set
  int pictureTiles = 0;              // whole frames (half size) side by side in the picture
  std::vector<int> pictureFrames;    // those frames (with pictureTiles > 0), else evenly spread
};

struct TwoHandRun {
  TwoHandMetrics metrics;
  RgbImage picture;                                 // when pictureTiles > 0
  std::vector<std::array<TrackedPose, 2>> poses;    // per frame, hand 0 and hand 1
};

// Hand h of the tracker is hand h of the simulator and the sequence. Resets the tracker first.
TwoHandRun runTwoHands(MultiHandTracker& tracker, sim::TwoHandSimulator& simulator,
                       const poses::TwoHandSequence& sequence,
                       const std::array<const HandModel*, 2>& models, const TwoHandRunOptions& options);

// The metrics as a Markdown table (one row per sequence and hand).
std::string twoHandTable(const std::vector<TwoHandMetrics>& all);

}  // namespace chromocap::eval
