// SPDX-License-Identifier: BSD-3-Clause
#include "common/MortonOrder.h"

#include "common/Parallel.h"

#include <algorithm>
#include <array>

namespace surfelkit
{
namespace
{
// Spreads the low 21 bits of v so that two zero bits separate each.
std::uint64_t spreadBits(std::uint64_t v)
{
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}
} // namespace

std::vector<std::uint32_t> mortonOrder(const float* p, std::size_t n)
{
  if (n == 0)
  {
    return {};
  }
  std::array<float, 3> lo{ p[0], p[1], p[2] }, hi = lo;
  for (std::size_t i = 0; i < n; ++i)
  {
    for (int d = 0; d < 3; ++d)
    {
      lo[d] = std::min(lo[d], p[3 * i + d]);
      hi[d] = std::max(hi[d], p[3 * i + d]);
    }
  }
  const double extent = std::max({ hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1e-30f });
  const double scale = double((1 << 21) - 1) / extent;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(n);
  parallelChunks(n, [&](std::size_t b, std::size_t e, unsigned) {
    for (std::size_t i = b; i < e; ++i)
    {
      std::uint64_t code = 0;
      for (int d = 0; d < 3; ++d)
      {
        code |= spreadBits(static_cast<std::uint64_t>((p[3 * i + d] - lo[d]) * scale)) << d;
      }
      keyed[i] = { code, static_cast<std::uint32_t>(i) };
    }
  });
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::uint32_t> order(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    order[i] = keyed[i].second;
  }
  return order;
}
} // namespace surfelkit
