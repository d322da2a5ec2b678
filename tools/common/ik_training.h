// Learns the §4.3 covariances R, Q and P for a tracker by tracking simulated training motion
// against its ground truth (§5.3.4: "trained off-line on ground-truth data"). The training
// motion is not one of the evaluation sequences: random natural poses (tools/dbbuild, the
// database's own pose distribution, another seed) joined by smooth transitions, with the
// generated global motion of pose_file.h's finger-only files.
#pragma once

#include "session.h"

#include "chromocap/ik_covariances.h"

#include <cstdint>

namespace chromocap::eval {

struct IkTrainingOptions {
  int keyPoses = 40;          // natural poses visited
  int framesPerKey = 12;      // frames of each transition (30 fps)
  std::uint64_t seed = 1001;  // motion and simulation
  int rounds = 2;             // learn, track again with what was learned, learn again
};

struct IkTrainingReport {
  IkCovariances covariances;
  int frames = 0;        // frames tracked in the last round
  int trainingFrames = 0;  // of those, the ones with an IK solve
};

// Tracks with the session's tracker configuration (IK on) and returns the learned covariances.
// The session's tracker is rebuilt with them between rounds and left with the final ones.
Result<IkTrainingReport> learnIkCovariancesFromSimulation(Session& session, const TrackerConfig& config,
                                                          const CameraIntrinsics& camera,
                                                          const IkTrainingOptions& options);

}  // namespace chromocap::eval
