// SPDX-License-Identifier: BSD-3-Clause
// What Core's threaded loops do when a worker thread runs out of memory: the failure
// must reach the caller as an exception (a filter turns it into one error message)
// instead of ending the process, and the next call must work as before.
//
// And when a thread cannot start: the work must still be done, on fewer threads.
//
// A binary of its own, because it replaces the global operator new (while armed, every
// allocation on a thread other than the test's own throws std::bad_alloc) and
// pthread_create (while armed, it refuses to start threads past a budget, as under a
// process limit). Aligned and nothrow new are left to the library, which Core's loops
// do not use.
#include "common/Parallel.h"
#include "graph/ShortestPaths.h"
#include "graph/SurfelGraph.h"
#include "surfaces/AnalyticSurfaces.h"

#include <gtest/gtest.h>

#include <dlfcn.h>
#include <pthread.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <new>
#include <thread>
#include <vector>

namespace
{
std::atomic<bool> armed{ false };
std::thread::id testThread;

// Arms the failure for its lifetime.
struct WorkerAllocationsFail
{
  WorkerAllocationsFail()
  {
    testThread = std::this_thread::get_id();
    armed = true;
  }
  ~WorkerAllocationsFail() { armed = false; }
};

std::atomic<bool> threadsLimited{ false };
std::atomic<int> threadStartsLeft{ 0 };

// Limits the threads that start for its lifetime.
struct ThreadStartsLimited
{
  explicit ThreadStartsLimited(int starts)
  {
    threadStartsLeft = starts;
    threadsLimited = true;
  }
  ~ThreadStartsLimited() { threadsLimited = false; }
};
} // namespace

extern "C" int pthread_create(pthread_t* thread, const pthread_attr_t* attributes, void* (*start)(void*), void* argument)
{
  if (threadsLimited && threadStartsLeft.fetch_sub(1) <= 0)
  {
    return EAGAIN;
  }
  using Create = int (*)(pthread_t*, const pthread_attr_t*, void* (*)(void*), void*);
  static const Create create = reinterpret_cast<Create>(dlsym(RTLD_NEXT, "pthread_create"));
  return create(thread, attributes, start, argument);
}

void* operator new(std::size_t size)
{
  if (armed.load(std::memory_order_relaxed) && std::this_thread::get_id() != testThread)
  {
    throw std::bad_alloc();
  }
  if (void* p = std::malloc(size ? size : 1))
  {
    return p;
  }
  throw std::bad_alloc();
}

void operator delete(void* p) noexcept
{
  std::free(p);
}

void operator delete(void* p, std::size_t) noexcept
{
  std::free(p);
}

using namespace surfelkit;

TEST(WorkerFailures, ThreadedDistanceFieldRethrows)
{
  const SurfelSet plane = makePlane(400, 400);
  const auto g = SurfelGraph::build(plane.view());
  const auto serial = distanceField(g, { 0, 80000 }, 1);
  {
    WorkerAllocationsFail failing;
    EXPECT_THROW(distanceField(g, { 0, 80000 }, 2), std::bad_alloc);
  }
  // Nothing is left behind: the same call, unarmed, gives the serial field exactly.
  EXPECT_EQ(distanceField(g, { 0, 80000 }, 2), serial);
}

TEST(WorkerFailures, ParallelChunksRethrows)
{
  const std::size_t n = 4 * 4096; // enough for two threads
  if (workerCount(n) < 2)
  {
    GTEST_SKIP() << "one core: no worker thread to fail";
  }
  std::vector<int> sums(n, 0);
  auto body = [&](std::size_t b, std::size_t e, unsigned) {
    std::vector<int> scratch(e - b, 1);
    for (std::size_t i = b; i < e; ++i)
    {
      sums[i] = scratch[i - b];
    }
  };
  {
    WorkerAllocationsFail failing;
    EXPECT_THROW(parallelChunks(n, body), std::bad_alloc);
  }
  parallelChunks(n, body);
  EXPECT_EQ(sums, std::vector<int>(n, 1));
}

TEST(WorkerFailures, ParallelItemsRethrows)
{
  const std::size_t n = 64;
  if (workerCount(n, 1) < 2)
  {
    GTEST_SKIP() << "one core: no worker thread to fail";
  }
  std::vector<std::size_t> sizes(n, 0);
  // Each item waits for another thread to take one too, so that a helper surely runs one.
  std::atomic<unsigned> started{ 0 };
  auto body = [&](std::size_t k) {
    if (started.fetch_add(1) == 0)
    {
      while (started.load() < 2)
      {
        std::this_thread::yield();
      }
    }
    sizes[k] = std::vector<char>(k + 1).size();
  };
  {
    WorkerAllocationsFail failing;
    EXPECT_THROW(parallelItems(n, body), std::bad_alloc);
  }
  started = 0;
  parallelItems(n, body);
  for (std::size_t k = 0; k < n; ++k)
  {
    EXPECT_EQ(sizes[k], k + 1);
  }
}

TEST(WorkerFailures, DistanceFieldRunsSeriallyWhenAThreadCannotStart)
{
  const SurfelSet plane = makePlane(400, 400);
  const auto g = SurfelGraph::build(plane.view());
  const auto serial = distanceField(g, { 0, 80000 }, 1);
  ThreadStartsLimited none(0);
  EXPECT_EQ(distanceField(g, { 0, 80000 }, 2), serial);
  pthread_t refused; // the limit is in force
  EXPECT_EQ(pthread_create(&refused, nullptr, [](void*) -> void* { return nullptr; }, nullptr), EAGAIN);
}

TEST(WorkerFailures, ParallelLoopsDoTheWorkOfThreadsThatCannotStart)
{
  const std::size_t n = 4 * 4096;
  if (workerCount(n) < 2 || workerCount(64, 1) < 2)
  {
    GTEST_SKIP() << "one core: no worker thread to fail";
  }
  std::vector<int> marks(n, 0);
  {
    ThreadStartsLimited one(1); // the first chunk's thread starts, the others' do not
    parallelChunks(n, [&](std::size_t b, std::size_t e, unsigned) {
      for (std::size_t i = b; i < e; ++i)
      {
        ++marks[i];
      }
    });
  }
  EXPECT_EQ(marks, std::vector<int>(n, 1));
  std::vector<int> items(64, 0);
  {
    ThreadStartsLimited none(0);
    parallelItems(items.size(), [&](std::size_t k) { ++items[k]; });
  }
  EXPECT_EQ(items, std::vector<int>(64, 1));
}
