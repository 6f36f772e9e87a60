// SPDX-License-Identifier: BSD-3-Clause
#include "VolumeFilePlacement.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

using namespace gve;

namespace
{

std::string writeText(const std::string& name, const std::string& text)
{
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string nrrd(const std::string& sizes, const std::string& space, const std::string& directions,
  const std::string& origin)
{
  return "NRRD0004\n# a comment: with a colon\ntype: short\ndimension: 3\n" + space +
         "sizes: " + sizes + "\nspace directions: " + directions +
         "\nkinds: domain domain domain\nkey:=value: not a field\nencoding: raw\nspace origin: " +
         origin + "\n\n\x01\x02";
}

LabelMap shown(std::array<int, 3> dims, std::array<double, 3> spacing, std::array<double, 3> origin)
{
  LabelMap m;
  m.dims = dims;
  m.spacing = spacing;
  m.origin = origin;
  m.labels.assign(static_cast<std::size_t>(dims[0]) * dims[1] * dims[2], 1);
  return m;
}

void expectNear(const std::array<double, 9>& a, const std::array<double, 9>& b)
{
  for (int i = 0; i < 9; ++i)
  {
    EXPECT_NEAR(a[i], b[i], 1e-12) << i;
  }
}

} // namespace

TEST(VolumeFilePlacement, NegativeDirectionsPutTheLabelMapWhereTheFileHasItsVoxels)
{
  const auto path = writeText("neg.nrrd", nrrd("4 3 2", "space: left-posterior-superior\n",
                                            "(-0.8,0,0) (0,1.1,0) (0,0,-1.5)", "(100,-20,40)"));
  VolumeFilePlacement p;
  ASSERT_EQ(readVolumeFilePlacement(path, p), "");
  EXPECT_TRUE(p.stated);
  EXPECT_TRUE(placementDiffersFromShown(p));
  // ParaView shows it with the lengths as spacing and the origin as written.
  LabelMap m = shown({ 4, 3, 2 }, { 0.8, 1.1, 1.5 }, { 100, -20, 40 });
  ASSERT_EQ(placeLikeFile(p, m), "");
  expectNear(m.direction, { -1, 0, 0, 0, 1, 0, 0, 0, -1 });
  EXPECT_EQ(m.origin, (std::array<double, 3>{ { 100, -20, 40 } }));
  EXPECT_NEAR(m.spacing[0], 0.8, 1e-12);
}

TEST(VolumeFilePlacement, RasBecomesLps)
{
  const auto path = writeText("ras.nhdr",
    "NRRD0005\nsizes: 4 3 2\nspace: right-anterior-superior\n"
    "space directions: (1,0,0) (0,1,0) (0,0,2)\nspace origin: (10,20,30)\ndata file: ras.raw\n");
  VolumeFilePlacement p;
  ASSERT_EQ(readVolumeFilePlacement(path, p), "");
  EXPECT_TRUE(placementDiffersFromShown(p));
  LabelMap m = shown({ 4, 3, 2 }, { 1, 1, 2 }, { 10, 20, 30 });
  ASSERT_EQ(placeLikeFile(p, m), "");
  expectNear(m.direction, { -1, 0, 0, 0, -1, 0, 0, 0, 1 });
  EXPECT_EQ(m.origin, (std::array<double, 3>{ { -10, -20, 30 } }));
}

TEST(VolumeFilePlacement, AOneVoxelFirstAxisComesBack)
{
  const auto path = writeText(
    "slab.nrrd", nrrd("1 40 50", "space: LPS\n", "(2,0,0) (0,0.5,0) (0,0,0.7)", "(-3,4,5)"));
  VolumeFilePlacement p;
  ASSERT_EQ(readVolumeFilePlacement(path, p), "");
  EXPECT_TRUE(placementDiffersFromShown(p)); // its directions are the identity
  LabelMap m = shown({ 40, 50, 1 }, { 0.5, 0.7, 1.0 }, { -3, 4, 5 });
  ASSERT_EQ(placeLikeFile(p, m), "");
  EXPECT_EQ(m.dims, (std::array<int, 3>{ { 1, 40, 50 } }));
  EXPECT_EQ(m.spacing, (std::array<double, 3>{ { 2, 0.5, 0.7 } }));
  EXPECT_EQ(m.labels.size(), 2000u);
}

TEST(VolumeFilePlacement, MetaImageTransformMatrixListsOneAxisAfterAnother)
{
  const auto path = writeText("t.mha",
    "ObjectType = Image\nNDims = 3\nTransformMatrix = 0 1 0 -1 0 0 0 0 1\n"
    "Offset = 5 6 7\nElementSpacing = 0.5 1 2\nDimSize = 4 3 2\nElementType = MET_SHORT\n"
    "ElementDataFile = LOCAL\n\x01\x02");
  VolumeFilePlacement p;
  ASSERT_EQ(readVolumeFilePlacement(path, p), "");
  EXPECT_TRUE(placementDiffersFromShown(p));
  LabelMap m = shown({ 4, 3, 2 }, { 0.5, 1, 2 }, { 5, 6, 7 });
  ASSERT_EQ(placeLikeFile(p, m), "");
  // Axis 0 steps along +y, axis 1 along -x.
  expectNear(m.direction, { 0, -1, 0, 1, 0, 0, 0, 0, 1 });
}

TEST(VolumeFilePlacement, AFileThatStatesNothingIsWhatParaViewShows)
{
  VolumeFilePlacement p;
  ASSERT_EQ(readVolumeFilePlacement(
              writeText("plain.nrrd", "NRRD0004\nsizes: 4 3 2\nspacings: 1 1 2\n\n"), p),
    "");
  EXPECT_FALSE(p.stated);
  EXPECT_FALSE(placementDiffersFromShown(p));
  ASSERT_EQ(readVolumeFilePlacement(writeText("lps.nrrd", nrrd("4 3 2", "space: LPS\n",
                                                            "(1,0,0) (0,1,0) (0,0,2)", "(1,2,3)")),
              p),
    "");
  EXPECT_FALSE(placementDiffersFromShown(p));
}

TEST(VolumeFilePlacement, AGridChangedAfterTheReaderIsRefusedAndLeftAlone)
{
  const auto path =
    writeText("neg2.nrrd", nrrd("4 3 2", "space: LPS\n", "(-1,0,0) (0,1,0) (0,0,1)", "(0,0,0)"));
  VolumeFilePlacement p;
  ASSERT_EQ(readVolumeFilePlacement(path, p), "");
  for (LabelMap m :
    { shown({ 3, 3, 2 }, { 1, 1, 1 }, { 0, 0, 0 }), shown({ 4, 3, 2 }, { 0.5, 1, 1 }, { 0, 0, 0 }),
      shown({ 4, 3, 2 }, { 1, 1, 1 }, { 1, 0, 0 }) })
  {
    const LabelMap before = m;
    EXPECT_NE(placeLikeFile(p, m).find("not the file's grid"), std::string::npos);
    EXPECT_EQ(m.dims, before.dims);
    EXPECT_EQ(m.direction, before.direction);
  }
}

TEST(VolumeFilePlacement, WhatCannotBeReadSaysWhy)
{
  VolumeFilePlacement p;
  EXPECT_NE(
    readVolumeFilePlacement("/nonexistent/x.nrrd", p).find("cannot open"), std::string::npos);
  EXPECT_NE(readVolumeFilePlacement(writeText("v.vti", "<VTKFile/>"), p).find("NRRD or MetaImage"),
    std::string::npos);
  EXPECT_NE(
    readVolumeFilePlacement(writeText("bad.nrrd", "P5\n"), p).find("magic"), std::string::npos);
  EXPECT_NE(
    readVolumeFilePlacement(writeText("scanner.nrrd", nrrd("4 3 2", "space: scanner-xyz\n",
                                                        "(1,0,0) (0,1,0) (0,0,1)", "(0,0,0)")),
      p)
      .find("not a patient space"),
    std::string::npos);
  EXPECT_NE(
    readVolumeFilePlacement(
      writeText("vec.nrrd", nrrd("3 4 2", "space: LPS\n", "none (0,1,0) (0,0,1)", "(0,0,0)")), p)
      .find("not a 3D spatial axis"),
    std::string::npos);
  EXPECT_NE(
    readVolumeFilePlacement(writeText("vec2.nrrd", nrrd("3 4 2", "space: LPS\n",
                                                     "none (0,1,0) (0,0,1) (1,0,0)", "(0,0,0)")),
      p)
      .find("one vector per axis"),
    std::string::npos);
}

TEST(VolumeFilePlacement, ALeftAnteriorSuperiorFileGetsItsRowsBack)
{
  // VTK's NRRD reader reads such a file's rows bottom-up; ITK 5.2 negates x.
  const auto path = writeText("las.nrrd",
    nrrd("2 3 1", "space: left-anterior-superior\n", "(1,0,0) (0,1,0) (0,0,1)", "(-7,8,9)"));
  VolumeFilePlacement p;
  ASSERT_EQ(readVolumeFilePlacement(path, p), "");
  EXPECT_TRUE(p.rowsReversed);
  EXPECT_TRUE(placementDiffersFromShown(p));
  LabelMap m = shown({ 2, 3, 1 }, { 1, 1, 1 }, { -7, 8, 9 });
  m.labels = { 1, 2, 3, 4, 5, 6 };
  ASSERT_EQ(placeLikeFile(p, m), "");
  EXPECT_EQ(m.labels, (std::vector<std::int16_t>{ 5, 6, 3, 4, 1, 2 }));
  EXPECT_EQ(m.origin, (std::array<double, 3>{ { 7, 8, 9 } }));
  expectNear(m.direction, { -1, 0, 0, 0, 1, 0, 0, 0, 1 });
}
