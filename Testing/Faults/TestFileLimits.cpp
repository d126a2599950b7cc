// SPDX-License-Identifier: BSD-3-Clause
// What an atomic write does when the file system has no room for it: one DiskFullError
// that says so, the destination as it was, no temporary file left; and that other
// failures are not called that. A full disk is
// played by the process' file size limit (RLIMIT_FSIZE: writes past it fail with EFBIG,
// as they fail with ENOSPC on a full disk), which is why the test sits in this binary of
// process-wide faults.
#include "../Unit/IoTestHelpers.h"
#include "common/Error.h"
#include "io/AtomicFile.h"

#include <gtest/gtest.h>

#include <sys/resource.h>

#include <cerrno>
#include <csignal>
#include <fstream>
#include <sstream>
#include <string>

namespace
{
// Lowers the file size limit for its lifetime (the signal the kernel sends at the limit
// is ignored, so the write fails with EFBIG instead of ending the process).
struct FileSizeLimited
{
  explicit FileSizeLimited(rlim_t bytes)
  {
    getrlimit(RLIMIT_FSIZE, &Saved);
    Handler = std::signal(SIGXFSZ, SIG_IGN);
    rlimit lowered = Saved;
    lowered.rlim_cur = bytes;
    Applied = setrlimit(RLIMIT_FSIZE, &lowered) == 0;
  }
  ~FileSizeLimited()
  {
    setrlimit(RLIMIT_FSIZE, &Saved);
    std::signal(SIGXFSZ, Handler);
  }
  rlimit Saved{};
  void (*Handler)(int) = SIG_DFL;
  bool Applied = false;
};

std::string contents(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}
} // namespace

TEST(AtomicFile, RunningOutOfRoomIsADiskFullError)
{
  using namespace surfelkit;
  const std::string path = iotest::scratch("no-room.ply");
  iotest::temporaryFilesBeside(path, true);
  writeFileAtomically(path, [](std::ostream& out) { out << "old"; });
  // What happens under the limit is recorded and checked after it: a failure message
  // printed there could itself hit the limit.
  bool limited = false, threw = false, diskFull = false;
  std::string message;
  {
    const FileSizeLimited limit(4096);
    limited = limit.Applied;
    try
    {
      writeFileAtomically(path, [](std::ostream& out) { out << std::string(1 << 20, 'x'); });
    }
    catch (const DiskFullError& error)
    {
      threw = diskFull = true;
      message = error.what();
    }
    catch (const std::exception& error)
    {
      threw = true;
      message = error.what();
    }
  }
  ASSERT_TRUE(limited);
  ASSERT_TRUE(threw) << "a write past the file size limit succeeded";
  EXPECT_TRUE(diskFull) << message;
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("File too large"), std::string::npos) << message;
  EXPECT_EQ(contents(path), "old");
  EXPECT_EQ(iotest::temporaryFilesBeside(path), 0);
}

TEST(AtomicFile, AWriterFailingWithoutASystemCallIsNoDiskFullError)
{
  // A writer that marks its stream failed makes no failing system call: a reason left in
  // errno by something earlier must not be reported (it once read as a full disk).
  using namespace surfelkit;
  const std::string path = iotest::scratch("refused.ply");
  iotest::temporaryFilesBeside(path, true);
  errno = ENOSPC;
  try
  {
    writeFileAtomically(path, [](std::ostream& out) { out.setstate(std::ios::failbit); });
    ADD_FAILURE() << "a failed stream was written";
  }
  catch (const DiskFullError& error)
  {
    ADD_FAILURE() << "called a full disk: " << error.what();
  }
  catch (const FileError& error)
  {
    const std::string message = error.what();
    EXPECT_NE(message.find("writing failed"), std::string::npos) << message;
    EXPECT_EQ(message.find("No space"), std::string::npos) << message;
  }
  EXPECT_EQ(iotest::temporaryFilesBeside(path), 0);
}
