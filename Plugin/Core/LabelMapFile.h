// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace gve
{

/// A label image (x fastest) placed in space as vtkImageData places it:
/// voxel (i, j, k) at origin + direction * ((i, j, k) * spacing).
struct LabelMap
{
  std::array<int, 3> dims{ { 0, 0, 0 } };
  std::array<double, 3> spacing{ { 1, 1, 1 } };
  std::array<double, 3> origin{ { 0, 0, 0 } };
  std::array<double, 9> direction{ { 1, 0, 0, 0, 1, 0, 0, 0, 1 } };
  std::vector<std::int16_t> labels; ///< 0 = no segment
  std::string note;                 ///< one line for the header's comment ("" for none)
};

/// One exported region.
struct Segment
{
  int label = 0;
  std::string name;
  std::array<double, 3> color{ { 1, 1, 1 } };
  std::array<int, 6> extent{ { 0, -1, 0, -1, 0, -1 } }; ///< its voxels' index box
};

/// How a NRRD label map's data is stored.
enum class NrrdEncoding
{
  Raw,  ///< the bytes as they are
  Gzip, ///< a gzip stream ("encoding: gzip"), as 3D Slicer writes .seg.nrrd
};

/// Writes map as NRRD (attached data, little endian; unsigned char when
/// every label fits, else short; gzip-compressed unless encoding says raw).
/// The coordinates are written as they are
/// with "space: left-posterior-superior": VTK's MetaImage and NRRD readers
/// keep LPS coordinates unchanged, so a volume loaded from such a file and
/// this label map line up in 3D Slicer. With slicerFields, also the
/// Segment<N>_* and Segmentation_* fields of a 3D Slicer .seg.nrrd
/// (one label layer). Returns an empty string, or what went wrong.
std::string writeNrrdLabelMap(const std::string& path, const LabelMap& map,
  const std::vector<Segment>& segments, bool slicerFields,
  NrrdEncoding encoding = NrrdEncoding::Gzip);

/// The smallest size a label map file written with this encoding can have
/// when whole (a shorter file is a failed write): the data's bytes when
/// raw, a gzip stream's header and trailer when compressed.
unsigned long long minimumLabelMapBytes(const LabelMap& map, NrrdEncoding encoding, bool shorts);

/// The segments as a small JSON file (label, name, colour, extent) beside a
/// label map whose format has no place for them.
std::string writeSegmentsJson(const std::string& path, const std::vector<Segment>& segments);

/// Writes map as MetaImage (.mha, data attached, little-endian short): always
/// NDims = 3 (a one-slice volume keeps its z origin and spacing), Offset,
/// ElementSpacing to the last digit and the direction as TransformMatrix,
/// one axis' direction after another as ITK writes and reads it (VTK's
/// MetaImage writer dropped the direction, wrote a single slice as 2D and
/// reported success on a full disk). Returns an empty string, or what went
/// wrong.
std::string writeMetaImageLabelMap(const std::string& path, const LabelMap& map);

/// The index box of every label 1..labelCount (empty box: 0 -1 ...).
std::vector<std::array<int, 6>> labelExtents(const LabelMap& map, int labelCount);

} // namespace gve
