#include "frame_exchange.h"

#include <chrono>
#include <cstring>
#include <utility>

namespace chromocap::firmware {

namespace {

void copyInto(CapturedFrame& slot, const Frame& frame, std::uint64_t captureNs) {
  const RgbImageView& src = frame.image;
  if (slot.image.width() != src.width || slot.image.height() != src.height)
    slot.image = RgbImage(src.width, src.height);  // first frame, or the camera changed size
  const std::size_t rowBytes = static_cast<std::size_t>(src.width) * 3;
  for (int y = 0; y < src.height; ++y)
    std::memcpy(slot.image.data() + static_cast<std::size_t>(y) * rowBytes, src.row(y), rowBytes);
  slot.sequence = frame.sequence;
  slot.timestampNs = frame.timestampNs;
  slot.captureNs = captureNs;
}

}  // namespace

bool LatestFrameExchange::publish(const Frame& frame, std::uint64_t captureNs) {
  // The back slot belongs to this thread alone: the copy happens outside the lock.
  int back;
  {
    std::lock_guard lock(mutex_);
    back = back_;
  }
  copyInto(slots_[static_cast<std::size_t>(back)], frame, captureNs);
  bool replaced;
  {
    std::lock_guard lock(mutex_);
    std::swap(back_, middle_);
    replaced = fresh_;
    fresh_ = true;
    ++published_;
    dropped_ += replaced;
  }
  ready_.notify_one();
  return replaced;
}

const CapturedFrame* LatestFrameExchange::take(int timeoutMs) {
  std::unique_lock lock(mutex_);
  // A frame published before close() is still handed out: the last frame of a file is tracked.
  if (!ready_.wait_for(lock, std::chrono::milliseconds(timeoutMs), [&] { return fresh_ || closed_; }) ||
      !fresh_)
    return nullptr;
  std::swap(front_, middle_);
  fresh_ = false;
  return &slots_[static_cast<std::size_t>(front_)];
}

void LatestFrameExchange::close() {
  {
    std::lock_guard lock(mutex_);
    closed_ = true;
  }
  ready_.notify_all();
}

void LatestFrameExchange::reopen() {
  std::lock_guard lock(mutex_);
  closed_ = false;
  fresh_ = false;  // a frame left from before the pause is stale
}

std::uint64_t LatestFrameExchange::published() const {
  std::lock_guard lock(mutex_);
  return published_;
}

std::uint64_t LatestFrameExchange::dropped() const {
  std::lock_guard lock(mutex_);
  return dropped_;
}

}  // namespace chromocap::firmware
