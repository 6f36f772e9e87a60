// SPDX-License-Identifier: BSD-3-Clause
#include "Operation.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <system_error>
#include <vector>

namespace gve
{
namespace
{

bool parseRegion(const std::string& word, std::int32_t& region)
{
  if (word.empty() || word.find_first_not_of("0123456789") != std::string::npos || word.size() > 9)
  {
    return false;
  }
  region = static_cast<std::int32_t>(std::stol(word));
  return true;
}

/// A number in [0, 1], read the same whatever the C locale says (a script
/// that sets a decimal-comma locale must still read "0.5"; strtod would not).
bool parseUnit(const std::string& word, double& value)
{
  if (word.empty())
  {
    return false;
  }
  const char* first = word.data();
  const char* last = word.data() + word.size();
  if (*first == '+')
  {
    ++first; // from_chars takes no leading '+', people write one
  }
  const auto result = std::from_chars(first, last, value, std::chars_format::general);
  return result.ec == std::errc() && result.ptr == last && std::isfinite(value) && value >= 0.0 &&
         value <= 1.0;
}

/// The first control character of a line (other than tab), or 0. A state
/// file is XML, which cannot hold them: such a line would make the saved
/// exploration impossible to load again.
unsigned char controlCharacter(const std::string& line)
{
  for (const char ch : line)
  {
    const auto c = static_cast<unsigned char>(ch);
    if ((c < 0x20 && c != '\t') || c == 0x7f)
    {
      return c;
    }
  }
  return 0;
}

/// The first character beyond ASCII in text (decoded from UTF-8; U+FFFD
/// for a byte that is not UTF-8), or 0. Before a line's '#' the grammar is
/// ASCII, and a non-breaking space pasted from a document reads as a space
/// in every message, so it is named instead.
unsigned nonAscii(const std::string& text, std::size_t& at)
{
  for (at = 0; at < text.size(); ++at)
  {
    const auto c = static_cast<unsigned char>(text[at]);
    if (c < 0x80)
    {
      continue;
    }
    const int extra = c >= 0xF0 ? 3 : c >= 0xE0 ? 2 : c >= 0xC0 ? 1 : -1;
    if (extra < 0 || at + static_cast<std::size_t>(extra) >= text.size())
    {
      return 0xFFFD;
    }
    unsigned code = c & (0x3F >> extra);
    for (int i = 1; i <= extra; ++i)
    {
      const auto d = static_cast<unsigned char>(text[at + i]);
      if ((d & 0xC0) != 0x80)
      {
        return 0xFFFD;
      }
      code = (code << 6) | (d & 0x3F);
    }
    return code;
  }
  return 0;
}

std::string describeCharacter(unsigned code)
{
  char hex[16];
  std::snprintf(hex, sizeof(hex), "U+%04X", code);
  const char* name = code == 0xA0     ? " (a non-breaking space)"
                     : code == 0x202F ? " (a narrow non-breaking space)"
                     : (code >= 0x2000 && code <= 0x200B) || code == 0x3000
                       ? " (a typographic space)"
                     : code == 0xFEFF ? " (a byte order mark)"
                     : code == 0x2212 ? " (a minus sign, not '-')"
                     : code == 0xFFFD ? " (a byte that is not UTF-8)"
                                      : "";
  return std::string(hex) + name;
}

// Shortest text that reads back to the same double, so replaying the
// canonical text reproduces the live state exactly.
std::string formatNumber(double v)
{
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), v);
  return std::string(buffer, result.ptr);
}

} // namespace

std::string Operation::toString() const
{
  const std::string r = std::to_string(region);
  switch (kind)
  {
    case Kind::Split:
      return "split " + r;
    case Kind::Join:
      return "join " + r;
    case Kind::Delete:
      return "delete " + r;
    case Kind::Restore:
      return "restore " + r;
    case Kind::SetColor:
      return "color " + r + " " + formatNumber(color[0]) + " " + formatNumber(color[1]) + " " +
             formatNumber(color[2]);
    case Kind::SetOpacity:
      return "opacity " + r + " " + formatNumber(opacity);
    case Kind::Components:
      return "components " + r + " " + std::to_string(count) + (connectivity == 26 ? " 26" : "");
    case Kind::Refine:
      return "refine " + r + " " + std::to_string(count);
    case Kind::None:
      break;
  }
  return "";
}

std::optional<Operation> parseOperation(const std::string& line, std::string& error)
{
  if (const unsigned char c = controlCharacter(line))
  {
    char code[8];
    std::snprintf(code, sizeof(code), "%04X", static_cast<unsigned>(c));
    error = std::string("contains the control character U+") + code +
            ", which a state file cannot hold; remove it";
    return std::nullopt;
  }
  const std::string text = line.substr(0, line.find('#'));
  std::size_t at = 0;
  if (const unsigned code = nonAscii(text, at))
  {
    error = "contains " + describeCharacter(code) + " after '" + text.substr(0, at) +
            "': an operation is plain ASCII (a comment after '#' may hold any text)";
    return std::nullopt;
  }
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string w; in >> w;)
  {
    words.push_back(w);
  }
  Operation op;
  if (words.empty())
  {
    return op;
  }
  const std::string& verb = words[0];
  std::size_t expected = 2;
  if (verb == "split")
  {
    op.kind = Operation::Kind::Split;
  }
  else if (verb == "join")
  {
    op.kind = Operation::Kind::Join;
  }
  else if (verb == "delete")
  {
    op.kind = Operation::Kind::Delete;
  }
  else if (verb == "restore")
  {
    op.kind = Operation::Kind::Restore;
  }
  else if (verb == "color")
  {
    op.kind = Operation::Kind::SetColor;
    expected = 5;
  }
  else if (verb == "opacity")
  {
    op.kind = Operation::Kind::SetOpacity;
    expected = 3;
  }
  else if (verb == "components" || verb == "refine")
  {
    // The count is optional: "components 12" takes the largest piece.
    op.kind = verb == "components" ? Operation::Kind::Components : Operation::Kind::Refine;
    op.count = op.kind == Operation::Kind::Components ? 1 : 2;
    expected = words.size() >= 3 ? words.size() : 2;
  }
  else
  {
    error = "unknown operation '" + verb +
            "' (expected split, join, delete, restore, color, opacity, components or refine)";
    return std::nullopt;
  }
  const std::size_t most = op.kind == Operation::Kind::Components ? 4 : 3;
  if (op.readsVoxels() && (words.size() < 2 || words.size() > most))
  {
    error = "'" + verb + "' takes a region and an optional count" +
            (most == 4 ? std::string(" and connectivity") : std::string()) + ", got " +
            std::to_string(words.size() - 1) + " argument" + (words.size() == 2 ? "" : "s");
    return std::nullopt;
  }
  if (words.size() != expected)
  {
    error = "'" + verb + "' takes " + std::to_string(expected - 1) + " argument" +
            (expected == 2 ? "" : "s") + ", got " + std::to_string(words.size() - 1);
    return std::nullopt;
  }
  if (!parseRegion(words[1], op.region))
  {
    error = "'" + words[1] + "' is not a region id";
    return std::nullopt;
  }
  if (op.kind == Operation::Kind::SetColor)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (!parseUnit(words[2 + c], op.color[c]))
      {
        error = "colour component '" + words[2 + c] + "' is not a number in [0, 1]";
        return std::nullopt;
      }
    }
  }
  if (op.readsVoxels() && words.size() == 4)
  {
    // Which neighbours join a piece: 6 (faces) or 26 (also edges and
    // corners: an object's partial-volume layer, one voxel thick on a
    // slant, is one piece, not dozens).
    if (words[3] != "6" && words[3] != "26")
    {
      error = "the connectivity '" + words[3] + "' is not 6 or 26";
      return std::nullopt;
    }
    op.connectivity = words[3] == "26" ? 26 : 6;
  }
  if (op.readsVoxels() && words.size() >= 3)
  {
    const std::int32_t least = op.kind == Operation::Kind::Components ? 1 : 2;
    std::int32_t n = 0;
    if (!parseRegion(words[2], n) || n < least || n > MaxOperationCount)
    {
      error = std::string(op.kind == Operation::Kind::Components ? "the number of pieces"
                                                                 : "the number of regions") +
              " '" + words[2] + "' is not a whole number from " + std::to_string(least) + " to " +
              std::to_string(MaxOperationCount);
      return std::nullopt;
    }
    op.count = n;
  }
  if (op.kind == Operation::Kind::SetOpacity && !parseUnit(words[2], op.opacity))
  {
    error = "opacity '" + words[2] + "' is not a number in [0, 1]";
    return std::nullopt;
  }
  return op;
}

} // namespace gve
