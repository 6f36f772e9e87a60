// SPDX-License-Identifier: BSD-3-Clause
#include "InVesaliusProject.h"

#include "vtk_zlib.h"

#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <system_error>

namespace gve
{
namespace inv3
{
namespace
{

constexpr std::size_t MaximumPlistBytes = 16u << 20;

/// Bytes of the archive in order, inflated on the fly when gzip-compressed.
class ArchiveStream
{
public:
  bool open(const std::string& path, std::string& error)
  {
    this->In.open(path, std::ios::binary);
    if (!this->In)
    {
      error = "cannot open the file";
      return false;
    }
    unsigned char magic[2] = { 0, 0 };
    this->In.read(reinterpret_cast<char*>(magic), 2);
    this->In.clear();
    this->In.seekg(0);
    this->Compressed = magic[0] == 0x1f && magic[1] == 0x8b;
    if (this->Compressed)
    {
      std::memset(&this->Z, 0, sizeof(this->Z));
      if (inflateInit2(&this->Z, 16 + MAX_WBITS) != Z_OK)
      {
        error = "zlib initialisation failed";
        return false;
      }
      this->ZOpen = true;
    }
    return true;
  }

  ~ArchiveStream()
  {
    if (this->ZOpen)
    {
      inflateEnd(&this->Z);
    }
  }

  /// Reads exactly n bytes into out (or skips them when out is null);
  /// false at a premature end, with error saying so.
  bool read(char* out, std::size_t n, std::string& error)
  {
    std::vector<char> sink;
    while (n > 0)
    {
      const std::size_t want = std::min<std::size_t>(n, 1 << 20);
      char* to = out;
      if (!to)
      {
        sink.resize(want);
        to = sink.data();
      }
      const std::size_t got = this->Compressed ? this->inflateInto(to, want, error)
                                               : this->readRaw(to, want);
      if (got == 0)
      {
        if (error.empty())
        {
          error = this->Compressed ? "the compressed data ends early (truncated file?)"
                                   : "the file ends early (truncated?)";
        }
        return false;
      }
      n -= got;
      if (out)
      {
        out += got;
      }
    }
    return true;
  }

private:
  std::size_t readRaw(char* to, std::size_t n)
  {
    this->In.read(to, static_cast<std::streamsize>(n));
    return static_cast<std::size_t>(this->In.gcount());
  }

  std::size_t inflateInto(char* to, std::size_t n, std::string& error)
  {
    this->Z.next_out = reinterpret_cast<Bytef*>(to);
    this->Z.avail_out = static_cast<uInt>(n);
    while (this->Z.avail_out > 0 && !this->Ended)
    {
      if (this->Z.avail_in == 0)
      {
        this->Buffer.resize(1 << 16);
        this->In.read(this->Buffer.data(), static_cast<std::streamsize>(this->Buffer.size()));
        const auto got = this->In.gcount();
        if (got <= 0)
        {
          break;
        }
        this->Z.next_in = reinterpret_cast<Bytef*>(this->Buffer.data());
        this->Z.avail_in = static_cast<uInt>(got);
      }
      const int status = inflate(&this->Z, Z_NO_FLUSH);
      if (status == Z_STREAM_END)
      {
        this->Ended = true;
      }
      else if (status != Z_OK && status != Z_BUF_ERROR)
      {
        error = std::string("the gzip data is damaged (") + (this->Z.msg ? this->Z.msg : "zlib") + ")";
        return 0;
      }
      else if (status == Z_BUF_ERROR && this->Z.avail_in == 0 && this->In.eof())
      {
        break;
      }
    }
    return n - this->Z.avail_out;
  }

  std::ifstream In;
  bool Compressed = false;
  bool ZOpen = false;
  bool Ended = false;
  z_stream Z;
  std::vector<char> Buffer;
};

/// Walks the tar members; visit(name, size, stream) must consume exactly
/// size bytes (or return false to stop with error set).
bool forEachMember(const std::string& path, std::string& error,
  const std::function<bool(const std::string&, std::uint64_t, ArchiveStream&)>& visit)
{
  ArchiveStream stream;
  if (!stream.open(path, error))
  {
    return false;
  }
  char header[512];
  bool any = false;
  for (;;)
  {
    std::string readError;
    if (!stream.read(header, 512, readError))
    {
      if (any)
      {
        return true; // archives may end without the two zero blocks
      }
      error = "not a tar archive of an InVesalius project (" + readError + ")";
      return false;
    }
    if (header[0] == '\0')
    {
      return any || (error = "the archive is empty", false);
    }
    if (std::memcmp(header + 257, "ustar", 5) != 0)
    {
      error = "not a tar archive of an InVesalius project (no ustar header)";
      return false;
    }
    const std::string sizeText(header + 124, strnlen(header + 124, 12));
    std::uint64_t size = 0;
    const char* first = sizeText.data();
    while (first < sizeText.data() + sizeText.size() && *first == ' ')
    {
      ++first;
    }
    const auto parsed = std::from_chars(first, sizeText.data() + sizeText.size(), size, 8);
    if (parsed.ec != std::errc())
    {
      error = "a tar header has an unreadable size field";
      return false;
    }
    std::string name(header, strnlen(header, 100));
    const auto slash = name.find_last_of('/');
    name = slash == std::string::npos ? name : name.substr(slash + 1);
    const char type = header[156];
    any = true;
    const std::uint64_t padded = (size + 511) / 512 * 512;
    if (type == '0' || type == '\0')
    {
      bool stop = false;
      const std::uint64_t before = size;
      if (!visit(name, size, stream))
      {
        if (!error.empty())
        {
          return false;
        }
        stop = true;
      }
      if (stop)
      {
        return true;
      }
      if (!stream.read(nullptr, static_cast<std::size_t>(padded - before), error))
      {
        return false;
      }
    }
    else if (!stream.read(nullptr, static_cast<std::size_t>(padded), error))
    {
      return false;
    }
  }
}

/// The text after <key>key</key> up to the end of its value element.
std::string plistValue(const std::string& plist, const std::string& key)
{
  const std::string tag = "<key>" + key + "</key>";
  const auto k = plist.find(tag);
  if (k == std::string::npos)
  {
    return "";
  }
  const auto open = plist.find('<', k + tag.size());
  if (open == std::string::npos)
  {
    return "";
  }
  const auto nameEnd = plist.find_first_of(" >/", open + 1);
  if (nameEnd == std::string::npos)
  {
    return "";
  }
  const std::string element = plist.substr(open + 1, nameEnd - open - 1);
  if (plist.compare(nameEnd, 2, "/>") == 0)
  {
    return plist.substr(open, nameEnd + 2 - open);
  }
  const auto close = plist.find("</" + element + ">", open);
  return close == std::string::npos ? "" : plist.substr(open, close + element.size() + 3 - open);
}

/// Numbers inside <integer>/<real> elements of a value, read without the
/// C locale (a decimal-comma locale must not change "0.957").
std::vector<double> plistNumbers(const std::string& value, bool& ok)
{
  std::vector<double> numbers;
  ok = true;
  std::size_t at = 0;
  while ((at = value.find('<', at)) != std::string::npos)
  {
    const bool integer = value.compare(at, 9, "<integer>") == 0;
    const bool real = value.compare(at, 6, "<real>") == 0;
    if (!integer && !real)
    {
      ++at;
      continue;
    }
    const std::size_t begin = value.find('>', at) + 1;
    const std::size_t end = value.find('<', begin);
    if (end == std::string::npos)
    {
      ok = false;
      break;
    }
    double v = 0.0;
    const auto r = std::from_chars(value.data() + begin, value.data() + end, v);
    if (r.ec != std::errc() || r.ptr != value.data() + end)
    {
      ok = false;
    }
    numbers.push_back(v);
    at = end;
  }
  return numbers;
}

std::string plistString(const std::string& value)
{
  const auto open = value.find("<string>");
  const auto close = value.find("</string>");
  return open == std::string::npos || close == std::string::npos || close < open
           ? ""
           : value.substr(open + 8, close - open - 8);
}

bool parsePlist(const std::string& plist, Volume& v, std::string& voxelMember,
  std::uint64_t& bytes, std::string& error)
{
  const std::string matrix = plistValue(plist, "matrix");
  if (matrix.empty())
  {
    error = "main.plist has no 'matrix' entry";
    return false;
  }
  const std::string dtype = plistString(plistValue(matrix, "dtype"));
  if (dtype != "int16")
  {
    error = "main.plist: matrix dtype is '" + dtype + "' (this reader takes int16, as InVesalius writes)";
    return false;
  }
  voxelMember = plistString(plistValue(matrix, "filename"));
  if (voxelMember.empty())
  {
    error = "main.plist: matrix has no filename";
    return false;
  }
  bool ok = true;
  const auto shape = plistNumbers(plistValue(matrix, "shape"), ok);
  if (!ok || shape.size() != 3)
  {
    error = "main.plist: matrix shape must be three integers (z, y, x), got " +
            std::to_string(shape.size()) + (ok ? "" : " (unreadable)");
    return false;
  }
  bytes = 2;
  for (int a = 0; a < 3; ++a)
  {
    const double n = shape[2 - a];
    if (!(n >= 1.0 && n <= 65535.0 && std::floor(n) == n))
    {
      char text[64];
      std::snprintf(text, sizeof(text), "%g", n);
      error = std::string("main.plist: matrix shape entry ") + "zyx"[2 - a] + " = " + text +
              " (each must be a whole number from 1 to 65535)";
      return false;
    }
    v.dims[a] = static_cast<int>(n);
    bytes *= static_cast<std::uint64_t>(n);
  }
  const auto spacing = plistNumbers(plistValue(plist, "spacing"), ok);
  if (!ok || spacing.size() != 3)
  {
    error = "main.plist: spacing must be three numbers, got " + std::to_string(spacing.size()) +
            (ok ? "" : " (unreadable)");
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    if (!(std::isfinite(spacing[a]) && spacing[a] > 0.0))
    {
      char text[64];
      std::snprintf(text, sizeof(text), "%g", spacing[a]);
      error = std::string("main.plist: spacing entry ") + std::to_string(a) + " = " + text +
              " (each must be a positive number)";
      return false;
    }
    v.spacing[a] = spacing[a];
  }
  return true;
}

} // namespace

bool looksLikeProject(const std::string& path)
{
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
  {
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  char head[512] = {};
  in.read(head, sizeof(head));
  const auto got = in.gcount();
  const auto* u = reinterpret_cast<const unsigned char*>(head);
  return (got >= 2 && u[0] == 0x1f && u[1] == 0x8b) ||
         (got >= 262 && std::memcmp(head + 257, "ustar", 5) == 0);
}

bool readProject(const std::string& path, Volume& volume, std::string& error)
{
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
  {
    error = "it is a directory, not an InVesalius project file";
    return false;
  }
  if (!std::filesystem::is_regular_file(path, ec))
  {
    error = std::filesystem::exists(path, ec) ? "it is not a regular file" : "no such file";
    return false;
  }
  try
  {
    // Pass 1: main.plist.
    std::string plist;
    bool found = false;
    if (!forEachMember(path, error,
          [&](const std::string& name, std::uint64_t size, ArchiveStream& s)
          {
            if (name != "main.plist")
            {
              return s.read(nullptr, static_cast<std::size_t>(size), error);
            }
            if (size > MaximumPlistBytes)
            {
              error = "main.plist is " + std::to_string(size) + " bytes (more than 16 MB)";
              return false;
            }
            plist.resize(static_cast<std::size_t>(size));
            found = s.read(plist.data(), plist.size(), error);
            return false; // stop: found (or error set)
          }))
    {
      return false;
    }
    if (!error.empty())
    {
      return false;
    }
    if (!found)
    {
      error = "the archive has no main.plist";
      return false;
    }
    Volume v;
    std::string member;
    std::uint64_t bytes = 0;
    if (!parsePlist(plist, v, member, bytes, error))
    {
      return false;
    }
    // Pass 2: only the voxel member, whose size the shape fixes.
    found = false;
    if (!forEachMember(path, error,
          [&](const std::string& name, std::uint64_t size, ArchiveStream& s)
          {
            if (name != member)
            {
              return s.read(nullptr, static_cast<std::size_t>(size), error);
            }
            if (size != bytes)
            {
              error = member + " holds " + std::to_string(size) + " bytes, but the shape " +
                      std::to_string(v.dims[2]) + " x " + std::to_string(v.dims[1]) + " x " +
                      std::to_string(v.dims[0]) + " of int16 needs " + std::to_string(bytes);
              return false;
            }
            v.voxels.resize(static_cast<std::size_t>(bytes));
            found = s.read(v.voxels.data(), v.voxels.size(), error);
            return false;
          }))
    {
      return false;
    }
    if (!error.empty())
    {
      return false;
    }
    if (!found)
    {
      error = "the archive has no member '" + member + "' (named by main.plist)";
      return false;
    }
    volume = std::move(v);
    return true;
  }
  catch (const std::exception& e)
  {
    error = std::string("reading failed: ") + e.what();
    return false;
  }
}

} // namespace inv3
} // namespace gve
