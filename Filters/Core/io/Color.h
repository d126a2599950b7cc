// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The one rule for turning a colour component into a byte, shared by the PLY and OFF
// readers and the vtkPolyData conversion, so that a colour means the same wherever it
// comes from.
#include <cstdint>

namespace surfelkit
{
// unitRange: the value is in [0, 1] (floating-point colours by convention), else in
// [0, 255] (integer colours). Out-of-range values clamp; NaN becomes 0, because
// converting NaN (or anything outside [0, 256)) to uint8_t is undefined behaviour.
inline std::uint8_t colorByte(double value, bool unitRange)
{
  const double scaled = unitRange ? value * 255.0 : value;
  if (!(scaled > 0.0)) // false for NaN too
  {
    return 0;
  }
  return scaled >= 255.0 ? 255 : static_cast<std::uint8_t>(scaled + 0.5);
}
} // namespace surfelkit
