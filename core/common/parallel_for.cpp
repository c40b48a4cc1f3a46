#include "core/common/parallel_for.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace spheremorph::core {

int parallelThreads(int cap) {
  const int hw = static_cast<int>(std::thread::hardware_concurrency());
  return std::clamp(hw, 1, std::max(cap, 1));
}

void parallelFor(int count, int threads, const std::function<void(int index, int worker)>& body) {
  std::atomic<int> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex errorMutex;
  auto run = [&](int worker) {
    for (int i = next++; i < count && !failed.load(); i = next++) {
      try {
        body(i, worker);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(errorMutex);
        if (!error) error = std::current_exception();
        failed.store(true);
      }
    }
  };
  std::vector<std::thread> pool;
  const int n = std::clamp(threads, 1, std::max(count, 1));
  pool.reserve(static_cast<std::size_t>(n - 1));
  for (int w = 1; w < n; ++w) {
    try {
      pool.emplace_back(run, w);
    } catch (const std::system_error&) {
      break;  // no more threads to be had: the ones running (the caller at least) do the rest
    }
  }
  run(0);
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

} // namespace spheremorph::core
