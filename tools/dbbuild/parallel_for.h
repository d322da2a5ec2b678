// The database builder's one way of spreading work over threads (host-side only).
#pragma once

#include "natural_poses.h"  // Progress

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <thread>
#include <vector>

namespace chromocap::dbbuild {

// 0: one thread per core.
inline int resolveThreads(int requested) {
  return requested > 0 ? requested : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

// Runs body(worker, i) for every i < n on `threads` workers (worker in [0, threads)); the
// calling thread reports progress.
template <class Body>
void parallelFor(std::size_t n, int threads, const char* stage, const Progress& progress, Body body) {
  std::atomic<std::size_t> next{0}, finished{0};
  auto worker = [&](int w) {
    for (std::size_t i = next++; i < n; i = next++) {
      body(w, i);
      ++finished;
    }
  };
  // With progress and several threads, the calling thread only reports; otherwise it works.
  const bool callerWorks = !progress || threads == 1;
  std::vector<std::thread> pool;
  for (int t = callerWorks ? 1 : 0; t < threads; ++t) pool.emplace_back(worker, t);
  if (callerWorks) worker(0);
  while (!callerWorks && finished.load() < n) {
    progress(stage, finished.load(), n);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  for (auto& t : pool) t.join();
  if (progress) progress(stage, n, n);
}

}  // namespace chromocap::dbbuild
