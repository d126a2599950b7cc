// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The timing figures the geodesic benchmarks print beside "one pair after another": the
// same pairs again, each time on a fresh solver (no disk set up beforehand), as one batch
// on every core and one by one with each path on one thread, and whether every length
// equals the first run's.
#include "BenchTiming.h"
#include "geodesics/GeodesicSolver.h"

#include <cstdint>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace benchtiming
{
struct Rerun
{
  double SecondsPerPath = 0;
  bool LengthsIdentical = true;
};

using Pairs = std::vector<std::pair<std::uint32_t, std::uint32_t>>;

// The pairs as one batch on `threads` threads (GeodesicSolver::solveAll, as Energy
// Geodesic runs a batch); lengths: the first run's, pair by pair.
inline Rerun batchRerun(const surfelkit::SurfelView& surfels, const surfelkit::GeodesicOptions& options,
  const Pairs& pairs, const std::vector<double>& lengths, unsigned threads)
{
  surfelkit::GeodesicSolver solver(surfels, options);
  std::vector<surfelkit::GeodesicResult> batch;
  Rerun r;
  r.SecondsPerPath = seconds([&] { batch = solver.solveAll(pairs, {}, threads); }) / double(std::max<std::size_t>(1, pairs.size()));
  r.LengthsIdentical = batch.size() == lengths.size();
  for (std::size_t k = 0; r.LengthsIdentical && k < batch.size(); ++k)
  {
    r.LengthsIdentical = batch[k].Length == lengths[k];
  }
  return r;
}

// The pairs one by one, each path's energy on one thread.
inline Rerun oneThreadRerun(const surfelkit::SurfelView& surfels, const surfelkit::GeodesicOptions& options,
  const Pairs& pairs, const std::vector<double>& lengths)
{
  surfelkit::GeodesicSolver solver(surfels, options);
  Rerun r;
  r.LengthsIdentical = pairs.size() == lengths.size();
  r.SecondsPerPath = seconds([&] {
    for (std::size_t k = 0; k < pairs.size(); ++k)
    {
      const double length = solver.solve(pairs[k].first, pairs[k].second, 1).Length;
      r.LengthsIdentical = r.LengthsIdentical && k < lengths.size() && length == lengths[k];
    }
  }) / double(std::max<std::size_t>(1, pairs.size()));
  return r;
}

// The JSON fields "one_thread" and "batch" (leading comma included).
inline std::string rerunJson(const Rerun& oneThread, const Rerun& batch, unsigned batchThreads)
{
  std::ostringstream o;
  o << ", \"one_thread\": {\"ms_per_path\": " << 1e3 * oneThread.SecondsPerPath
    << ", \"lengths_identical\": " << (oneThread.LengthsIdentical ? "true" : "false") << "}"
    << ", \"batch\": {\"threads\": " << batchThreads << ", \"ms_per_path\": " << 1e3 * batch.SecondsPerPath
    << ", \"lengths_identical\": " << (batch.LengthsIdentical ? "true" : "false") << "}";
  return o.str();
}
} // namespace benchtiming
