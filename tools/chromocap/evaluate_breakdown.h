// `chromocap evaluate --breakdown`: where a sequence's joint error comes from. The tracked
// pose's root-relative error is split into what the global rotation costs (the truth's
// fingers under the estimate's rotation) and what the finger angles cost (the estimate's
// fingers under the truth's rotation), per finger, and per finger DOF in degrees; the same
// for the prior q_p (the blended, placed neighbours before IK), so a change can be placed on
// the lookup's side or the IK's.
#pragma once

#include "chromocap/hand_model.h"
#include "chromocap/types.h"
#include "metrics.h"

#include <string>
#include <vector>

namespace chromocap::cli {

struct ErrorBreakdown {
  int frames = 0;                              // frames tracked
  double jointMm = 0.0;                        // mean root-relative joint error
  double rotationOnlyMm = 0.0;                 // truth's fingers, the estimate's rotation
  double fingersOnlyMm = 0.0;                  // the estimate's fingers, truth's rotation
  double rotationDeg = 0.0;                    // mean geodesic rotation error
  std::array<double, kFingerCount> fingerMm{}; // fingersOnly, mean over each finger's 4 joints
  std::array<double, 20> dofDeg{};             // mean |estimate - truth| per finger DOF
};

// Accumulates one frame: `estimate` against `truth` (poses in the camera frame).
void addToBreakdown(const HandModel& model, const HandPose& estimate, const HandPose& truth,
                    ErrorBreakdown& b);
// Divides the sums by the frame count.
void finishBreakdown(ErrorBreakdown& b);

// Markdown rows "| sequence | what | joint | rotation-only | fingers-only | rot deg | thumb..little |"
// and a per-DOF table below.
std::string breakdownTable(const std::vector<std::pair<std::string, ErrorBreakdown>>& rows);

}  // namespace chromocap::cli
