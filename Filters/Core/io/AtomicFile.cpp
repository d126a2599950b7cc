// SPDX-License-Identifier: BSD-3-Clause
#include "AtomicFile.h"

#include "TextFile.h"
#include "common/Error.h"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <fcntl.h>
#include <unistd.h>

namespace surfelkit
{
namespace
{
std::string folderOf(const std::string& path)
{
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash + 1);
}

// A fresh name beside path, created exclusively so that two writers never share it.
// open(O_EXCL) rather than mkstemp: mkstemp's 0600 mode would survive the rename,
// while 0666 here is reduced by the umask like any ordinary new file.
std::string createTemporary(const std::string& path)
{
  static std::atomic<unsigned> counter{ 0 };
  for (int attempt = 0; attempt < 100; ++attempt)
  {
    const std::string candidate = path + ".tmp." + std::to_string(::getpid()) + "." +
      std::to_string(counter.fetch_add(1));
    const int fd = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0)
    {
      ::close(fd);
      return candidate;
    }
    if (errno != EEXIST)
    {
      throw FileError("cannot write '" + path + "': cannot create a temporary file in folder '" +
        folderOf(path) + "': " + std::strerror(errno));
    }
  }
  throw FileError("cannot write '" + path + "': no free temporary file name in its folder");
}
// A failed write or close, told by the errno the failing system call left (the stream
// itself keeps no reason): no room is a DiskFullError. A stream that failed without a
// system call (systemFailure false: a writer set failbit) has no errno reason.
[[noreturn]] void throwWriteFailure(const std::string& path, const char* step, bool systemFailure)
{
  const int reason = systemFailure ? errno : 0;
  const std::string text = "cannot write '" + path + "': " + step + " failed";
  if (reason == ENOSPC || reason == EDQUOT || reason == EFBIG)
  {
    throw DiskFullError(text + ": " + std::strerror(reason));
  }
  throw FileError(reason ? text + ": " + std::strerror(reason) : text);
}
} // namespace

void writeFileAtomically(const std::string& requested, const std::function<void(std::ostream&)>& write)
{
  if (requested.empty())
  {
    throw FileError("cannot write a file: no file name given");
  }
  // The rename replaces whatever has the name: through a symbolic link the file it names
  // is written (the link stays), and a device or pipe is refused rather than turned into
  // a regular file.
  std::string path = requested;
  std::error_code status;
  if (std::filesystem::is_symlink(std::filesystem::symlink_status(requested, status)))
  {
    path = std::filesystem::weakly_canonical(requested, status).string();
    if (status)
    {
      throw FileError("cannot write '" + requested + "': cannot follow the symbolic link: " + status.message());
    }
  }
  if (const char* kind = nonRegularKind(path))
  {
    throw FileError("cannot write '" + requested + "': it is " + kind + ", not a regular file");
  }
  const std::string temporary = createTemporary(path);
  try
  {
    {
      std::ofstream stream(temporary, std::ios::binary | std::ios::trunc);
      if (!stream)
      {
        throw FileError("cannot write '" + path + "': cannot open temporary file '" + temporary + "'");
      }
      errno = 0; // a failing system call leaves its reason here; nothing earlier may
      write(stream);
      stream.flush();
      if (!stream)
      {
        throwWriteFailure(path, "writing", stream.bad());
      }
      errno = 0;
      stream.close();
      if (stream.fail())
      {
        throwWriteFailure(path, "closing the file", true);
      }
    }
    if (std::rename(temporary.c_str(), path.c_str()) != 0)
    {
      throw FileError("cannot write '" + path + "': renaming the temporary file failed: " +
        std::strerror(errno));
    }
  }
  catch (...)
  {
    std::remove(temporary.c_str());
    throw;
  }
}
} // namespace surfelkit
