// SPDX-License-Identifier: BSD-3-Clause
#include "common/Parallel.h"

#include <chrono>
#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace surfelkit
{
namespace
{
// How long an idle helper spins before it sleeps: much longer than the serial work
// between two energy evaluations (microseconds), much shorter than a user would notice
// a core kept busy.
constexpr auto SpinTime = std::chrono::microseconds(500);

// One step of a busy wait: a pause that tells the core so (cheaper for the other
// hardware thread, and no system call: sched_yield was 4 % of a path's time).
inline void relax()
{
#if defined(__x86_64__) || defined(__i386__)
  _mm_pause();
#elif defined(__aarch64__)
  asm volatile("yield");
#else
  std::this_thread::yield();
#endif
}
}

LoopTeam::LoopTeam(unsigned threads)
  : Taken(std::max(threads, 1u) * MaxPerThread)
{
  for (auto& tag : Taken)
  {
    tag.store(0, std::memory_order_relaxed);
  }
  try
  {
    for (unsigned t = 1; t < threads; ++t)
    {
      Helpers.emplace_back([this, t] { help(t); });
    }
  }
  catch (...)
  {
    // A helper that could not start: its chunks go to the others.
  }
}

LoopTeam::~LoopTeam()
{
  {
    const std::lock_guard<std::mutex> lock(Lock);
    Stop = true;
    Tag.store(Current.Tag + 1); // wakes the spinners
  }
  Wake.notify_all();
  for (std::thread& helper : Helpers)
  {
    helper.join();
  }
}

void LoopTeam::run(std::size_t n, const std::function<void(std::size_t, std::size_t)>& body, std::size_t minPerChunk)
{
  // A few chunks per thread, so that the threads can even out their speeds.
  const std::size_t perThread =
    std::min<std::size_t>(MaxPerThread, n / std::max<std::size_t>(minPerChunk, 1) / (Helpers.size() + 1));
  if (Helpers.empty() || perThread == 0)
  {
    body(0, n);
    return;
  }
  Loop loop;
  Finished.store(0, std::memory_order_relaxed);
  {
    const std::lock_guard<std::mutex> lock(Lock);
    FailedChunk = NoFailure;
    Failure = nullptr;
    Current.Tag += 1;
    Current.Body = &body;
    Current.Items = n;
    Current.PerThread = perThread;
    loop = Current;
    Tag.store(loop.Tag, std::memory_order_seq_cst);
  }
  if (Sleeping.load(std::memory_order_seq_cst) > 0)
  {
    Wake.notify_all();
  }
  work(loop, 0);
  const std::size_t chunks = perThread * (Helpers.size() + 1);
  // A helper is finishing a chunk: microseconds, unless its core was taken from it.
  for (unsigned spins = 1; Finished.load(std::memory_order_acquire) < chunks; ++spins)
  {
    if (spins % 1024 == 0)
    {
      std::this_thread::yield();
    }
    else
    {
      relax();
    }
  }
  std::exception_ptr failure;
  {
    const std::lock_guard<std::mutex> lock(Lock);
    failure = Failure;
  }
  if (failure)
  {
    std::rethrow_exception(failure);
  }
}

void LoopTeam::work(const Loop& loop, unsigned thread)
{
  const std::size_t threads = Helpers.size() + 1, chunks = loop.PerThread * threads;
  for (std::size_t k = 0; k < chunks; ++k)
  {
    // Its own chunks in order, then the others' from the far end, where their owners
    // come last.
    const std::size_t own = thread * loop.PerThread;
    const std::size_t chunk = k < loop.PerThread ? own + k : (own + chunks - 1 - (k - loop.PerThread)) % chunks;
    std::uint64_t last = Taken[chunk].load(std::memory_order_acquire);
    bool mine = false;
    while (last < loop.Tag && !(mine = Taken[chunk].compare_exchange_weak(last, loop.Tag, std::memory_order_acq_rel)))
    {
    }
    if (!mine)
    {
      continue;
    }
    try
    {
      (*loop.Body)(loop.Items * chunk / chunks, loop.Items * (chunk + 1) / chunks);
    }
    catch (...)
    {
      // The failure of the lowest chunk: the one a loop on one thread meets first,
      // whichever thread failed first.
      const std::lock_guard<std::mutex> lock(Lock);
      if (chunk < FailedChunk)
      {
        FailedChunk = chunk;
        Failure = std::current_exception();
      }
    }
    Finished.fetch_add(1, std::memory_order_acq_rel);
  }
}

void LoopTeam::help(unsigned thread)
{
  std::uint64_t seen = 0;
  for (;;)
  {
    const auto until = std::chrono::steady_clock::now() + SpinTime;
    for (unsigned spins = 1; Tag.load(std::memory_order_acquire) == seen; ++spins)
    {
      relax();
      if (spins % 64 == 0 && std::chrono::steady_clock::now() > until)
      {
        std::unique_lock<std::mutex> lock(Lock);
        Sleeping.fetch_add(1, std::memory_order_seq_cst);
        Wake.wait(lock, [&] { return Stop || Tag.load(std::memory_order_seq_cst) != seen; });
        Sleeping.fetch_sub(1, std::memory_order_seq_cst);
      }
    }
    Loop loop;
    {
      const std::lock_guard<std::mutex> lock(Lock);
      if (Stop)
      {
        return;
      }
      loop = Current;
    }
    seen = loop.Tag;
    work(loop, thread);
  }
}
} // namespace surfelkit
