#pragma once

#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

namespace inkshape::core {

inline constexpr unsigned kMaxRunThreads = 8;

/// Calls work(t, begin, end) for `threads` contiguous runs [begin, end) that cover [0, n), each on
/// a thread of its own (run 0 on the caller's), and waits for them. With independent items, the
/// result is the same whatever the thread count. `threads` 0: one per core; never more than
/// kMaxRunThreads, so a caller may keep one slot per run in an array of that size.
template <class Work>
void parallel_runs(std::size_t n, unsigned threads, const Work& work) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::max<std::size_t>(1, std::min<std::size_t>({threads, kMaxRunThreads, n})));
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back([&, t] { work(t, n * t / threads, n * (t + 1) / threads); });
  work(0u, std::size_t{0}, n / threads);
  for (std::thread& t : pool) t.join();
}

}  // namespace inkshape::core
