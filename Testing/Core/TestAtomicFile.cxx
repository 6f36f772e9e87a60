// SPDX-License-Identifier: BSD-3-Clause
#include "AtomicFile.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace gve;
namespace fs = std::filesystem;

namespace
{

std::string slurp(const fs::path& p)
{
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string put(const std::string& file, const std::string& text)
{
  std::ofstream out(file);
  out << text;
  out.close();
  return out ? std::string() : "cannot write '" + file + "'";
}

fs::path freshFolder(const std::string& name)
{
  const fs::path d = fs::temp_directory_path() / ("gve-atomic-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::size_t entries(const fs::path& d)
{
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(d), fs::directory_iterator()));
}

} // namespace

TEST(AtomicFile, ReplacesEveryTargetWhenEveryWriteSucceeds)
{
  const fs::path d = freshFolder("ok");
  const std::string a = (d / "map.seg.nrrd").string(), b = (d / "map.regions.json").string();
  put(a, "old");
  const auto error = writeFilesAtomically({ a, b },
    [](std::size_t i, const std::string& file) {
      EXPECT_NE(file.find(i == 0 ? ".tmp.seg.nrrd" : ".tmp.regions.json"), std::string::npos)
        << "the temporary keeps the extension: " << file;
      return put(file, i == 0 ? "new map" : "new json");
    });
  EXPECT_EQ(error, "");
  EXPECT_EQ(slurp(a), "new map");
  EXPECT_EQ(slurp(b), "new json");
  EXPECT_EQ(entries(d), 2u) << "no temporary left";
}

TEST(AtomicFile, AFailedWriteLeavesTheOldFilesAndNoTemporaries)
{
  const fs::path d = freshFolder("fail");
  const std::string a = (d / "map.mha").string(), b = (d / "map.regions.json").string();
  put(a, "old map");
  put(b, "old json");
  const auto error = writeFilesAtomically({ a, b },
    [](std::size_t i, const std::string& file) {
      put(file, "partial");
      return i == 1 ? "writing '" + file + "' failed (disk full?)" : std::string();
    });
  EXPECT_EQ(error, "writing '" + b + "' failed (disk full?)") << "names the target, not the temporary";
  EXPECT_EQ(slurp(a), "old map");
  EXPECT_EQ(slurp(b), "old json");
  EXPECT_EQ(entries(d), 2u);
}

TEST(AtomicFile, AShortFileIsAFailureAndADirectoryIsRefused)
{
  const fs::path d = freshFolder("short");
  const std::string a = (d / "map.mha").string();
  const auto error =
    writeFilesAtomically({ a }, [](std::size_t, const std::string& file) { return put(file, "12"); }, { 100 });
  EXPECT_NE(error.find("stopped at 2 of 100 bytes"), std::string::npos) << error;
  EXPECT_FALSE(fs::exists(a));
  EXPECT_EQ(entries(d), 0u);
  fs::create_directories(d / "dir.mha");
  const auto refused = writeFilesAtomically(
    { (d / "dir.mha").string() }, [](std::size_t, const std::string& file) { return put(file, "x"); });
  EXPECT_NE(refused.find("is a directory"), std::string::npos) << refused;
  EXPECT_EQ(entries(d), 1u);
}
