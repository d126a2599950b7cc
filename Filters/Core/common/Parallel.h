// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Core has no VTK, hence no vtkSMPTools: a minimal static-partition parallel loop on
// std::thread. Work items here are uniform (per-point queries), so static chunks suffice.
#include <algorithm>
#include <atomic>
#include <exception>
#include <functional>
#include <cstddef>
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
} // namespace surfelkit
