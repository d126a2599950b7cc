// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The one way Core reports bad input: throw surfelkit::Error with a message that names
// the problem (and, for files, the line or byte offset). The VTK wrappers catch it and
// turn it into a single vtkErrorMacro, so a user sees exactly one clear message.
#include <cstdio>
#include <stdexcept>
#include <string>

namespace surfelkit
{
class Error : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

// A file that cannot be created, written or put in place, as opposed to data that a
// file cannot hold: the writer tells VTK the one as CannotOpenFileError (or, below,
// OutOfDiskSpaceError), the other as UserError.
class FileError : public Error
{
public:
  using Error::Error;
};

// A write that ran out of room: the disk or the quota is full, or the file would pass
// the largest size allowed (the writer tells VTK OutOfDiskSpaceError).
class DiskFullError : public FileError
{
public:
  using FileError::FileError;
};

// A number as a message shows it: 3 significant digits ("1e-09", "2.5e+39"), where
// std::to_string prints 0.000000 for the one and 40 digits for the other.
inline std::string shortNumber(double x)
{
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", x);
  return text;
}
} // namespace surfelkit
