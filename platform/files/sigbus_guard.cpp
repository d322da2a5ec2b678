#include "sigbus_guard.h"

#include <sys/mman.h>

#include <atomic>
#include <csignal>
#include <cstdint>
#include <mutex>

namespace chromocap::platform::detail {

namespace {

// Read by the signal handler: lock-free atomics only. `size` is published before `used`.
struct Slot {
  std::atomic<std::uintptr_t> begin{0};
  std::atomic<std::size_t> size{0};
  std::atomic<bool> used{false};
  std::atomic<bool> faulted{false};
};
static_assert(std::atomic<std::uintptr_t>::is_always_lock_free && std::atomic<bool>::is_always_lock_free);

Slot slots[kMaxGuardedMappings];
struct sigaction previous {};
std::mutex registry;  // guards slot allocation (not taken by the handler)

void chain(int sig, siginfo_t* info, void* context) {
  if (previous.sa_flags & SA_SIGINFO) {
    if (previous.sa_sigaction) previous.sa_sigaction(sig, info, context);
    return;
  }
  if (previous.sa_handler != SIG_DFL && previous.sa_handler != SIG_IGN) {
    previous.sa_handler(sig);
    return;
  }
  // Default action: restore it and return, so the faulting access runs again and kills the
  // process with SIGBUS, exactly as without the guard (a core dump names the real access).
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  sigemptyset(&dfl.sa_mask);
  sigaction(SIGBUS, &dfl, nullptr);
}

void onSigbus(int sig, siginfo_t* info, void* context) {
  const auto addr = reinterpret_cast<std::uintptr_t>(info->si_addr);
  for (Slot& s : slots) {
    if (!s.used.load(std::memory_order_acquire)) continue;
    const std::uintptr_t begin = s.begin.load(std::memory_order_relaxed);
    const std::size_t size = s.size.load(std::memory_order_relaxed);
    if (addr < begin || addr - begin >= size) continue;
    // mmap is a plain system call on Linux (not on POSIX's async-signal-safe list, but it
    // takes no user-space lock). Same range, so the owner's later munmap still matches.
    void* p = mmap(reinterpret_cast<void*>(begin), size, PROT_READ, MAP_PRIVATE | MAP_ANONYMOUS | MAP_FIXED, -1, 0);
    if (p != MAP_FAILED) {
      s.faulted.store(true, std::memory_order_release);
      return;
    }
    break;
  }
  chain(sig, info, context);
}

void installHandler() {
  struct sigaction sa {};
  sa.sa_sigaction = onSigbus;
  sa.sa_flags = SA_SIGINFO | SA_ONSTACK;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGBUS, &sa, &previous);
}

}  // namespace

int guardMapping(const void* begin, std::size_t size) {
  static std::once_flag once;
  std::call_once(once, installHandler);
  const std::lock_guard lock(registry);
  for (int k = 0; k < kMaxGuardedMappings; ++k) {
    Slot& s = slots[k];
    if (s.used.load(std::memory_order_relaxed)) continue;
    s.begin.store(reinterpret_cast<std::uintptr_t>(begin), std::memory_order_relaxed);
    s.size.store(size, std::memory_order_relaxed);
    s.faulted.store(false, std::memory_order_relaxed);
    s.used.store(true, std::memory_order_release);
    return k;
  }
  return -1;
}

void unguardMapping(int slot) {
  if (slot < 0 || slot >= kMaxGuardedMappings) return;
  const std::lock_guard lock(registry);
  slots[slot].used.store(false, std::memory_order_release);
}

bool mappingFaulted(int slot) {
  return slot >= 0 && slot < kMaxGuardedMappings && slots[slot].faulted.load(std::memory_order_acquire);
}

}  // namespace chromocap::platform::detail
