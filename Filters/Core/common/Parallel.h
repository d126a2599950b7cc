// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Core has no VTK, hence no vtkSMPTools: a minimal static-partition parallel loop on
// std::thread. Work items here are uniform (per-point queries), so static chunks suffice.
#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

namespace surfelkit
{
inline unsigned workerCount(std::size_t n, std::size_t minPerThread = 4096)
{
  unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  std::size_t byWork = std::max<std::size_t>(1, n / minPerThread);
  return static_cast<unsigned>(std::min<std::size_t>(hw, byWork));
}

// Calls body(begin, end, thread) on contiguous chunks of [0, n).
template <class Body>
void parallelChunks(std::size_t n, Body&& body, std::size_t minPerThread = 4096)
{
  const unsigned threads = workerCount(n, minPerThread);
  if (threads <= 1)
  {
    body(std::size_t(0), n, 0u);
    return;
  }
  std::vector<std::thread> pool;
  pool.reserve(threads);
  for (unsigned t = 0; t < threads; ++t)
  {
    std::size_t b = n * t / threads, e = n * (t + 1) / threads;
    pool.emplace_back([&body, b, e, t] { body(b, e, t); });
  }
  for (auto& th : pool)
  {
    th.join();
  }
}
} // namespace surfelkit
