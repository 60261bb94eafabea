// bt::runInParallel: every task done once, whatever the thread count, and no abort when the
// system cannot create the threads asked for (issue 29, item 5).
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <vector>

#include "bt/parallel.h"

namespace swarmbt::bt {
namespace {

// The tasks 0..n-1 from a shared counter; returns how often each was done.
std::vector<int> runTasks(unsigned threads, int n, unsigned* ran = nullptr) {
  std::vector<std::atomic<int>> done(static_cast<std::size_t>(n));
  std::atomic<int> next{0};
  const unsigned r = runInParallel(threads, [&] {
    for (int i = next++; i < n; i = next++) ++done[static_cast<std::size_t>(i)];
  });
  if (ran) *ran = r;
  std::vector<int> counts;
  for (auto& d : done) counts.push_back(d.load());
  return counts;
}

TEST(Parallel, EveryTaskIsDoneOnceOnAnyNumberOfThreads) {
  for (unsigned threads : {0u, 1u, 2u, 7u}) {
    unsigned ran = 0;
    EXPECT_EQ(runTasks(threads, 500, &ran), std::vector<int>(500, 1)) << threads << " threads";
    EXPECT_EQ(ran, threads == 0 ? 1u : threads);
  }
}

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define SWARMBT_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define SWARMBT_SANITIZED 1
#endif
#endif

TEST(Parallel, ThreadsTheSystemCannotCreateAreDoneWithout) {
#ifdef SWARMBT_SANITIZED
  GTEST_SKIP() << "a sanitizer's shadow memory does not run under an address-space limit";
#else
  // In a child: an address space of 24 MB more than it uses now leaves room for two or three
  // thread stacks of 8 MB; ask for 256 threads.
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    long pages = 0;
    if (FILE* f = std::fopen("/proc/self/statm", "r")) {
      if (std::fscanf(f, "%ld", &pages) != 1) pages = 0;
      std::fclose(f);
    }
    const rlim_t limit = static_cast<rlim_t>(pages) * static_cast<rlim_t>(sysconf(_SC_PAGESIZE)) + (24u << 20);
    const rlimit rl{limit, limit};
    if (pages == 0 || setrlimit(RLIMIT_AS, &rl) != 0) _exit(3);
    unsigned ran = 0;
    const bool allOnce = runTasks(256, 2000, &ran) == std::vector<int>(2000, 1);
    _exit(!allOnce ? 1 : ran >= 256 ? 2 : 0);
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "the child was killed by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  EXPECT_EQ(WEXITSTATUS(status), 0) << "1: a task was not done exactly once; 2: all 256 threads were created; 3: no limit set";
#endif
}

}  // namespace
}  // namespace swarmbt::bt
