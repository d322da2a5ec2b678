// The harness of the chromocapd tests: chromocapd as systemd runs it (posix_spawn with a
// NOTIFY_SOCKET the test listens on, stdout and stderr to a log); a temporary folder per test
// and the file helpers come from tests/support/test_files.h.
#pragma once

#include "test_files.h"

#include <gtest/gtest.h>

#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>


extern char** environ;

namespace chromocap::firmware::daemon_test {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// The shared helpers (tests/support/test_files.h) under the names these tests use.
using chromocap::testing::env;
using chromocap::testing::garmentPath;
using chromocap::testing::readAll;
using chromocap::testing::TempDir;
using chromocap::testing::writeText;

// The service manager's end of the notification socket.
class NotifySocket {
 public:
  explicit NotifySocket(const std::string& path) : path_(path) {
    fd_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    std::strncpy(addr.sun_path, path.c_str(), sizeof addr.sun_path - 1);
    EXPECT_EQ(::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0) << std::strerror(errno);
  }
  ~NotifySocket() { ::close(fd_); }
  // The next datagram, or "" after timeoutMs.
  std::string next(int timeoutMs) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, timeoutMs) <= 0) return "";
    char buf[4096];
    const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
    return n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : "";
  }
  // Waits for a datagram containing `what`; every datagram seen is appended to `seen`.
  bool waitFor(const std::string& what, int timeoutMs, std::vector<std::string>* seen = nullptr) {
    const auto until = Clock::now() + std::chrono::milliseconds(timeoutMs);
    while (Clock::now() < until) {
      const int left = static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(until - Clock::now()).count());
      const std::string m = next(std::max(left, 1));
      if (seen && !m.empty()) seen->push_back(m);
      if (m.find(what) != std::string::npos) return true;
    }
    return false;
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
};

class Daemon {
 public:
  Daemon(const std::vector<std::string>& args, const std::string& notifySocket, const std::string& log,
         int watchdogUsec) {
    std::vector<std::string> envs;
    for (char** e = environ; *e; ++e) {
      const std::string kv = *e;
      if (kv.rfind("NOTIFY_SOCKET=", 0) != 0 && kv.rfind("WATCHDOG_", 0) != 0) envs.push_back(kv);
    }
    envs.push_back("NOTIFY_SOCKET=" + notifySocket);
    if (watchdogUsec > 0) envs.push_back("WATCHDOG_USEC=" + std::to_string(watchdogUsec));
    std::vector<std::string> argv = {CHROMOCAPD_PATH};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<char*> a, e;
    for (auto& s : argv) a.push_back(s.data());
    a.push_back(nullptr);
    for (auto& s : envs) e.push_back(s.data());
    e.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    EXPECT_EQ(posix_spawn(&pid_, a[0], &actions, nullptr, a.data(), e.data()), 0);
    posix_spawn_file_actions_destroy(&actions);
  }
  ~Daemon() {
    if (pid_ > 0 && !exited_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  bool alive() {
    if (exited_) return false;
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) {
      exited_ = true;
      status_ = status;
      return false;
    }
    return true;
  }
  void signal(int sig) { ::kill(pid_, sig); }
  // The exit status, or -1 if it did not exit within timeoutMs.
  int wait(int timeoutMs) {
    const auto until = Clock::now() + std::chrono::milliseconds(timeoutMs);
    while (alive() && Clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (!exited_) return -1;
    return WIFEXITED(status_) ? WEXITSTATUS(status_) : 128 + WTERMSIG(status_);
  }

 private:
  pid_t pid_ = -1;
  bool exited_ = false;
  int status_ = 0;
};

}  // namespace chromocap::firmware::daemon_test
