// SPDX-License-Identifier: BSD-3-Clause
#include "LabelMapFile.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

using namespace gve;

namespace
{

std::string slurp(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

LabelMap smallMap()
{
  LabelMap m;
  m.dims = { 3, 2, 2 };
  m.spacing = { 0.5, 2.0, 3.0 };
  m.origin = { -1.0, 0.0, 7.5 };
  m.labels = { 0, 1, 1, 0, 0, 2, 0, 0, 0, 0, 0, 2 };
  return m;
}

} // namespace

TEST(LabelMapFile, ExtentsAreTheLabelsIndexBoxes)
{
  const auto boxes = labelExtents(smallMap(), 2);
  EXPECT_EQ(boxes[1], (std::array<int, 6>{ { 1, 2, 0, 0, 0, 0 } }));
  EXPECT_EQ(boxes[2], (std::array<int, 6>{ { 2, 2, 1, 1, 0, 1 } }));
}

TEST(LabelMapFile, SlicerSegmentationHeaderAndVoxels)
{
  const std::string path = ::testing::TempDir() + "gve-test.seg.nrrd";
  std::vector<Segment> segments(2);
  segments[0] = { 1, "Bone\nof the skull", { { 1.0, 0.5, 0.25 } }, { { 1, 2, 0, 0, 0, 0 } } };
  segments[1] = { 2, "Air", { { 0, 0, 1 } }, { { 2, 2, 1, 1, 0, 1 } } };
  ASSERT_EQ(writeNrrdLabelMap(path, smallMap(), segments, true, NrrdEncoding::Raw), "");
  const std::string file = slurp(path);
  const auto end = file.find("\n\n");
  ASSERT_NE(end, std::string::npos);
  const std::string header = file.substr(0, end + 1);
  for (const char* line : { "type: unsigned char\n", "sizes: 3 2 2\n",
         "space directions: (0.5,0,0) (0,2,0) (0,0,3)\n", "space origin: (-1,0,7.5)\n",
         "Segment0_Name:=Bone of the skull\n", "Segment0_Color:=1 0.5 0.25\n",
         "Segment0_LabelValue:=1\n", "Segment0_Layer:=0\n", "Segment0_Extent:=1 2 0 0 0 0\n",
         "Segment1_ID:=Segment_2\n", "Segmentation_MasterRepresentation:=Binary labelmap\n" })
  {
    EXPECT_NE(header.find(line), std::string::npos) << line;
  }
  const std::string voxels = file.substr(end + 2);
  ASSERT_EQ(voxels.size(), 12u);
  EXPECT_EQ(static_cast<int>(voxels[1]), 1);
  EXPECT_EQ(static_cast<int>(voxels[11]), 2);
  std::remove(path.c_str());
}

TEST(LabelMapFile, ManyLabelsAreShortAndLittleEndian)
{
  LabelMap m = smallMap();
  m.labels[4] = 300;
  const std::string path = ::testing::TempDir() + "gve-test.nrrd";
  ASSERT_EQ(writeNrrdLabelMap(path, m, {}, false, NrrdEncoding::Raw), "");
  const std::string file = slurp(path);
  EXPECT_NE(file.find("type: short\n"), std::string::npos);
  EXPECT_EQ(file.find("Segment"), std::string::npos);
  const std::string voxels = file.substr(file.find("\n\n") + 2);
  ASSERT_EQ(voxels.size(), 24u);
  EXPECT_EQ(static_cast<unsigned char>(voxels[8]), 300 & 0xff);
  EXPECT_EQ(static_cast<unsigned char>(voxels[9]), 300 >> 8);
  std::remove(path.c_str());
}

/// The data of a gzip-encoded NRRD, inflated (header bytes skipped).
static std::string inflateGzip(const std::string& data)
{
  z_stream z{};
  EXPECT_EQ(inflateInit2(&z, 15 + 16), Z_OK); // gzip wrapper only, as teem reads it
  std::string out;
  char buffer[4096];
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
  z.avail_in = static_cast<uInt>(data.size());
  int status = Z_OK;
  while (status == Z_OK)
  {
    z.next_out = reinterpret_cast<Bytef*>(buffer);
    z.avail_out = sizeof buffer;
    status = inflate(&z, Z_NO_FLUSH);
    out.append(buffer, sizeof buffer - z.avail_out);
  }
  EXPECT_EQ(status, Z_STREAM_END);
  EXPECT_EQ(z.avail_in, 0u) << "bytes after the gzip stream";
  inflateEnd(&z);
  return out;
}

TEST(LabelMapFile, GzipIsTheDefaultAndHoldsTheSameVoxels)
{
  // Larger than one compression slab (1 Mi voxels), shorts, a pattern that
  // compresses: the stream must carry every slab and end once.
  LabelMap m;
  m.dims = { 128, 128, 70 };
  m.labels.resize(128u * 128u * 70u);
  for (std::size_t v = 0; v < m.labels.size(); ++v)
  {
    m.labels[v] = static_cast<std::int16_t>((v / 1000) % 7 == 3 ? 300 + v % 5 : v % 3);
  }
  const std::string gz = ::testing::TempDir() + "gve-test-gzip.nrrd";
  const std::string raw = ::testing::TempDir() + "gve-test-raw.nrrd";
  ASSERT_EQ(writeNrrdLabelMap(gz, m, {}, false), "");
  ASSERT_EQ(writeNrrdLabelMap(raw, m, {}, false, NrrdEncoding::Raw), "");
  const std::string zipped = slurp(gz);
  const std::string plain = slurp(raw);
  const auto zEnd = zipped.find("\n\n");
  const auto rEnd = plain.find("\n\n");
  EXPECT_NE(zipped.substr(0, zEnd).find("encoding: gzip"), std::string::npos);
  EXPECT_NE(plain.substr(0, rEnd).find("encoding: raw"), std::string::npos);
  const std::string data = inflateGzip(zipped.substr(zEnd + 2));
  ASSERT_EQ(data.size(), 2 * m.labels.size());
  EXPECT_TRUE(data == plain.substr(rEnd + 2)) << "inflated gzip data differ from the raw data";
  EXPECT_LT(zipped.size(), plain.size() / 4);
  EXPECT_EQ(minimumLabelMapBytes(m, NrrdEncoding::Raw, false), m.labels.size());
  EXPECT_LE(minimumLabelMapBytes(m, NrrdEncoding::Gzip, false), zipped.size() - zEnd - 2);
  std::remove(gz.c_str());
  std::remove(raw.c_str());
}

TEST(LabelMapFile, UnwritablePathsAndEmptyMapsAreReported)
{
  EXPECT_NE(writeNrrdLabelMap("/nonexistent-dir/x.nrrd", smallMap(), {}, false).find("cannot open"),
    std::string::npos);
  EXPECT_NE(writeNrrdLabelMap("/tmp/x.nrrd", LabelMap(), {}, false), "");
  EXPECT_NE(writeSegmentsJson("/nonexistent-dir/x.json", {}).find("cannot open"), std::string::npos);
}

TEST(LabelMapFile, SidecarEscapesNames)
{
  const std::string path = ::testing::TempDir() + "gve-test.regions.json";
  ASSERT_EQ(writeSegmentsJson(path, { { 1, "a \"quoted\"\\name", { { 1, 0, 0 } }, {} } }), "");
  const std::string file = slurp(path);
  EXPECT_NE(file.find("\"name\": \"a \\\"quoted\\\"\\\\name\""), std::string::npos) << file;
  std::remove(path.c_str());
}

TEST(LabelMapFile, MetaImageKeepsOneSliceAndTheDirection)
{
  LabelMap m;
  m.dims = { { 4, 3, 1 } };
  m.spacing = { { 0.5, 0.25, 2.0000000001 } };
  m.origin = { { 100.0, -20.5, 7.125 } };
  // Axis i steps along -y, axis j along +x, axis k along -z (rows of the
  // matrix are world axes, columns index axes).
  m.direction = { { 0, 1, 0, -1, 0, 0, 0, 0, -1 } };
  m.labels.assign(12, 0);
  m.labels[5] = 300;
  const std::string path = ::testing::TempDir() + "gve-one-slice.mha";
  ASSERT_EQ(writeMetaImageLabelMap(path, m), "");
  std::ifstream in(path, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("NDims = 3\n"), std::string::npos) << "a single slice stays 3D";
  EXPECT_NE(text.find("DimSize = 4 3 1\n"), std::string::npos);
  EXPECT_NE(text.find("ElementSpacing = 0.5 0.25 2.0000000001\n"), std::string::npos) << "to the digit";
  EXPECT_NE(text.find("Offset = 100 -20.5 7.125\n"), std::string::npos);
  // ITK's order: axis 0's direction (0, -1, 0), then axis 1's, then axis 2's.
  EXPECT_NE(text.find("TransformMatrix = 0 -1 0 1 0 0 0 0 -1\n"), std::string::npos) << text.substr(0, 300);
  const std::size_t data = text.find("ElementDataFile = LOCAL\n") + std::string("ElementDataFile = LOCAL\n").size();
  ASSERT_EQ(text.size() - data, 24u);
  EXPECT_EQ(static_cast<unsigned char>(text[data + 10]), 300 & 0xff);
  EXPECT_EQ(static_cast<unsigned char>(text[data + 11]), 300 >> 8);
}
