#include "evaluate_breakdown.h"

#include "chromocap/pose_math.h"

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

namespace chromocap::cli {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

Mat3f rotationOf(const HandPose& q) {
  const Vec3f r = q.segment<3>(dof::kRx);
  const float a = r.norm();
  return a > 0.0f ? Eigen::AngleAxisf(a, r / a).toRotationMatrix() : Mat3f::Identity();
}

// Mean of |(e_j - e_0) - (t_j - t_0)| over the joints in [first, last).
double rootRelative(const Joints3& e, const Joints3& t, int first, int last) {
  double sum = 0.0;
  for (int j = first; j < last; ++j) {
    const auto i = static_cast<std::size_t>(j);
    sum += static_cast<double>(((e[i] - e[0]) - (t[i] - t[0])).norm());
  }
  return sum / (last - first);
}

}  // namespace

void addToBreakdown(const HandModel& model, const HandPose& estimate, const HandPose& truth,
                    ErrorBreakdown& b) {
  Joints3 e, t, rotOnly, fingersOnly;
  model.forwardKinematics(estimate, e);
  model.forwardKinematics(truth, t);
  HandPose q = truth;
  q.segment<3>(dof::kRx) = estimate.segment<3>(dof::kRx);
  model.forwardKinematics(q, rotOnly);
  q = estimate;
  q.head<6>() = truth.head<6>();
  model.forwardKinematics(q, fingersOnly);
  b.jointMm += rootRelative(e, t, 0, kJointCount);
  b.rotationOnlyMm += rootRelative(rotOnly, t, 0, kJointCount);
  b.fingersOnlyMm += rootRelative(fingersOnly, t, 0, kJointCount);
  const Eigen::AngleAxisf d(rotationOf(estimate) * rotationOf(truth).transpose());
  b.rotationDeg += static_cast<double>(d.angle()) * kDeg;
  for (int f = 0; f < kFingerCount; ++f)
    b.fingerMm[static_cast<std::size_t>(f)] += rootRelative(fingersOnly, t, 1 + 4 * f, 5 + 4 * f);
  for (int i = 0; i < 20; ++i)
    b.dofDeg[static_cast<std::size_t>(i)] +=
        std::abs(static_cast<double>(estimate[dof::kFirstFinger + i] - truth[dof::kFirstFinger + i])) * kDeg;
  ++b.frames;
}

void finishBreakdown(ErrorBreakdown& b) {
  if (b.frames == 0) return;
  const double n = b.frames;
  b.jointMm /= n;
  b.rotationOnlyMm /= n;
  b.fingersOnlyMm /= n;
  b.rotationDeg /= n;
  for (double& v : b.fingerMm) v /= n;
  for (double& v : b.dofDeg) v /= n;
}

std::string breakdownTable(const std::vector<std::pair<std::string, ErrorBreakdown>>& rows) {
  std::ostringstream out;
  char cell[160];
  out << "| sequence | joint mm | rotation only | fingers only | rotation deg | thumb | index | middle | ring | little |\n"
         "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& [name, b] : rows) {
    std::snprintf(cell, sizeof cell, "| %s | %.1f | %.1f | %.1f | %.1f |", name.c_str(), b.jointMm,
                  b.rotationOnlyMm, b.fingersOnlyMm, b.rotationDeg);
    out << cell;
    for (double v : b.fingerMm) {
      std::snprintf(cell, sizeof cell, " %.1f |", v);
      out << cell;
    }
    out << "\n";
  }
  out << "\nMean |error| per finger DOF, degrees (base flex, abd, middle flex, distal flex):\n\n"
         "| sequence | thumb | index | middle | ring | little |\n|---|---|---|---|---|---|\n";
  for (const auto& [name, b] : rows) {
    out << "| " << name << " |";
    for (int f = 0; f < kFingerCount; ++f) {
      const auto i = static_cast<std::size_t>(4 * f);
      std::snprintf(cell, sizeof cell, " %.0f %.0f %.0f %.0f |", b.dofDeg[i], b.dofDeg[i + 1],
                    b.dofDeg[i + 2], b.dofDeg[i + 3]);
      out << cell;
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace chromocap::cli
