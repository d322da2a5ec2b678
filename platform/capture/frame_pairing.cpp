#include "chromocap/platform/capture/frame_pairing.h"

namespace chromocap::platform {

TimestampPairer::Decision TimestampPairer::decide(std::uint64_t tA, std::uint64_t tB) const {
  const std::uint64_t gap = tA > tB ? tA - tB : tB - tA;
  if (gap <= maxOffsetNs_) return Decision::Pair;
  return tA < tB ? Decision::DropA : Decision::DropB;
}

PairingSource::PairingSource(std::unique_ptr<FrameSource> a, std::unique_ptr<FrameSource> b,
                             std::uint64_t maxOffsetNs)
    : sources_{std::move(a), std::move(b)}, pairer_(maxOffsetNs) {}

int PairingSource::fill(int which, int timeoutMs) {
  if (have_[which]) return 0;
  const int r = sources_[which]->next(pending_[which], timeoutMs);
  if (r != 0) {
    error_ = sources_[which]->name() + ": " + sources_[which]->lastError();
    return r;
  }
  have_[which] = true;
  return 0;
}

// Each camera's view stays valid until that camera's next(), so holding one pending frame a
// camera needs no copy. The loop ends because every turn either pairs or consumes a frame.
int PairingSource::nextPair(FramePair& out, int timeoutMs) {
  for (;;) {
    if (int r = fill(0, timeoutMs); r != 0) return r;
    if (int r = fill(1, timeoutMs); r != 0) return r;
    switch (pairer_.decide(pending_[0].timestampNs, pending_[1].timestampNs)) {
      case TimestampPairer::Decision::Pair:
        out.a = pending_[0];
        out.b = pending_[1];
        out.offsetNs = static_cast<std::int64_t>(out.b.timestampNs) - static_cast<std::int64_t>(out.a.timestampNs);
        lastOffsetNs_ = out.offsetNs;
        have_[0] = have_[1] = false;
        ++pairs_;
        return 0;
      case TimestampPairer::Decision::DropA:
        have_[0] = false;
        ++droppedA_;
        break;
      case TimestampPairer::Decision::DropB:
        have_[1] = false;
        ++droppedB_;
        break;
    }
  }
}

}  // namespace chromocap::platform
