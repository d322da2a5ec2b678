#include "live_outputs.h"

#include "chromocap/platform/output/pose_sink_factory.h"

namespace chromocap::eval {

platform::TrackedBody trackedBody(const LivePoses& p) {
  platform::TrackedBody b;
  b.frame = p.frame;
  b.timestampNs = p.timestampNs;
  b.found = p.isBody && p.body.found;
  if (!b.found) return b;  // neutral
  b.pose = p.body.pose;
  b.joints3 = p.body.joints3;
  for (int v = 0; v < platform::kBodyOutputViews; ++v)
    b.joints2[static_cast<std::size_t>(v)] = p.body.views[static_cast<std::size_t>(v)].joints2;
  return b;
}

Result<std::unique_ptr<LiveSink>> LiveSink::open(LiveMode mode, std::string_view uri) {
  std::unique_ptr<LiveSink> sink(new LiveSink());
  if (mode == LiveMode::kBody) {
    Result<std::unique_ptr<platform::BodySink>> b = platform::openBodySink(uri);
    if (!b) return b.status();
    sink->body_ = std::move(b.value());
    return sink;
  }
  Result<std::unique_ptr<PoseSink>> s = platform::openPoseSink(uri);
  if (!s) return s.status();
  sink->pose_ = std::move(s.value());
  sink->setMode(mode);
  return sink;
}

int LiveSink::publish(const LivePoses& poses) {
  if (body_) return body_->publishBody(trackedBody(poses));
  int first = 0;
  for (int h = 0; h < poses.hands; ++h) {
    const int rc = pose_->publish(poses.hand[static_cast<std::size_t>(h)]);
    if (rc < 0 && first == 0) first = rc;
  }
  return first;
}

int LiveSink::publishNeutral() {
  if (body_) return body_->publishBody(platform::TrackedBody{});
  int first = 0;
  for (int h = 0; h < hands_; ++h) {
    TrackedPose neutral;
    neutral.hand = h == 0 ? HandSide::kLeft : HandSide::kRight;
    const int rc = pose_->publish(neutral);
    if (rc < 0 && first == 0) first = rc;
  }
  return first;
}

std::string LiveSink::name() const { return body_ ? body_->name() : pose_->name(); }
std::string LiveSink::lastError() const { return body_ ? body_->lastError() : pose_->lastError(); }

}  // namespace chromocap::eval
