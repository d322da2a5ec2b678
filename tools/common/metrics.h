// The measures of §6.2 on sequences with ground truth: root-relative 3-D joint error, 2-D
// keypoint error, jitter (deviation from the 5-frame local average) and time per stage.
#pragma once

#include "chromocap/tracked_pose.h"
#include "chromocap/tracker.h"
#include "chromocap/types.h"

#include <string>
#include <vector>

namespace chromocap::eval {

struct FrameRecord {
  bool found = false;
  float confidence = 0.0f;
  HandPose estimate = HandPose::Zero();
  HandPose truth = HandPose::Zero();
  Joints3 estimate3{}, truth3{};
  Joints2 estimate2{}, truth2{};
  GloveBox box;  // the tracker's glove box (TrackedPose::box), pixels
  bool distractorContact = false;  // the simulator's: a distractor touches or lies under the glove
  StageTimes times;
};

// Mean over the 21 joints of |(e_j - e_wrist) - (t_j - t_wrist)| (mm): pose error with the
// global translation taken out, as hand-pose benchmarks report it.
float rootRelativeJointError(const Joints3& estimate, const Joints3& truth);
float keypointError(const Joints2& estimate, const Joints2& truth);  // mean px
// The glove's box is on the hand: every true 2-D joint lies inside the box grown by a quarter
// of its side on each side (the box is the square crop; a pointing fingertip may poke out).
// A box that took in an object beside the hand still holds the hand; the joint error says
// what the object cost.
bool boxHoldsHand(const GloveBox& box, const Joints2& truth);

struct SequenceMetrics {
  std::string name;
  int frames = 0;
  int found = 0;
  double jointErrorMm = 0, jointErrorMedianMm = 0;  // root-relative, over found frames
  double keypointErrorPx = 0;                       // over found frames
  double jitterMm = 0;       // §6.2: mean |J_t - mean(J_t-2..t+2)| of the estimate (mm)
  double truthJitterMm = 0;  // the same of the ground truth: the part that is real motion
  double meanPoseErrorMm = 0;  // baseline: always answer the sequence's mean pose
  double boxOnHand = 0;        // share of found frames whose box holds the hand (boxHoldsHand)
  int contactFrames = 0;       // frames in which a distractor touched or lay under the glove
  StageTimes medianTimes;      // per stage, over found frames
};

// `meanPoseJoints`: root-relative joints of the baseline answer (see evaluate command).
SequenceMetrics summarise(const std::string& name, const std::vector<FrameRecord>& frames,
                          const Joints3& meanPoseJoints);

}  // namespace chromocap::eval
