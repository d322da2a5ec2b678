// A small work-sharing loop for the chapter-4 measurements: items handed out in index order to
// `threads` workers (the calling thread is worker 0 and the only one that reports progress).
// Results must go to per-item or per-worker slots, so the outcome does not depend on which
// worker took which item.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace chromocap::eval::ch4 {

inline int resolveThreads(int threads) {
  return threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

// work(worker, item) for every item < n; report(done) now and then on the calling thread.
template <typename Work, typename Report>
void parallelFor(std::size_t n, int threads, Work&& work, Report&& report) {
  std::atomic<std::size_t> next{0}, done{0};
  auto loop = [&](int worker) {
    for (std::size_t i = next++; i < n; i = next++) {
      work(worker, i);
      const std::size_t d = ++done;
      if (worker == 0) report(d);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(loop, t);
  loop(0);
  for (std::thread& t : pool) t.join();
  report(n);
}

}  // namespace chromocap::eval::ch4
