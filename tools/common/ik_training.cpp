#include "ik_training.h"

#include "natural_poses.h"
#include "pose_file.h"
#include "sequence.h"
#include "sim_source.h"

#include "chromocap/pose_math.h"

#include <vector>

namespace chromocap::eval {
namespace {

poses::PoseFile trainingMotion(const HandModel& model, const IkTrainingOptions& o) {
  const std::vector<HandPose> keys =
      dbbuild::naturalPoseCollection(model, static_cast<std::size_t>(o.keyPoses), o.seed);
  poses::PoseFile file;
  for (std::size_t k = 0; k + 1 < keys.size(); ++k)
    for (int f = 0; f < o.framesPerKey; ++f)
      file.poses.push_back(interpolatePoses(keys[k], keys[k + 1],
                                            static_cast<float>(f) / static_cast<float>(o.framesPerKey)));
  return file;
}

}  // namespace

Result<IkTrainingReport> learnIkCovariancesFromSimulation(Session& session, const TrackerConfig& config,
                                                          const CameraIntrinsics& camera,
                                                          const IkTrainingOptions& options) {
  if (!config.stages.ik) return Status::error("IK training needs the IK stage");
  const poses::PoseFile motion = trainingMotion(session.model, options);
  IkTrainingReport report;
  TrackerConfig current = config;
  for (int round = 0; round < options.rounds; ++round) {
    if (Status s = rebuildTracker(session, current, camera); !s) return s;
    sim::SimulationConfig simulation;
    simulation.seed = options.seed;
    SimulatedFrameSource source(session.model, session.garment, simulation,
                                poses::Sequence::fromPoses("ik-training", motion, options.seed));
    // Keep each frame's constraints alive: the training frames hold spans into them.
    std::vector<IkConstraintSet> constraints;
    std::vector<HandPose> priors, truths;
    std::vector<bool> havePrevious;
    constraints.reserve(static_cast<std::size_t>(source.frameCount()));
    Frame frame;
    HandPose previousTruth = HandPose::Zero();
    bool previousFound = false;
    report.frames = 0;
    while (source.next(frame, 0) == 0) {
      ++report.frames;
      const TrackedPose pose = session.tracker->track(frame);
      const TrackerDiagnostics& d = session.tracker->diagnostics();
      const HandPose truth = source.current().truth.pose;
      if (pose.found && d.constraints.count > 0) {
        constraints.push_back(d.constraints);
        priors.push_back(d.prior);
        truths.push_back(truth);
        havePrevious.push_back(previousFound);
        truths.push_back(previousTruth);  // interleaved: [truth, previous truth] per frame
      }
      previousFound = pose.found;
      previousTruth = truth;
    }
    std::vector<IkTrainingFrame> frames;
    for (std::size_t i = 0; i < constraints.size(); ++i) {
      IkTrainingFrame f;
      f.prior = priors[i];
      f.reference = truths[2 * i];
      if (havePrevious[i]) f.previous = truths[2 * i + 1];
      f.constraints = constraints[i].view();
      frames.push_back(f);
    }
    report.trainingFrames = static_cast<int>(frames.size());
    Result<IkCovariances> learned = learnIkCovariances(frames, session.model, camera);
    if (!learned) return Status::error("IK training round " + std::to_string(round + 1) + ": " + learned.message());
    report.covariances = learned.value();
    current.ikCovariances = report.covariances;
  }
  if (Status s = rebuildTracker(session, current, camera); !s) return s;
  return report;
}

}  // namespace chromocap::eval
