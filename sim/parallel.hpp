// Work spread over a pool of threads. Each index is worked once, on whichever thread takes it next; work writes its
// result by index, so the results do not depend on the thread count.
#pragma once

#include <cstddef>
#include <functional>

namespace glab {

// work(i) for every i in [0, n) on at most `threads` threads, the caller's among them. When a thread cannot be
// started (the system's limit), the threads started finish and std::runtime_error says so, with the count; when
// work throws, the other threads stop taking indices and the first exception is rethrown on the caller's thread.
void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& work);

// A thread count from the user: `requested`, or one per core for 0.
int resolve_threads(int requested);

}  // namespace glab
