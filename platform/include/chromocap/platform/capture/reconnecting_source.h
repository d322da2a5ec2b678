// Keeps a camera alive across unplugs: when the inner source reports kErrNoDevice it is
// closed (releasing the driver's buffers), the caller is told once, and later calls try to
// reopen it through the factory until the device is back — the program never restarts.
#pragma once

#include "chromocap/io.h"
#include "chromocap/status.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

namespace chromocap::platform {

class ReconnectingSource final : public FrameSource {
 public:
  using Opener = std::function<Result<std::unique_ptr<FrameSource>>()>;

  // `name` is used in messages while no device is open. `retryMs` is the pause between
  // reopen attempts inside one next() call. The first open happens in the constructor; if it
  // fails the source starts disconnected and keeps trying.
  ReconnectingSource(std::string name, Opener opener, int retryMs = 100);
  // Starts from an already-open source (so the caller can report a failed first open).
  ReconnectingSource(std::string name, Opener opener, std::unique_ptr<FrameSource> initial,
                     int retryMs = 100);

  // 0 with a frame; kErrAgain when the device is there but had nothing ready; kErrNoDevice
  // while it is absent (the call waited up to timeoutMs, retrying the open).
  int next(Frame& out, int timeoutMs) override;
  std::string name() const override;
  std::string lastError() const override { return error_; }

  bool connected() const { return inner_ != nullptr; }
  std::uint64_t disconnects() const { return disconnects_; }
  std::uint64_t reconnects() const { return reconnects_; }
  FrameSource* inner() { return inner_.get(); }

 private:
  bool tryOpen();

  std::string name_;
  Opener opener_;
  int retryMs_;
  std::unique_ptr<FrameSource> inner_;
  std::uint64_t disconnects_ = 0;
  std::uint64_t reconnects_ = 0;
  bool everOpened_ = false;
  std::string error_;
};

}  // namespace chromocap::platform
