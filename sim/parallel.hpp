// Work spread over a pool of threads. Each index is worked once, on whichever thread takes it next; work writes its
// result by index, so the results do not depend on the thread count.
#pragma once

#include <cstddef>
#include <functional>

namespace glab {

// work(i) for every i in [0, n) on at most `threads` threads, the caller's among them. work must not throw.
void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& work);

// A thread count from the user: `requested`, or one per core for 0.
int resolve_threads(int requested);

}  // namespace glab
