// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Core has no VTK, hence no vtkSMPTools: minimal parallel loops on std::thread. Static
// chunks for uniform work items (parallelChunks), items handed out one at a time for few
// costly ones (parallelItems), and a kept team for many short loops (LoopTeam).
#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace surfelkit
{
// The hardware threads (at least 1), asked once: glibc reads /sys on every call, which
// cost small loops more than their work. The most threads workerCount gives.
inline unsigned hardwareThreads()
{
  static const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  return hw;
}

inline unsigned workerCount(std::size_t n, std::size_t minPerThread = 4096)
{
  const unsigned hw = hardwareThreads();
  std::size_t byWork = std::max<std::size_t>(1, n / minPerThread);
  return static_cast<unsigned>(std::min<std::size_t>(hw, byWork));
}

// Calls body(begin, end, thread) on contiguous chunks of [0, n). The first exception of
// any chunk is rethrown here once all have ended: one escaping a worker thread would
// end the process (a std::bad_alloc in a chunk took ParaView down with it). The chunks
// of threads that cannot start run on the calling thread.
template <class Body>
void parallelChunks(std::size_t n, Body&& body, std::size_t minPerThread = 4096)
{
  const unsigned threads = workerCount(n, minPerThread);
  if (threads <= 1)
  {
    body(std::size_t(0), n, 0u);
    return;
  }
  std::exception_ptr failure;
  std::atomic<bool> failed{ false };
  auto record = [&] {
    if (!failed.exchange(true))
    {
      failure = std::current_exception();
    }
  };
  const auto chunk = [&](unsigned t) {
    try
    {
      body(n * t / threads, n * (t + 1) / threads, t);
    }
    catch (...)
    {
      record();
    }
  };
  std::vector<std::thread> pool;
  unsigned started = 0;
  try
  {
    pool.reserve(threads);
    for (; started < threads; ++started)
    {
      pool.emplace_back(chunk, started);
    }
  }
  catch (...)
  {
    // A thread that could not start: this one does the chunks left, one after another
    // (each keeps its chunk number, which no running thread has).
  }
  for (unsigned t = started; t < threads; ++t)
  {
    chunk(t);
  }
  for (auto& th : pool)
  {
    th.join();
  }
  if (failure)
  {
    std::rethrow_exception(failure);
  }
}

// Calls body(k) for k in [0, n) on all cores, handing out items one at a time (for few,
// costly items, e.g. one distance field or one descriptor match each, where static chunks
// would leave a core idle at the end). The calling thread takes part and is the one that
// calls progress (fractions in [0, 1]). The first exception of any item is rethrown here,
// after the other items stop.
template <class Body>
void parallelItems(std::size_t n, Body&& body, const std::function<void(double)>& progress = {})
{
  std::atomic<std::size_t> next{ 0 }, done{ 0 };
  std::exception_ptr failure;
  std::atomic<bool> failed{ false };
  auto work = [&](bool reports) {
    for (std::size_t k; !failed && (k = next.fetch_add(1)) < n;)
    {
      try
      {
        body(k);
      }
      catch (...)
      {
        if (!failed.exchange(true))
        {
          failure = std::current_exception();
        }
      }
      const std::size_t count = done.fetch_add(1) + 1;
      if (reports && progress)
      {
        progress(double(count) / double(n));
      }
    }
  };
  std::vector<std::thread> helpers;
  try
  {
    for (unsigned t = 1; t < workerCount(n, 1); ++t)
    {
      helpers.emplace_back(work, false);
    }
  }
  catch (...)
  {
    // A helper that could not start: the others, and this thread, take its items.
  }
  work(true);
  for (auto& h : helpers)
  {
    h.join();
  }
  if (failure)
  {
    std::rethrow_exception(failure);
  }
}

// Threads kept for many short loops in a row, each too short for parallelChunks, whose
// thread start-up (tens of microseconds) is the time of a whole loop: the energy of one
// geodesic path, evaluated ~100 times per minimisation over a few hundred points.
// Between loops the helpers spin for a while, then sleep. Each thread has its own
// chunks of a loop, the same ones loop after loop, so that the data it touches stays in
// its core's cache; one done with its own takes those not yet taken, so a helper that is
// slow to come (asleep, or its core busy) delays nothing: the others do its chunks.
class LoopTeam
{
public:
  // threads: the threads a loop runs on, the calling one included (1: no helpers).
  explicit LoopTeam(unsigned threads);
  ~LoopTeam();
  LoopTeam(const LoopTeam&) = delete;
  LoopTeam& operator=(const LoopTeam&) = delete;

  unsigned threads() const { return static_cast<unsigned>(Helpers.size()) + 1; }

  // Calls body(begin, end) on chunks of [0, n), of at least minPerChunk items each, and
  // returns when all are done, rethrowing the exception of the lowest chunk that threw
  // (the one a loop on one thread would meet first). One loop at a time, from the
  // thread that made the team.
  void run(std::size_t n, const std::function<void(std::size_t, std::size_t)>& body, std::size_t minPerChunk = 32);

private:
  struct Loop
  {
    std::uint64_t Tag = 0;
    const std::function<void(std::size_t, std::size_t)>* Body = nullptr;
    std::size_t Items = 0, PerThread = 0;
  };
  static constexpr std::size_t MaxPerThread = 8;
  void help(unsigned thread);
  // Takes and runs chunks of `loop`, thread's own first, until none is left.
  void work(const Loop& loop, unsigned thread);

  std::vector<std::thread> Helpers;
  Loop Current;                         // guarded by Lock
  // Current.Tag, for the helpers to spin on; on a cache line of its own, which the
  // chunks' bookkeeping does not touch.
  alignas(64) std::atomic<std::uint64_t> Tag{ 0 };
  // The last loop that took each chunk: a chunk is taken by raising it to the loop's
  // tag, so a helper still on an older loop can take none of a newer one's.
  std::vector<std::atomic<std::uint64_t>> Taken;
  alignas(64) std::atomic<std::size_t> Finished{ 0 };
  static constexpr std::size_t NoFailure = ~std::size_t(0);
  std::size_t FailedChunk = NoFailure;  // guarded by Lock, as is Failure
  std::exception_ptr Failure;
  bool Stop = false;                    // guarded by Lock
  std::atomic<int> Sleeping{ 0 };
  std::mutex Lock;
  std::condition_variable Wake;
};
} // namespace surfelkit
