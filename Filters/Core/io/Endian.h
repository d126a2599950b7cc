// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Host byte order, for the binary formats (PLY) and for tests that lay out bytes by hand.
#include <cstdint>
#include <cstring>

namespace surfelkit
{
inline bool hostIsLittleEndian()
{
  const std::uint16_t one = 1;
  unsigned char first;
  std::memcpy(&first, &one, 1);
  return first == 1;
}
} // namespace surfelkit
