// SPDX-License-Identifier: BSD-3-Clause
// Reading InVesalius .inv3 projects (private to the reader module): a tar
// archive, gzip-compressed or plain, holding main.plist (XML plist: dtype,
// shape z y x, spacing) and the raw little-endian int16 voxels it names.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace gve
{
namespace inv3
{

struct Volume
{
  int dims[3] = { 0, 0, 0 }; ///< x, y, z
  double spacing[3] = { 1, 1, 1 };
  std::vector<char> voxels; ///< int16 little-endian, x fastest
};

/// Reads path into volume; on failure returns false with error naming the
/// cause (the field, the member, the size) and leaves volume untouched.
/// Streams the archive twice (main.plist, then only the voxel member, whose
/// size must equal what the declared shape needs), so neither a bad file
/// nor a compression bomb is ever inflated into memory.
bool readProject(const std::string& path, Volume& volume, std::string& error);

/// Whether the file starts like an .inv3 (gzip magic, or a ustar tar header).
bool looksLikeProject(const std::string& path);

} // namespace inv3
} // namespace gve
