#pragma once
// Running one work loop on several threads (the simulator's and the GP's evaluation pools).
#include <exception>
#include <system_error>
#include <thread>
#include <vector>

namespace swarmbt::bt {

/// Runs `work` on `threads` threads at once (the calling thread is one of them) and returns
/// when all have returned. `work` must take its tasks from a shared queue, so that the result
/// does not depend on how many threads ran it: when the system cannot create a thread (a
/// memory or process limit), the threads already started and the calling thread do all the
/// work, and nothing aborts. Returns the number of threads that ran.
template <typename Work>
unsigned runInParallel(unsigned threads, Work&& work) {
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) {
    try {
      pool.emplace_back(work);
    } catch (const std::system_error&) {
      break;  // no more threads: the ones there are share the queue
    }
  }
  work();
  for (std::thread& t : pool) t.join();
  return static_cast<unsigned>(pool.size()) + 1;
}

}  // namespace swarmbt::bt
