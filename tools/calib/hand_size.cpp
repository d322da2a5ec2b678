#include "hand_size.h"

#include "flat_hand_ik.h"

#include "chromocap/pose_math.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <string>

namespace chromocap::calib {
namespace {

double median(std::vector<double> v) {
  const std::size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.end());
  const double upper = v[mid];
  if (v.size() % 2 == 1) return upper;
  return 0.5 * (upper + *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid)));
}

Result<HandSizeTrial> trySize(float lengthMm, std::span<const RgbImage> frames, const DeskPlane& desk,
                              const HandSizeTracking& t) {
  const HandModel model = HandModel::create(lengthMm);
  Result<std::unique_ptr<Tracker>> tracker =
      Tracker::create(t.config, *t.database, model, *t.colours, *t.garment, t.camera);
  if (!tracker) return tracker.status();
  if (t.whiteBalance) (*tracker)->setWhiteBalance(*t.whiteBalance);
  std::vector<double> heights, trackerHeights;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const Frame frame{frames[i].view(), static_cast<std::uint64_t>(i), 0};
    const TrackedPose pose = (*tracker)->track(frame);
    if (!pose.found) continue;
    const std::optional<HandPose> flat = solveFlatOnDesk(model, t.camera, t.config.ikCovariances.constraint,
                                                         (*tracker)->diagnostics().constraints, pose.pose, desk);
    if (!flat) continue;
    Joints3 joints;
    model.forwardKinematics(*flat, joints);
    heights.push_back(palmHeightMm(joints, desk));
    trackerHeights.push_back(palmHeightMm(pose.joints3, desk));
  }
  HandSizeTrial trial;
  trial.lengthMm = lengthMm;
  trial.framesFound = static_cast<int>(heights.size());
  trial.usable = !heights.empty() && 2 * heights.size() >= frames.size();
  if (heights.empty()) return trial;
  trial.trackerHeightMm = median(trackerHeights);
  trial.palmHeightMm = median(heights);
  for (double& h : heights) h = std::abs(h - trial.palmHeightMm);
  trial.spreadMm = median(heights);
  return trial;
}

}  // namespace

Status HandSizeSearch::validate() const {
  if (!(minLengthMm >= 100.0f && maxLengthMm <= 400.0f && minLengthMm < maxLengthMm))
    return Status::error("hand size search: lengths must satisfy 100 <= min < max <= 400 mm (got " +
                         std::to_string(minLengthMm) + ".." + std::to_string(maxLengthMm) + ")");
  if (sizes < 2 || sizes > 100) return Status::error("hand size search: sizes must be 2..100 (got " + std::to_string(sizes) + ")");
  if (!std::isfinite(targetHeightMm)) return Status::error("hand size search: target height must be finite");
  return Status::ok();
}

std::vector<float> handSizeCandidates(const HandSizeSearch& search) {
  std::vector<float> out;
  const float step = (search.maxLengthMm - search.minLengthMm) / static_cast<float>(search.sizes - 1);
  for (int i = 0; i < search.sizes; ++i) out.push_back(search.minLengthMm + step * static_cast<float>(i));
  return out;
}

double palmHeightMm(const Joints3& joints, const DeskPlane& desk) {
  constexpr int kPalmJoints[] = {0, 5, 9, 13, 17};  // wrist, index..little MCP (types.h order)
  double sum = 0;
  for (int j : kPalmJoints) sum += desk.height(joints[static_cast<std::size_t>(j)].cast<double>());
  return sum / static_cast<double>(std::size(kPalmJoints));
}

HandPose flatHandOnDesk(const HandModel& model, const DeskPlane& desk, const Vec2d& deskPointMm, double heightMm) {
  HandPose q = HandPose::Zero();
  setPoseRotation(q, Eigen::Quaternionf(desk.rotation.cast<float>()));
  Vec3d wrist = desk.rotation * Vec3d(deskPointMm.x(), deskPointMm.y(), 0) + desk.translation;
  for (int pass = 0; pass < 2; ++pass) {  // the palm joints are rigid with the wrist: one correction is exact
    q.head<3>() = wrist.cast<float>();
    Joints3 joints;
    model.forwardKinematics(q, joints);
    wrist += desk.normal() * (heightMm - palmHeightMm(joints, desk));
  }
  q.head<3>() = wrist.cast<float>();
  return q;
}

Result<HandSizeEstimate> estimateHandSize(std::span<const RgbImage> frames, const std::string& sourceName,
                                          const DeskPlane& desk, const HandSizeTracking& tracking,
                                          const HandSizeSearch& search) {
  if (Status s = search.validate(); !s) return s;
  if (frames.empty()) return Status::error(sourceName + ": no frames of the flat hand");
  HandSizeEstimate out;
  const HandSizeTrial* best = nullptr;
  for (float length : handSizeCandidates(search)) {
    Result<HandSizeTrial> trial = trySize(length, frames, desk, tracking);
    if (!trial) return trial.status();
    out.trials.push_back(*trial);
  }
  for (const HandSizeTrial& t : out.trials) {
    if (t.usable && (!best || std::abs(t.palmHeightMm - search.targetHeightMm) <
                                  std::abs(best->palmHeightMm - search.targetHeightMm)))
      best = &t;
  }
  if (!best)
    return Status::error(sourceName + ": the glove was tracked in fewer than half of the " +
                         std::to_string(frames.size()) + " frames at every hand size (is the hand in view?)");
  out.lengthMm = best->lengthMm;
  return out;
}

}  // namespace chromocap::calib
