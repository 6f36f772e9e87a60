// SPDX-License-Identifier: BSD-3-Clause
// Minimal readers for the benchmark's real volumes: MetaImage (.mha/.mhd,
// raw or zlib) and NRRD with a detached raw file (.nhdr). Not product code:
// the plugin reads through ParaView's readers.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace gve::testing
{

struct VolumeFile
{
  std::array<int, 3> dims{ { 0, 0, 0 } };
  std::array<double, 3> spacing{ { 1, 1, 1 } };
  std::string type; ///< uint8, int16, uint16, float32
  std::vector<unsigned char> bytes;
};

/// Throws std::runtime_error with the reason when the file cannot be read.
VolumeFile readVolumeFile(const std::string& path);

} // namespace gve::testing
