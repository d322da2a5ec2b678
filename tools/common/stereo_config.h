// The two-camera hand tracker's configuration from the single-camera one (docs/STEREO.md): each
// view runs the session's TrackerConfig, the two-view solve takes its IK settings and
// covariances. One place for `chromocap evaluate --stereo` and the live stereo mode, so the two
// always track with the same settings.
#pragma once

#include "chromocap/stereo_tracker.h"
#include "chromocap/tracker.h"

namespace chromocap::eval {

// rounds: two-view solves per pair (StereoTrackerConfig::rounds); compensateOffset: camera 2's
// lag in the solve (StereoTrackerConfig::compensateOffset). The rest keeps its defaults.
inline StereoTrackerConfig stereoConfigFrom(const TrackerConfig& view, int rounds, bool compensateOffset) {
  StereoTrackerConfig config;
  config.view = view;
  config.covariances = view.ikCovariances;
  config.ik = view.ik;
  config.rounds = rounds;
  config.compensateOffset = compensateOffset;
  return config;
}

}  // namespace chromocap::eval
