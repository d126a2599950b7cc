// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Shared by the readers: whole-file loading and a line scanner for the line-oriented
// text formats (OFF, XYZ/PWN), so every reader reports errors the same way:
// "<file>, line N: <problem>".
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace surfelkit
{
// The file's bytes; throws surfelkit::Error naming the file when it cannot be read or is
// not a regular file (a directory, a device, a pipe).
std::string readFileContent(const std::string& path);
// What path names when it exists but is not a regular file: "a directory" or "a device,
// pipe or socket"; null when it is a regular file or does not exist. The readers and
// the atomic writer refuse such paths (a device never ends, a rename would replace it).
const char* nonRegularKind(const std::string& path);
// Up to maxBytes from the start of the file, empty when it cannot be read: enough for
// the CanReadFile checks, which must be cheap and must not throw.
std::string readFilePrefix(const std::string& path, std::size_t maxBytes);

// The tokens of the first content line within the first bytes of a file, as TextLines
// splits it: what the CanReadFile checks of the line formats look at. False when the
// file cannot be read or has no content there. The tokens point into prefix.
bool firstContentLine(const std::string& path, std::string& prefix, std::vector<std::string_view>& tokens);

// Lines of a text with '#' comments and blank lines dropped, split at white space.
class TextLines
{
public:
  TextLines(std::string_view text, std::string name);

  // The next line that has content; false at the end of the text.
  bool next(std::vector<std::string_view>& tokens);
  // 1-based number of the line last returned by next().
  std::size_t lineNumber() const { return this->Line; }
  // Throws surfelkit::Error "<name>, line N: message" for the last line returned.
  [[noreturn]] void fail(const std::string& message) const;
  // "<name>, line N" for messages built elsewhere.
  std::string where() const;

private:
  std::string_view Text;
  std::string Name;
  std::size_t Position = 0;
  std::size_t Line = 0;
};

// A token of a file as an error message quotes it: in single quotes, a byte that does
// not print (a binary file read as text) as \xNN, and cut after 40 bytes with "...",
// so that garbage cannot reach the terminal or the ParaView output window raw.
std::string quotedToken(std::string_view token);

// Number parsing that is strict (the whole token must be a number) and independent of
// the C locale, which could otherwise turn "0.5" into 0 in a German ParaView session.
bool parseNumber(std::string_view token, double& value);
bool parseInteger(std::string_view token, long long& value);
} // namespace surfelkit
