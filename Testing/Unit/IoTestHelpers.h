// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Shared by the file I/O tests: scratch files under SURFELKIT_TEST_OUTPUT, a check
// that an expression fails with a surfelkit::Error whose message names the problem, and
// the checks every reader's file handling must pass.
#include "common/Error.h"
#include "io/Endian.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <iterator>
#include <string>

namespace iotest
{
inline std::string scratch(const std::string& name)
{
  const std::filesystem::path folder = std::filesystem::path(SURFELKIT_TEST_OUTPUT) / "io";
  std::filesystem::create_directories(folder);
  return (folder / name).string();
}

inline void writeBytes(const std::string& path, const std::string& bytes)
{
  std::ofstream stream(path, std::ios::binary | std::ios::trunc);
  stream.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  ASSERT_TRUE(stream.good()) << path;
}

inline std::string readBytes(const std::string& path)
{
  std::ifstream stream(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>());
}

// The message of the surfelkit::Error that run throws; a test failure if it throws
// nothing, or a message lacking any of the expected parts.
inline std::string expectError(const std::function<void()>& run,
  std::initializer_list<std::string> expectedParts)
{
  try
  {
    run();
  }
  catch (const surfelkit::Error& error)
  {
    const std::string message = error.what();
    for (const std::string& part : expectedParts)
    {
      EXPECT_NE(message.find(part), std::string::npos)
        << "message '" << message << "' lacks '" << part << "'";
    }
    return message;
  }
  ADD_FAILURE() << "expected a surfelkit::Error";
  return std::string();
}

// Writes bytes to the scratch file name; its path.
inline std::string scratchFile(const std::string& name, const std::string& bytes)
{
  const std::string path = scratch(name);
  writeBytes(path, bytes);
  return path;
}

// What every reader does with a file that does not exist: read throws naming the file
// (and the reason), canRead answers no without throwing.
template <class Read, class CanRead>
void expectMissingFileRejected(const std::string& name, Read read, CanRead canRead)
{
  const std::string missing = scratch(name);
  std::filesystem::remove(missing);
  expectError([&] { read(missing); }, { "cannot open", missing, "No such file" });
  EXPECT_FALSE(canRead(missing));
}

// What every reader does with a path that is not a regular file: a directory, and a
// device that never ends (read into memory whole, it would exhaust it).
template <class Read>
void expectNonFilesRejected(Read read)
{
  const std::string folder = scratch("a-folder");
  std::filesystem::create_directories(folder);
  expectError([&] { read(folder); }, { folder, "is a directory" });
  expectError([&] { read(std::string("/dev/zero")); }, { "/dev/zero", "not a regular file" });
}

// Leftover temporary files of an atomic write of path ("<name>.tmp.*"); with remove,
// deletes them (stale ones from an earlier crashed run must not fail a later one).
inline int temporaryFilesBeside(const std::string& path, bool remove = false)
{
  const std::filesystem::path target(path);
  const std::string prefix = target.filename().string() + ".tmp.";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(target.parent_path()))
  {
    if (entry.path().filename().string().rfind(prefix, 0) == 0)
    {
      ++count;
      if (remove)
      {
        std::filesystem::remove(entry.path());
      }
    }
  }
  return count;
}
} // namespace iotest
