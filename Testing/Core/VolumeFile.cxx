// SPDX-License-Identifier: BSD-3-Clause
#include "VolumeFile.h"

#include <zlib.h>

#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace gve::testing
{
namespace
{

std::string trim(const std::string& s)
{
  const auto b = s.find_first_not_of(" \t\r");
  const auto e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

std::string directoryOf(const std::string& path)
{
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? "" : path.substr(0, slash + 1);
}

std::size_t bytesPerValue(const std::string& type)
{
  if (type == "uint8")
    return 1;
  if (type == "int16" || type == "uint16")
    return 2;
  if (type == "float32")
    return 4;
  throw std::runtime_error("unsupported type " + type);
}

std::vector<unsigned char> readAll(std::istream& in)
{
  return std::vector<unsigned char>(std::istreambuf_iterator<char>(in), {});
}

VolumeFile readMeta(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw std::runtime_error("cannot open " + path);
  std::map<std::string, std::string> header;
  std::string line;
  while (std::getline(in, line))
  {
    const auto eq = line.find('=');
    if (eq == std::string::npos)
      continue;
    const std::string key = trim(line.substr(0, eq)), value = trim(line.substr(eq + 1));
    header[key] = value;
    if (key == "ElementDataFile")
      break;
  }
  VolumeFile v;
  std::istringstream(header["DimSize"]) >> v.dims[0] >> v.dims[1] >> v.dims[2];
  if (header.count("ElementSpacing"))
    std::istringstream(header["ElementSpacing"]) >> v.spacing[0] >> v.spacing[1] >> v.spacing[2];
  const std::map<std::string, std::string> types = { { "MET_UCHAR", "uint8" },
    { "MET_SHORT", "int16" }, { "MET_USHORT", "uint16" }, { "MET_FLOAT", "float32" } };
  v.type = types.at(header.at("ElementType"));
  const std::size_t size =
    static_cast<std::size_t>(v.dims[0]) * v.dims[1] * v.dims[2] * bytesPerValue(v.type);
  std::vector<unsigned char> payload;
  if (header["ElementDataFile"] == "LOCAL")
  {
    payload = readAll(in);
  }
  else
  {
    std::ifstream data(directoryOf(path) + header["ElementDataFile"], std::ios::binary);
    payload = readAll(data);
  }
  if (header["CompressedData"] == "True")
  {
    v.bytes.resize(size);
    uLongf outSize = static_cast<uLongf>(size);
    if (uncompress(v.bytes.data(), &outSize, payload.data(), static_cast<uLong>(payload.size())) !=
          Z_OK ||
        outSize != size)
      throw std::runtime_error("bad zlib data in " + path);
  }
  else
  {
    payload.resize(size);
    v.bytes = std::move(payload);
  }
  return v;
}

VolumeFile readNrrd(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error("cannot open " + path);
  std::map<std::string, std::string> header;
  std::string line;
  while (std::getline(in, line))
  {
    const auto colon = line.find(':');
    if (line.empty() || line[0] == '#' || colon == std::string::npos)
      continue;
    header[trim(line.substr(0, colon))] = trim(line.substr(colon + 1));
  }
  VolumeFile v;
  std::istringstream(header["sizes"]) >> v.dims[0] >> v.dims[1] >> v.dims[2];
  if (header.count("spacings"))
    std::istringstream(header["spacings"]) >> v.spacing[0] >> v.spacing[1] >> v.spacing[2];
  const std::map<std::string, std::string> types = { { "uint8", "uint8" },
    { "unsigned char", "uint8" }, { "uchar", "uint8" }, { "short", "int16" }, { "int16", "int16" },
    { "ushort", "uint16" }, { "uint16", "uint16" }, { "float", "float32" } };
  v.type = types.at(header.at("type"));
  const std::string file = header.count("data file") ? header["data file"] : header["datafile"];
  std::ifstream data(directoryOf(path) + file, std::ios::binary);
  v.bytes = readAll(data);
  v.bytes.resize(
    static_cast<std::size_t>(v.dims[0]) * v.dims[1] * v.dims[2] * bytesPerValue(v.type));
  return v;
}

} // namespace

VolumeFile readVolumeFile(const std::string& path)
{
  const auto dot = path.find_last_of('.');
  const std::string ext = dot == std::string::npos ? "" : path.substr(dot);
  if (ext == ".mha" || ext == ".mhd")
    return readMeta(path);
  if (ext == ".nhdr")
    return readNrrd(path);
  throw std::runtime_error("unknown volume format: " + path);
}

} // namespace gve::testing
