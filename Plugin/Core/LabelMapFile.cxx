// SPDX-License-Identifier: BSD-3-Clause
#include "LabelMapFile.h"

#include <cerrno>
#include <cstring>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <zlib.h>

namespace gve
{
namespace
{

/// The shortest of %.15g..%.17g that reads back as v (0.9570312, not
/// 0.95703119999999997), or the given digits.
std::string number(double v, int digits = 0)
{
  char buffer[40];
  for (int d = digits > 0 ? digits : 15; d <= 17; ++d)
  {
    std::snprintf(buffer, sizeof buffer, "%.*g", d, v);
    if (digits > 0 || std::strtod(buffer, nullptr) == v)
    {
      break;
    }
  }
  return buffer;
}

std::string colour(const std::array<double, 3>& c, const char* separator)
{
  return number(c[0], 6) + separator + number(c[1], 6) + separator + number(c[2], 6);
}

/// A segment name as one header line can carry it.
std::string oneLine(const std::string& s)
{
  std::string out;
  for (char c : s)
  {
    out += (c == '\n' || c == '\r') ? ' ' : c;
  }
  return out;
}

std::string jsonString(const std::string& s)
{
  std::string out = "\"";
  for (char c : s)
  {
    if (c == '"' || c == '\\')
    {
      out += '\\';
      out += c;
    }
    else if (static_cast<unsigned char>(c) < 0x20)
    {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
      out += buffer;
    }
    else
    {
      out += c;
    }
  }
  return out + "\"";
}

/// Labels [first, first + count) as bytes or as little-endian shorts
/// (whatever the host).
void encodeLabels(const std::vector<std::int16_t>& labels, std::size_t first, std::size_t count,
  bool bytes, std::vector<unsigned char>& b)
{
  b.resize(bytes ? count : 2 * count);
  for (std::size_t v = 0; v < count; ++v)
  {
    const auto u = static_cast<std::uint16_t>(labels[first + v]);
    if (bytes)
    {
      b[v] = static_cast<unsigned char>(u);
    }
    else
    {
      b[2 * v] = static_cast<unsigned char>(u & 0xff);
      b[2 * v + 1] = static_cast<unsigned char>(u >> 8);
    }
  }
}

/// The labels through zlib as one gzip stream, a slab at a time (the
/// compressed copy never needs the whole volume twice in memory).
std::string writeGzipLabels(
  std::ofstream& out, const std::string& path, const std::vector<std::int16_t>& labels, bool bytes)
{
  z_stream z{};
  // 15 + 16: a gzip header and trailer around the deflate data, which
  // NRRD's "encoding: gzip" means (teem and ITK read it with gzread).
  // Level 1: on the Cranium's labels (7.1 MB raw) zlib took 0.019 s for
  // 0.49 MB, its default level 6 0.072 s for 0.34 MB (3.8x the time for a
  // 1.4x smaller file; the engine CT alike: 0.018 s / 0.37 MB against
  // 0.050 s / 0.25 MB), and an export of a 512^3 volume would wait ~1 s more.
  if (deflateInit2(&z, 1, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK)
  {
    return "zlib could not start compressing '" + path + "'";
  }
  const std::size_t slab = 1 << 20;
  std::vector<unsigned char> in;
  std::vector<unsigned char> buffer(1 << 18);
  std::string error;
  for (std::size_t first = 0; error.empty() && first <= labels.size(); first += slab)
  {
    const std::size_t count = std::min(slab, labels.size() - std::min(first, labels.size()));
    const bool last = first + count >= labels.size();
    encodeLabels(labels, first, count, bytes, in);
    z.next_in = in.data();
    z.avail_in = static_cast<uInt>(in.size());
    int status = Z_OK;
    do
    {
      z.next_out = buffer.data();
      z.avail_out = static_cast<uInt>(buffer.size());
      status = deflate(&z, last ? Z_FINISH : Z_NO_FLUSH);
      if (status == Z_STREAM_ERROR)
      {
        error = "zlib failed while compressing '" + path + "'";
        break;
      }
      out.write(reinterpret_cast<const char*>(buffer.data()),
        static_cast<std::streamsize>(buffer.size() - z.avail_out));
    } while (z.avail_out == 0);
    if (last)
    {
      if (error.empty() && status != Z_STREAM_END)
      {
        error = "zlib did not finish compressing '" + path + "'";
      }
      break;
    }
  }
  deflateEnd(&z);
  return error;
}

/// A text header, then the labels as bytes or as little-endian shorts,
/// raw or as a gzip stream: the NRRD and MetaImage label maps' layout.
std::string writeHeaderAndLabels(const std::string& path, const std::string& header,
  const std::vector<std::int16_t>& labels, bool bytes, bool gzip = false)
{
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out)
  {
    return "cannot open '" + path + "' for writing: " + std::strerror(errno);
  }
  out.write(header.data(), static_cast<std::streamsize>(header.size()));
  if (gzip)
  {
    const std::string error = writeGzipLabels(out, path, labels, bytes);
    if (!error.empty())
    {
      return error;
    }
  }
  else
  {
    std::vector<unsigned char> b;
    encodeLabels(labels, 0, labels.size(), bytes, b);
    out.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
  }
  out.close();
  return out ? std::string() : "writing '" + path + "' failed (disk full?)";
}

} // namespace

std::vector<std::array<int, 6>> labelExtents(const LabelMap& map, int labelCount)
{
  std::vector<std::array<int, 6>> boxes(static_cast<std::size_t>(std::max(0, labelCount)) + 1,
    std::array<int, 6>{ { 0, -1, 0, -1, 0, -1 } });
  std::vector<bool> seen(boxes.size(), false);
  std::size_t v = 0;
  for (int k = 0; k < map.dims[2]; ++k)
  {
    for (int j = 0; j < map.dims[1]; ++j)
    {
      for (int i = 0; i < map.dims[0]; ++i, ++v)
      {
        const int l = map.labels[v];
        if (l <= 0 || l > labelCount)
        {
          continue;
        }
        auto& b = boxes[static_cast<std::size_t>(l)];
        const int ijk[3] = { i, j, k };
        for (int a = 0; a < 3; ++a)
        {
          b[2 * a] = seen[l] ? std::min(b[2 * a], ijk[a]) : ijk[a];
          b[2 * a + 1] = seen[l] ? std::max(b[2 * a + 1], ijk[a]) : ijk[a];
        }
        seen[l] = true;
      }
    }
  }
  return boxes;
}

unsigned long long minimumLabelMapBytes(const LabelMap& map, NrrdEncoding encoding, bool shorts)
{
  if (encoding == NrrdEncoding::Gzip)
  {
    return 18; // a gzip stream's header (10 bytes) and trailer (8)
  }
  return static_cast<unsigned long long>(map.labels.size()) * (shorts ? 2ULL : 1ULL);
}

std::string writeNrrdLabelMap(const std::string& path, const LabelMap& map,
  const std::vector<Segment>& segments, bool slicerFields, NrrdEncoding encoding)
{
  const bool gzip = encoding == NrrdEncoding::Gzip;
  const std::size_t voxels = static_cast<std::size_t>(map.dims[0]) * map.dims[1] * map.dims[2];
  if (voxels == 0 || map.labels.size() != voxels)
  {
    return "the label map has no voxels";
  }
  const bool bytes = std::all_of(
    map.labels.begin(), map.labels.end(), [](std::int16_t l) { return l >= 0 && l <= 255; });
  std::ostringstream h;
  h << "NRRD0004\n# Graph Volume Explorer label map\n";
  if (!map.note.empty())
  {
    h << "# " << oneLine(map.note) << "\n";
  }
  h << "type: " << (bytes ? "unsigned char" : "short") << "\n";
  h << "dimension: 3\nspace: left-posterior-superior\n";
  h << "sizes: " << map.dims[0] << " " << map.dims[1] << " " << map.dims[2] << "\n";
  h << "space directions:";
  for (int c = 0; c < 3; ++c)
  {
    // Column c of direction, scaled by the spacing: the step of index c.
    h << " (" << number(map.direction[c] * map.spacing[c]) << ","
      << number(map.direction[3 + c] * map.spacing[c]) << ","
      << number(map.direction[6 + c] * map.spacing[c]) << ")";
  }
  h << "\nkinds: domain domain domain\nendian: little\nencoding: " << (gzip ? "gzip" : "raw")
    << "\n";
  h << "space origin: (" << number(map.origin[0]) << "," << number(map.origin[1]) << ","
    << number(map.origin[2]) << ")\n";
  if (slicerFields)
  {
    h << "Segmentation_MasterRepresentation:=Binary labelmap\n";
    h << "Segmentation_ContainedRepresentationNames:=Binary labelmap|\n";
    h << "Segmentation_ReferenceImageExtentOffset:=0 0 0\n";
    for (std::size_t s = 0; s < segments.size(); ++s)
    {
      const Segment& g = segments[s];
      const std::string p = "Segment" + std::to_string(s) + "_";
      h << p << "Color:=" << colour(g.color, " ") << "\n";
      h << p << "ColorAutoGenerated:=0\n";
      h << p << "Extent:=" << g.extent[0] << " " << g.extent[1] << " " << g.extent[2] << " "
        << g.extent[3] << " " << g.extent[4] << " " << g.extent[5] << "\n";
      h << p << "ID:=Segment_" << g.label << "\n";
      h << p << "LabelValue:=" << g.label << "\n";
      h << p << "Layer:=0\n";
      h << p << "Name:=" << oneLine(g.name) << "\n";
      h << p << "NameAutoGenerated:=0\n";
      h << p << "Tags:=Segmentation.Status:inprogress|\n";
    }
  }
  h << "\n";
  return writeHeaderAndLabels(path, h.str(), map.labels, bytes, gzip);
}

std::string writeMetaImageLabelMap(const std::string& path, const LabelMap& map)
{
  const std::size_t voxels = static_cast<std::size_t>(map.dims[0]) * map.dims[1] * map.dims[2];
  if (voxels == 0 || map.labels.size() != voxels)
  {
    return "the label map has no voxels";
  }
  std::ostringstream h;
  h << "ObjectType = Image\n";
  if (!map.note.empty())
  {
    h << "Comment = " << oneLine(map.note) << "\n";
  }
  h << "NDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
    << "CompressedData = False\nTransformMatrix =";
  for (int axis = 0; axis < 3; ++axis)
  {
    // Column `axis` of the direction: where that index steps in space.
    for (int row = 0; row < 3; ++row)
    {
      h << " " << number(map.direction[3 * row + axis]);
    }
  }
  h << "\nOffset = " << number(map.origin[0]) << " " << number(map.origin[1]) << " "
    << number(map.origin[2]) << "\nElementSpacing = " << number(map.spacing[0]) << " "
    << number(map.spacing[1]) << " " << number(map.spacing[2]) << "\nDimSize = " << map.dims[0]
    << " " << map.dims[1] << " " << map.dims[2]
    << "\nElementType = MET_SHORT\nElementDataFile = LOCAL\n";
  return writeHeaderAndLabels(path, h.str(), map.labels, false);
}

std::string writeSegmentsJson(const std::string& path, const std::vector<Segment>& segments)
{
  std::ofstream out(path, std::ios::trunc);
  if (!out)
  {
    return "cannot open '" + path + "' for writing: " + std::strerror(errno);
  }
  out << "{\n  \"format\": \"graph-volume-explorer-segments\",\n  \"version\": 1,\n"
      << "  \"background\": 0,\n  \"segments\": [";
  for (std::size_t s = 0; s < segments.size(); ++s)
  {
    const Segment& g = segments[s];
    out << (s ? ",\n" : "\n") << "    {\"label\": " << g.label
        << ", \"name\": " << jsonString(g.name) << ", \"color\": [" << colour(g.color, ", ")
        << "], \"extent\": [" << g.extent[0] << ", " << g.extent[1] << ", " << g.extent[2] << ", "
        << g.extent[3] << ", " << g.extent[4] << ", " << g.extent[5] << "]}";
  }
  out << "\n  ]\n}\n";
  out.close();
  return out ? std::string() : "writing '" + path + "' failed (disk full?)";
}

} // namespace gve
