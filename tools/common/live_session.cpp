#include "live_session.h"

#include "assets.h"

#include <vector>

namespace chromocap::eval {

const char* toString(LiveMode mode) {
  switch (mode) {
    case LiveMode::kOneHand: return "one hand";
    case LiveMode::kTwoHands: return "two hands";
    case LiveMode::kStereoHand: return "one hand, two cameras";
    case LiveMode::kBody: return "body, two cameras";
  }
  return "?";
}

Result<LiveMode> chooseLiveMode(const LiveOptions& o) {
  const LiveKeys& k = o.keys;
  const std::string garmentPath = o.session.garment.empty() ? defaultGarmentPath() : o.session.garment;
  Result<Garment> garment = loadGarment(garmentPath);
  if (!garment) return Status::error(k.garment + ": " + garment.message());
  if (!o.garment2.empty() && o.database2.empty())
    return Status::error(k.garment2 + ": " + o.garment2 + " is the second glove's garment, but there is no second glove's "
                         "database (" + k.database2 + ")");
  if (garment->kind == GarmentKind::kBody) {
    if (!o.database2.empty())
      return Status::error(k.database2 + ": a second database is for a second glove, but " + garmentPath +
                           " is a body garment (kind body)");
    if (!o.secondSource)
      return Status::error(k.garment + ": " + garmentPath + " is a body garment (kind body); the body is tracked "
                           "with two cameras (§6.1.2): give the second one with " + k.source2);
    return LiveMode::kBody;
  }
  if (!o.database2.empty()) {
    if (o.secondSource)
      return Status::error(k.source2 + ": two gloves are tracked in one camera and two cameras track one glove; "
                           "give " + k.database2 + " or " + k.source2 + ", not both");
    return LiveMode::kTwoHands;
  }
  return o.secondSource ? LiveMode::kStereoHand : LiveMode::kOneHand;
}

Result<std::unique_ptr<LiveSession>> openLiveSession(const LiveOptions& options) {
  Result<LiveMode> mode = chooseLiveMode(options);
  if (!mode) return mode.status();
  switch (*mode) {
    case LiveMode::kOneHand: return openOneHand(options);
    case LiveMode::kTwoHands: return openTwoHands(options);
    case LiveMode::kStereoHand: return openStereoHand(options);
    case LiveMode::kBody: return openBody(options);
  }
  return Status::error("unknown live mode");
}

}  // namespace chromocap::eval
