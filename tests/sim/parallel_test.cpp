// The thread pool (sim/parallel.hpp): every index worked exactly once, for any thread count.
#include "sim/parallel.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

namespace glab {
namespace {

TEST(Parallel, EveryIndexIsWorkedOnceForAnyThreadCount) {
  for (int threads : {1, 2, 3, 8, 100}) {
    for (std::size_t n : {0u, 1u, 7u, 1000u}) {
      std::vector<std::atomic<int>> seen(n);
      parallel_for(n, threads, [&](std::size_t i) { ++seen[i]; });
      for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(seen[i].load(), 1) << threads << " threads, " << n << " items";
    }
  }
}

TEST(Parallel, UsesAtMostTheThreadsAskedForTheCallersAmongThem) {
  std::mutex m;
  std::set<std::thread::id> ids;
  parallel_for(200, 3, [&](std::size_t) {
    const std::lock_guard<std::mutex> lock(m);
    ids.insert(std::this_thread::get_id());
  });
  EXPECT_LE(ids.size(), 3u);
  std::set<std::thread::id> one;
  parallel_for(50, 1, [&](std::size_t) { one.insert(std::this_thread::get_id()); });
  EXPECT_EQ(one, std::set<std::thread::id>{std::this_thread::get_id()});
}

TEST(Parallel, ZeroThreadsMeansOnePerCore) {
  EXPECT_EQ(resolve_threads(5), 5);
  EXPECT_EQ(resolve_threads(0), static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
}

}  // namespace
}  // namespace glab
