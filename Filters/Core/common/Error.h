// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The one way Core reports bad input: throw surfelkit::Error with a message that names
// the problem (and, for files, the line or byte offset). The VTK wrappers catch it and
// turn it into a single vtkErrorMacro, so a user sees exactly one clear message.
#include <stdexcept>
#include <string>

namespace surfelkit
{
class Error : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};
} // namespace surfelkit
