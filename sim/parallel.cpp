#include "sim/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

namespace glab {

void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& work) {
  std::atomic<std::size_t> next{0};
  std::mutex failed_mutex;
  std::exception_ptr failed;
  auto worker = [&] {
    try {
      for (std::size_t i = next++; i < n; i = next++) work(i);
    } catch (...) {
      next = n;  // the others stop at their next index
      const std::lock_guard<std::mutex> lock(failed_mutex);
      if (!failed) failed = std::current_exception();
    }
  };
  const std::size_t count = std::min(static_cast<std::size_t>(std::max(1, threads)), std::max<std::size_t>(n, 1));
  std::vector<std::thread> pool;
  std::string not_started;
  for (std::size_t t = 1; t < count && not_started.empty(); ++t) {
    try {
      pool.emplace_back(worker);
    } catch (const std::system_error& e) {
      not_started = "cannot start worker thread " + std::to_string(t + 1) + " of " + std::to_string(count) + " (" +
                    e.what() + "); rule: at most as many threads as the system allows (--threads)";
      next = n;
    }
  }
  worker();
  for (auto& t : pool) t.join();
  if (!not_started.empty()) throw std::runtime_error(not_started);
  if (failed) std::rethrow_exception(failed);
}

int resolve_threads(int requested) {
  return requested > 0 ? requested : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace glab
