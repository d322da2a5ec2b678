#include "service_notifier.h"

#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstddef>
#include <cstdlib>
#include <cstring>

namespace chromocap::firmware {

ServiceNotifier ServiceNotifier::fromEnvironment() {
  const char* socket = std::getenv("NOTIFY_SOCKET");
  if (!socket || !*socket) return {};
  std::uint64_t usec = 0;
  if (const char* wd = std::getenv("WATCHDOG_USEC"); wd && *wd) {
    const char* pid = std::getenv("WATCHDOG_PID");
    // WATCHDOG_PID names the process the watchdog is meant for (not a child we started).
    if (!pid || !*pid || std::strtoll(pid, nullptr, 10) == static_cast<long long>(::getpid()))
      usec = std::strtoull(wd, nullptr, 10);
  }
  return ServiceNotifier(socket, usec);
}

int ServiceNotifier::notify(std::string_view state) const {
  if (socket_.empty()) return 0;
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  if (socket_.size() >= sizeof addr.sun_path) return -ENAMETOOLONG;
  std::memcpy(addr.sun_path, socket_.data(), socket_.size());
  socklen_t length = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + socket_.size());
  if (addr.sun_path[0] == '@') addr.sun_path[0] = '\0';  // abstract namespace
  else ++length;                                          // with the terminating NUL
  const int fd = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return -errno;
  const ssize_t sent = ::sendto(fd, state.data(), state.size(), MSG_NOSIGNAL,
                                reinterpret_cast<const sockaddr*>(&addr), length);
  const int rc = sent < 0 ? -errno : 0;
  ::close(fd);
  return rc;
}

}  // namespace chromocap::firmware
