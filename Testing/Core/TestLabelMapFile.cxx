// SPDX-License-Identifier: BSD-3-Clause
#include "LabelMapFile.h"

#include <gtest/gtest.h>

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
  ASSERT_EQ(writeNrrdLabelMap(path, smallMap(), segments, true), "");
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
  ASSERT_EQ(writeNrrdLabelMap(path, m, {}, false), "");
  const std::string file = slurp(path);
  EXPECT_NE(file.find("type: short\n"), std::string::npos);
  EXPECT_EQ(file.find("Segment"), std::string::npos);
  const std::string voxels = file.substr(file.find("\n\n") + 2);
  ASSERT_EQ(voxels.size(), 24u);
  EXPECT_EQ(static_cast<unsigned char>(voxels[8]), 300 & 0xff);
  EXPECT_EQ(static_cast<unsigned char>(voxels[9]), 300 >> 8);
  std::remove(path.c_str());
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
