// The hand-size search's IK solve (§6.1.1, §4.3): the user holds the hand flat against the
// desk, so the palm's normal is the desk's and the fingers are straight. The tracker's own pose
// carries the database's orientation error (on a 45-degree view of the flat hand, 20-30 degrees
// before its IK and 10-15 after, hand_size_test), and a hand tilted wrongly must be placed at the
// wrong depth to match the patch centroids; a known tilt leaves depth as the one free quantity.
#pragma once

#include "chromocap/camera.h"
#include "chromocap/hand_model.h"
#include "chromocap/ik_constraint.h"
#include "chromocap/ik_covariances.h"
#include "chromocap/profile.h"
#include "chromocap/types.h"

#include <optional>

namespace chromocap::calib {

// The tracked pose turned flat onto the desk: its palm normal (hand +z, dorsal) set to the
// desk's normal, its fingers' direction projected into the desk plane (the yaw kept), finger
// angles zero, translation kept.
HandPose flattenOntoDesk(const HandPose& tracked, const DeskPlane& desk);

// Solves §4.3's IK from the tracker's constraints (their vertices, observed patch centroids)
// about flattenOntoDesk(tracked): a firm prior on the tilt (1 degree) and the finger angles
// (3 degrees), a loose one on the yaw about the desk normal (30 degrees) and none to speak of
// on the translation. Returns nullopt with fewer than four constraints.
std::optional<HandPose> solveFlatOnDesk(const HandModel& model, const CameraIntrinsics& camera,
                                        const Eigen::Matrix2d& constraintCovariance,
                                        const IkConstraintSet& constraints, const HandPose& tracked,
                                        const DeskPlane& desk);

}  // namespace chromocap::calib
