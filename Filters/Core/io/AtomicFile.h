// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Writers never leave a half-written file behind: the content goes to a temporary file
// in the destination's folder (same file system, so the final rename is atomic) and
// replaces the destination only once it is complete. Any failure removes the temporary
// file and leaves an existing destination untouched.
#include <functional>
#include <ostream>
#include <string>

namespace surfelkit
{
// Calls write(stream) on a temporary file beside path, then renames it to path (when
// path is a symbolic link: to the file it names, so the link stays). Throws
// surfelkit::Error when path names something other than a regular file (a directory,
// device or pipe), the folder is not writable, a write fails, or write itself throws
// (its Error is rethrown after cleaning up).
void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write);
} // namespace surfelkit
