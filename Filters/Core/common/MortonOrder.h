// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Morton (z-order) permutation of a point set. Algorithms that walk neighbourhoods
// (kd-tree queries, graph searches, orientation propagation) run on points reordered
// this way: neighbours then sit close in memory, which makes them 2-3x faster than on
// scanned or shuffled input order.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace surfelkit
{
// Point ids (into xyz-interleaved points) sorted along a Morton curve of their bounding
// cube, 21 bits per axis.
std::vector<std::uint32_t> mortonOrder(const float* points, std::size_t count);
} // namespace surfelkit
