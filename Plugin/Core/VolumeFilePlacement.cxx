// SPDX-License-Identifier: BSD-3-Clause
#include "VolumeFilePlacement.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace gve
{
namespace
{

std::string lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string trim(const std::string& s)
{
  const auto b = s.find_first_not_of(" \t\r");
  const auto e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

bool endsWith(const std::string& s, const std::string& tail)
{
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

/// The header's lines as key -> value. A header longer than this is not a
/// header (a data file read as text): reading stops there.
constexpr std::size_t MaxHeaderBytes = 1 << 20;

std::string readHeaderLines(
  const std::string& path, bool nrrd, std::map<std::string, std::string>& fields)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    return "cannot open " + path;
  }
  std::string line;
  std::size_t bytes = 0;
  bool first = true;
  while (std::getline(in, line))
  {
    bytes += line.size() + 1;
    if (bytes > MaxHeaderBytes)
    {
      return "no end of the header in the first MB of " + path;
    }
    if (!line.empty() && line.back() == '\r')
    {
      line.pop_back();
    }
    if (nrrd && first)
    {
      first = false;
      if (line.rfind("NRRD000", 0) != 0)
      {
        return path + " does not start with a NRRD magic line";
      }
      continue;
    }
    if (nrrd && line.empty())
    {
      break; // the attached data follows
    }
    if (line.empty() || line[0] == '#')
    {
      continue;
    }
    if (nrrd)
    {
      if (line.find(":=") != std::string::npos)
      {
        continue; // a key/value pair, not a field
      }
      const auto colon = line.find(": ");
      if (colon != std::string::npos)
      {
        fields[lower(trim(line.substr(0, colon)))] = trim(line.substr(colon + 2));
      }
      continue;
    }
    const auto equals = line.find('=');
    if (equals != std::string::npos)
    {
      const std::string key = lower(trim(line.substr(0, equals)));
      fields[key] = trim(line.substr(equals + 1));
      if (key == "elementdatafile")
      {
        break; // the data follows (or is another file)
      }
    }
  }
  return "";
}

bool parseNumbers(const std::string& text, std::vector<double>& out)
{
  std::string s = text;
  std::replace_if(
    s.begin(), s.end(), [](char c) { return c == '(' || c == ')' || c == ','; }, ' ');
  std::istringstream in(s);
  out.clear();
  std::string word;
  while (in >> word)
  {
    char* end = nullptr;
    const double v = std::strtod(word.c_str(), &end);
    if (end == word.c_str() || *end != '\0' || !std::isfinite(v))
    {
      return false;
    }
    out.push_back(v);
  }
  return true;
}

/// Splits "(a,b,c) (d,e,f) none" into its vectors; "none" gives an empty one.
bool parseVectors(const std::string& text, std::vector<std::vector<double>>& out)
{
  out.clear();
  std::size_t i = 0;
  while (i < text.size())
  {
    if (std::isspace(static_cast<unsigned char>(text[i])))
    {
      ++i;
      continue;
    }
    if (text.compare(i, 4, "none") == 0)
    {
      out.emplace_back();
      i += 4;
      continue;
    }
    if (text[i] != '(')
    {
      return false;
    }
    const auto close = text.find(')', i);
    if (close == std::string::npos)
    {
      return false;
    }
    std::vector<double> v;
    if (!parseNumbers(text.substr(i + 1, close - i - 1), v))
    {
      return false;
    }
    out.push_back(v);
    i = close + 1;
  }
  return true;
}

/// What a space's coordinates are negated by to become LPS; false for a
/// space that is not anatomical (ITK would place it as written, which is
/// a guess about the scanner's frame, not the patient's).
bool toLps(const std::string& space, std::array<double, 3>& sign)
{
  const std::string s = lower(space);
  if (s == "left-posterior-superior" || s == "lps" || s == "left-posterior-superior-time" ||
      s == "lpst")
  {
    sign = { { 1, 1, 1 } };
    return true;
  }
  if (s == "right-anterior-superior" || s == "ras" || s == "right-anterior-superior-time" ||
      s == "rast")
  {
    sign = { { -1, -1, 1 } };
    return true;
  }
  if (s == "left-anterior-superior" || s == "las" || s == "left-anterior-superior-time" ||
      s == "last")
  {
    // As ITK 5.2's NrrdImageIO reads it, which 3D Slicer uses: it negates x
    // (the name says only y differs from LPS; pv.Orientation checks ITK).
    sign = { { -1, 1, 1 } };
    return true;
  }
  return false;
}

/// The file's sizes (field `key`): 1 to 3 positive whole numbers.
std::string readSizes(std::map<std::string, std::string>& f, const std::string& key,
  const std::string& path, VolumeFilePlacement& p)
{
  std::vector<double> sizes;
  if (!f.count(key) || !parseNumbers(f[key], sizes) || sizes.empty() || sizes.size() > 3)
  {
    return path + " states no " + key + " of 1 to 3 axes";
  }
  for (double s : sizes)
  {
    if (s < 1 || s != std::floor(s) || s > 1e9)
    {
      return path + ": a size in " + key + " is not a positive whole number";
    }
    p.sizes.push_back(static_cast<int>(s));
  }
  p.spacing.assign(p.sizes.size(), 1.0);
  return "";
}

std::string readNrrd(const std::string& path, VolumeFilePlacement& p)
{
  std::map<std::string, std::string> f;
  std::string error = readHeaderLines(path, true, f);
  if (!error.empty())
  {
    return error;
  }
  error = readSizes(f, "sizes", path, p);
  if (!error.empty())
  {
    return error;
  }
  const std::size_t axes = p.sizes.size();
  p.space = f.count("space") ? f["space"] : "";
  const std::string space = lower(p.space);
  p.rowsReversed = space == "left-anterior-superior" || space == "las" || space == "3d-left-handed";
  if (!f.count("space directions"))
  {
    // Spacings alone, or nothing: ParaView's reading is the file's.
    std::vector<double> spacings;
    if (f.count("spacings") && parseNumbers(f["spacings"], spacings) && spacings.size() == axes)
    {
      p.spacing = spacings;
    }
    return "";
  }
  std::array<double, 3> sign{ { 1, 1, 1 } };
  // A "space dimension" without a named space is a frame of its own, which
  // ITK reads as written.
  const bool ownFrame = p.space.empty() && f.count("space dimension");
  if (!ownFrame && !toLps(p.space, sign))
  {
    return path + " is in space '" + (p.space.empty() ? "(none named)" : p.space) +
           "', not a patient space (LPS, RAS, LAS): its orientation cannot be carried";
  }
  std::vector<std::vector<double>> directions;
  if (!parseVectors(f["space directions"], directions) || directions.size() != axes)
  {
    return path + ": 'space directions' does not give one vector per axis";
  }
  p.direction.fill(0.0);
  for (std::size_t a = 0; a < axes; ++a)
  {
    const auto& v = directions[a];
    if (v.size() != 3)
    {
      return path + ": axis " + std::to_string(a) + " is not a 3D spatial axis";
    }
    const double length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (!(length > 0))
    {
      return path + ": axis " + std::to_string(a) + " has a zero direction";
    }
    p.spacing[a] = length;
    for (int r = 0; r < 3; ++r)
    {
      p.direction[3 * r + a] = sign[r] * v[r] / length;
    }
  }
  // Fewer than 3 axes: the missing directions complete a right-handed frame.
  if (axes < 3)
  {
    return path + " has " + std::to_string(axes) +
           " axes in a 3D space: its orientation cannot be carried";
  }
  std::vector<double> origin;
  if (f.count("space origin"))
  {
    std::vector<std::vector<double>> o;
    if (!parseVectors(f["space origin"], o) || o.size() != 1 || o[0].size() != 3)
    {
      return path + ": 'space origin' is not one 3D vector";
    }
    origin = o[0];
  }
  else
  {
    origin = { 0, 0, 0 };
  }
  for (int r = 0; r < 3; ++r)
  {
    p.statedOrigin[r] = origin[r];
    p.origin[r] = sign[r] * origin[r];
  }
  p.stated = true;
  return "";
}

std::string readMetaImage(const std::string& path, VolumeFilePlacement& p)
{
  std::map<std::string, std::string> f;
  std::string error = readHeaderLines(path, false, f);
  if (!error.empty())
  {
    return error;
  }
  error = readSizes(f, "dimsize", path, p);
  if (!error.empty())
  {
    return error;
  }
  const std::size_t axes = p.sizes.size();
  std::vector<double> spacing;
  const std::string spacingKey = f.count("elementspacing") ? "elementspacing" : "elementsize";
  if (f.count(spacingKey) && parseNumbers(f[spacingKey], spacing) && spacing.size() == axes)
  {
    p.spacing = spacing;
  }
  std::vector<double> origin;
  for (const char* key : { "offset", "origin", "position" })
  {
    if (f.count(key) && parseNumbers(f[key], origin) && origin.size() == axes)
    {
      break;
    }
    origin.clear();
  }
  for (std::size_t r = 0; r < 3; ++r)
  {
    p.origin[r] = p.statedOrigin[r] = r < origin.size() ? origin[r] : 0.0;
  }
  std::vector<double> matrix;
  for (const char* key : { "transformmatrix", "rotation", "orientation" })
  {
    if (f.count(key) && parseNumbers(f[key], matrix))
    {
      break;
    }
    matrix.clear();
  }
  if (matrix.empty())
  {
    return "";
  }
  if (matrix.size() != axes * axes || axes != 3)
  {
    return path + ": TransformMatrix does not have " + std::to_string(axes * axes) + " numbers";
  }
  // One axis' direction after another (ITK's MetaImageIO reads it so).
  for (std::size_t a = 0; a < 3; ++a)
  {
    for (std::size_t r = 0; r < 3; ++r)
    {
      p.direction[3 * r + a] = matrix[3 * a + r];
    }
  }
  p.stated = true;
  return "";
}

bool close(double a, double b)
{
  return std::abs(a - b) <= 1e-6 * std::max({ 1.0, std::abs(a), std::abs(b) });
}

} // namespace

std::string readVolumeFilePlacement(const std::string& path, VolumeFilePlacement& placement)
{
  placement = VolumeFilePlacement();
  const std::string name = lower(path);
  if (endsWith(name, ".nrrd") || endsWith(name, ".nhdr"))
  {
    return readNrrd(path, placement);
  }
  if (endsWith(name, ".mha") || endsWith(name, ".mhd"))
  {
    return readMetaImage(path, placement);
  }
  return path + " is not a NRRD or MetaImage file: the plugin reads orientation from those only";
}

bool placementDiffersFromShown(const VolumeFilePlacement& p)
{
  if (p.rowsReversed)
  {
    return true;
  }
  const auto one = std::find(p.sizes.begin(), p.sizes.end(), 1);
  if (std::any_of(one, p.sizes.end(), [](int s) { return s > 1; }))
  {
    return true; // ParaView drops a one-voxel axis and moves the later ones down
  }
  for (int r = 0; r < 3; ++r)
  {
    if (!close(p.origin[r], p.statedOrigin[r]))
    {
      return true;
    }
    for (int c = 0; c < 3; ++c)
    {
      if (!close(p.direction[3 * r + c], r == c ? 1.0 : 0.0))
      {
        return true;
      }
    }
  }
  return false;
}

std::string placeLikeFile(const VolumeFilePlacement& p, LabelMap& map)
{
  // ParaView's readers keep the axes of more than one voxel, in order, with
  // their lengths as spacing and the origin as the file writes it.
  std::vector<int> fileAxes;
  for (std::size_t a = 0; a < p.sizes.size(); ++a)
  {
    if (p.sizes[a] > 1)
    {
      fileAxes.push_back(static_cast<int>(a));
    }
  }
  std::vector<int> shownAxes;
  for (int a = 0; a < 3; ++a)
  {
    if (map.dims[a] > 1)
    {
      shownAxes.push_back(a);
    }
  }
  const std::string changed =
    "the volume Histogram Hierarchy read is not the file's grid as ParaView reads it";
  if (fileAxes.size() != shownAxes.size())
  {
    return changed + " (another number of axes)";
  }
  for (std::size_t i = 0; i < fileAxes.size(); ++i)
  {
    if (p.sizes[fileAxes[i]] != map.dims[shownAxes[i]])
    {
      return changed + " (another size: cropped or resampled)";
    }
    if (!close(p.spacing[fileAxes[i]], map.spacing[shownAxes[i]]))
    {
      return changed + " (another spacing)";
    }
  }
  for (int r = 0; r < 3; ++r)
  {
    if (!close(p.statedOrigin[r], map.origin[r]))
    {
      return changed + " (another origin: cropped or moved)";
    }
    for (int c = 0; c < 3; ++c)
    {
      if (!close(map.direction[3 * r + c], r == c ? 1.0 : 0.0))
      {
        return changed + " (it is rotated)";
      }
    }
  }
  if (p.rowsReversed)
  {
    // Put the rows back in the file's order, slice by slice.
    const std::size_t nx = static_cast<std::size_t>(map.dims[0]);
    const int ny = map.dims[1];
    for (int z = 0; z < map.dims[2]; ++z)
    {
      auto* slice = map.labels.data() + static_cast<std::size_t>(z) * ny * nx;
      for (int y = 0; y < ny / 2; ++y)
      {
        std::swap_ranges(slice + y * nx, slice + (y + 1) * nx, slice + (ny - 1 - y) * nx);
      }
    }
  }
  // Otherwise the voxels keep their order: only the header changes.
  for (std::size_t a = 0; a < 3; ++a)
  {
    map.dims[a] = a < p.sizes.size() ? p.sizes[a] : 1;
    map.spacing[a] = a < p.spacing.size() ? p.spacing[a] : 1.0;
  }
  map.origin = p.origin;
  map.direction = p.direction;
  return "";
}

} // namespace gve
