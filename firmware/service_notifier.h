// systemd's service protocol (sd_notify(3)) for Type=notify with WatchdogSec (issue 10
// point 2): "READY=1", "RELOADING=1", "STOPPING=1", "STATUS=...", "WATCHDOG=1" as datagrams
// on the AF_UNIX socket named by $NOTIFY_SOCKET ('@' for the abstract namespace).
//
// Written here rather than linking libsystemd: the protocol is one sendto() of text, and
// leaving libsystemd out keeps the cross builds (arm64, armhf) free of another foreign -dev
// package and the appliance free of a library it would use four lines of.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace chromocap::firmware {

class ServiceNotifier {
 public:
  // From $NOTIFY_SOCKET and $WATCHDOG_USEC (honouring $WATCHDOG_PID); disabled when unset.
  static ServiceNotifier fromEnvironment();
  ServiceNotifier() = default;
  ServiceNotifier(std::string socketPath, std::uint64_t watchdogUsec)
      : socket_(std::move(socketPath)), watchdogUsec_(watchdogUsec) {}

  bool enabled() const { return !socket_.empty(); }
  // 0 when the manager wants no watchdog pings.
  std::uint64_t watchdogUsec() const { return watchdogUsec_; }
  // Sends `state` (newline-separated assignments); 0, or a negative errno. A no-op when
  // disabled.
  int notify(std::string_view state) const;

 private:
  std::string socket_;
  std::uint64_t watchdogUsec_ = 0;
};

}  // namespace chromocap::firmware
