#include "metrics.h"

#include <algorithm>
#include <cstdint>

namespace chromocap::eval {

float rootRelativeJointError(const Joints3& estimate, const Joints3& truth) {
  float sum = 0.0f;
  for (int j = 0; j < kJointCount; ++j)
    sum += ((estimate[j] - estimate[0]) - (truth[j] - truth[0])).norm();
  return sum / kJointCount;
}

float keypointError(const Joints2& estimate, const Joints2& truth) {
  float sum = 0.0f;
  for (int j = 0; j < kJointCount; ++j) sum += (estimate[j] - truth[j]).norm();
  return sum / kJointCount;
}

bool boxHoldsHand(const GloveBox& box, const Joints2& truth) {
  const float m = 0.25f * box.width;
  bool all = true;
  for (const Vec2f& j : truth)
    all = all && j.x() >= box.x - m && j.x() <= box.x + box.width + m && j.y() >= box.y - m &&
          j.y() <= box.y + box.height + m;
  return all;
}

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

std::uint64_t medianTime(const std::vector<FrameRecord>& frames, std::uint64_t StageTimes::*stage) {
  std::vector<double> v;
  for (const auto& f : frames)
    if (f.found) v.push_back(static_cast<double>(f.times.*stage));
  return static_cast<std::uint64_t>(median(v));
}

// §6.2 jitter: deviation of each frame's joints from their 5-frame local average, averaged over
// joints and over the frames whose whole window was tracked.
double jitter(const std::vector<FrameRecord>& frames, bool truth) {
  double sum = 0.0;
  int count = 0;
  for (std::size_t t = 2; t + 2 < frames.size(); ++t) {
    bool complete = true;
    for (std::size_t s = t - 2; s <= t + 2; ++s) complete = complete && frames[s].found;
    if (!complete) continue;
    double frameSum = 0.0;
    for (int j = 0; j < kJointCount; ++j) {
      Vec3f mean = Vec3f::Zero();
      for (std::size_t s = t - 2; s <= t + 2; ++s)
        mean += truth ? frames[s].truth3[j] : frames[s].estimate3[j];
      mean /= 5.0f;
      frameSum += ((truth ? frames[t].truth3[j] : frames[t].estimate3[j]) - mean).norm();
    }
    sum += frameSum / kJointCount;
    ++count;
  }
  return count ? sum / count : 0.0;
}

}  // namespace

SequenceMetrics summarise(const std::string& name, const std::vector<FrameRecord>& frames,
                          const Joints3& meanPoseJoints) {
  SequenceMetrics m;
  m.name = name;
  m.frames = static_cast<int>(frames.size());
  std::vector<double> errors;
  double keypoints = 0.0, baseline = 0.0;
  for (const auto& f : frames) {
    baseline += rootRelativeJointError(meanPoseJoints, f.truth3);
    m.contactFrames += f.distractorContact ? 1 : 0;
    if (!f.found) continue;
    ++m.found;
    errors.push_back(rootRelativeJointError(f.estimate3, f.truth3));
    keypoints += keypointError(f.estimate2, f.truth2);
    m.boxOnHand += boxHoldsHand(f.box, f.truth2) ? 1.0 : 0.0;
  }
  if (m.found > 0) m.boxOnHand /= m.found;
  if (!errors.empty()) {
    double total = 0.0;
    for (double e : errors) total += e;
    m.jointErrorMm = total / static_cast<double>(errors.size());
    m.jointErrorMedianMm = median(errors);
    m.keypointErrorPx = keypoints / static_cast<double>(errors.size());
  }
  m.meanPoseErrorMm = frames.empty() ? 0.0 : baseline / static_cast<double>(frames.size());
  m.jitterMm = jitter(frames, false);
  m.truthJitterMm = jitter(frames, true);
  for (const StageTimeField& f : kStageTimeFields) m.medianTimes.*f.field = medianTime(frames, f.field);
  return m;
}

}  // namespace chromocap::eval
