#include "chromocap/platform/capture/reconnecting_source.h"

#include <chrono>
#include <thread>

namespace chromocap::platform {

ReconnectingSource::ReconnectingSource(std::string name, Opener opener, int retryMs)
    : name_(std::move(name)), opener_(std::move(opener)), retryMs_(retryMs > 0 ? retryMs : 1) {
  tryOpen();
}

ReconnectingSource::ReconnectingSource(std::string name, Opener opener,
                                       std::unique_ptr<FrameSource> initial, int retryMs)
    : name_(std::move(name)), opener_(std::move(opener)), retryMs_(retryMs > 0 ? retryMs : 1),
      inner_(std::move(initial)), everOpened_(inner_ != nullptr) {}

std::string ReconnectingSource::name() const { return inner_ ? inner_->name() : name_; }

bool ReconnectingSource::tryOpen() {
  Result<std::unique_ptr<FrameSource>> opened = opener_();
  if (!opened) {
    error_ = name_ + ": waiting for the device: " + opened.message();
    return false;
  }
  inner_ = std::move(opened.value());
  if (everOpened_) ++reconnects_;
  everOpened_ = true;
  return true;
}

int ReconnectingSource::next(Frame& out, int timeoutMs) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::milliseconds(timeoutMs);
  while (!inner_) {
    if (tryOpen()) break;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    if (left.count() <= 0) return kErrNoDevice;
    std::this_thread::sleep_for(std::min(left, std::chrono::milliseconds(retryMs_)));
  }
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
  const int r = inner_->next(out, left.count() > 0 ? static_cast<int>(left.count()) : 0);
  if (r == kErrNoDevice) {
    // Close now: the driver cannot tear down (or come back) while we hold its buffers.
    error_ = inner_->lastError();
    inner_.reset();
    ++disconnects_;
    return kErrNoDevice;
  }
  if (r != 0) error_ = inner_->lastError();
  return r;
}

}  // namespace chromocap::platform
