// SPDX-License-Identifier: BSD-3-Clause
#include "TextFile.h"

#include "common/Error.h"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace surfelkit
{
namespace
{
bool isBlank(char c)
{
  return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}
} // namespace

std::string readFileContent(const std::string& path)
{
  if (path.empty())
  {
    throw Error("cannot read a file: no file name given");
  }
  // The whole file is read into memory, so a stream without an end (a device such as
  // /dev/zero, a pipe) would never finish; a directory would read as an empty file.
  if (const char* kind = nonRegularKind(path))
  {
    throw Error("cannot read '" + path + "': it is " + kind + ", not a regular file");
  }
  std::ifstream stream(path, std::ios::binary);
  if (!stream)
  {
    throw Error("cannot open '" + path + "': " + std::strerror(errno));
  }
  std::ostringstream content;
  content << stream.rdbuf();
  if (stream.bad())
  {
    throw Error("cannot read '" + path + "': " + std::strerror(errno));
  }
  return std::move(content).str();
}

const char* nonRegularKind(const std::string& path)
{
  std::error_code status;
  const std::filesystem::file_status kind = std::filesystem::status(path, status);
  if (status || !std::filesystem::exists(kind) || std::filesystem::is_regular_file(kind))
  {
    return nullptr;
  }
  return std::filesystem::is_directory(kind) ? "a directory" : "a device, pipe or socket";
}

std::string readFilePrefix(const std::string& path, std::size_t maxBytes)
{
  std::ifstream stream(path, std::ios::binary);
  std::string prefix(maxBytes, '\0');
  if (!stream)
  {
    return std::string();
  }
  stream.read(&prefix[0], static_cast<std::streamsize>(maxBytes));
  prefix.resize(static_cast<std::size_t>(stream.gcount()));
  return prefix;
}

bool firstContentLine(const std::string& path, std::string& prefix, std::vector<std::string_view>& tokens)
{
  // Long enough for comment blocks at the top of a file.
  prefix = readFilePrefix(path, 4096);
  TextLines lines(prefix, path);
  return lines.next(tokens);
}

TextLines::TextLines(std::string_view text, std::string name)
  : Text(text)
  , Name(std::move(name))
{
}

bool TextLines::next(std::vector<std::string_view>& tokens)
{
  tokens.clear();
  while (this->Position < this->Text.size())
  {
    std::size_t end = this->Text.find('\n', this->Position);
    if (end == std::string_view::npos)
    {
      end = this->Text.size();
    }
    std::string_view line = this->Text.substr(this->Position, end - this->Position);
    this->Position = end + 1;
    ++this->Line;
    const std::size_t hash = line.find('#');
    if (hash != std::string_view::npos)
    {
      line = line.substr(0, hash);
    }
    std::size_t i = 0;
    while (i < line.size())
    {
      while (i < line.size() && isBlank(line[i]))
      {
        ++i;
      }
      const std::size_t start = i;
      while (i < line.size() && !isBlank(line[i]))
      {
        ++i;
      }
      if (i > start)
      {
        tokens.push_back(line.substr(start, i - start));
      }
    }
    if (!tokens.empty())
    {
      return true;
    }
  }
  return false;
}

std::string TextLines::where() const
{
  return this->Name + ", line " + std::to_string(this->Line);
}

void TextLines::fail(const std::string& message) const
{
  throw Error(this->where() + ": " + message);
}

std::string quotedToken(std::string_view token)
{
  constexpr std::size_t Shown = 40;
  std::string text = "'";
  for (std::size_t i = 0; i < token.size() && i < Shown; ++i)
  {
    const unsigned char c = static_cast<unsigned char>(token[i]);
    if (c >= 0x20 && c < 0x7f)
    {
      text += static_cast<char>(c);
    }
    else
    {
      const char* hex = "0123456789abcdef";
      text += { '\\', 'x', hex[c >> 4], hex[c & 15] };
    }
  }
  text += token.size() > Shown ? "...'" : "'";
  return text;
}

bool parseNumber(std::string_view token, double& value)
{
  // from_chars rejects a leading '+', which some writers emit.
  if (token.size() > 1 && token[0] == '+')
  {
    token.remove_prefix(1);
  }
  const char* end = token.data() + token.size();
  const auto result = std::from_chars(token.data(), end, value);
  return result.ec == std::errc() && result.ptr == end;
}

bool parseInteger(std::string_view token, long long& value)
{
  if (token.size() > 1 && token[0] == '+')
  {
    token.remove_prefix(1);
  }
  const char* end = token.data() + token.size();
  const auto result = std::from_chars(token.data(), end, value);
  return result.ec == std::errc() && result.ptr == end;
}
} // namespace surfelkit
