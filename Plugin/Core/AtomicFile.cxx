// SPDX-License-Identifier: BSD-3-Clause
#include "AtomicFile.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include <unistd.h>

namespace gve
{

std::string temporaryNameFor(const std::string& target)
{
  static std::atomic<unsigned> counter{ 0 };
  const std::filesystem::path p(target);
  // Keep the whole extension (".seg.nrrd" too): a writer may choose by it.
  const std::string name = p.filename().string();
  const std::size_t dot = name.find('.', 1);
  const std::string stem = dot == std::string::npos ? name : name.substr(0, dot);
  // In lower case: VTK's writers choose by the extension, case-sensitively.
  std::string extension = dot == std::string::npos ? "" : name.substr(dot);
  std::transform(extension.begin(), extension.end(), extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const std::string temporary = "." + stem + "." + std::to_string(::getpid()) + "-" +
    std::to_string(counter++) + ".tmp" + extension;
  return (p.parent_path() / temporary).string();
}

std::string writeFilesAtomically(const std::vector<std::string>& targets,
  const std::function<std::string(std::size_t, const std::string&)>& write,
  const std::vector<unsigned long long>& minimumBytes)
{
  std::vector<std::string> temporaries;
  auto discard = [&]() {
    for (const auto& t : temporaries)
    {
      std::remove(t.c_str());
    }
  };
  for (std::size_t i = 0; i < targets.size(); ++i)
  {
    std::error_code ec;
    if (std::filesystem::is_directory(targets[i], ec))
    {
      discard();
      return "'" + targets[i] + "' is a directory";
    }
    const auto folder = std::filesystem::path(targets[i]).parent_path();
    if (!folder.empty() && !std::filesystem::is_directory(folder, ec))
    {
      discard();
      return "no folder '" + folder.string() + "' for '" + targets[i] + "'";
    }
    temporaries.push_back(temporaryNameFor(targets[i]));
    std::string error = write(i, temporaries.back());
    // Messages name the file the user asked for, not the temporary.
    for (std::size_t at = error.find(temporaries.back()); at != std::string::npos;
         at = error.find(temporaries.back(), at + targets[i].size()))
    {
      error.replace(at, temporaries.back().size(), targets[i]);
    }
    if (error.empty() && i < minimumBytes.size())
    {
      const auto size = std::filesystem::file_size(temporaries.back(), ec);
      if (ec || size < minimumBytes[i])
      {
        error = "writing '" + targets[i] + "' stopped at " + (ec ? std::string("0") : std::to_string(size)) +
          " of " + std::to_string(minimumBytes[i]) + " bytes (disk full?)";
      }
    }
    if (!error.empty())
    {
      discard();
      return error;
    }
  }
  for (std::size_t i = 0; i < targets.size(); ++i)
  {
    if (std::rename(temporaries[i].c_str(), targets[i].c_str()) != 0)
    {
      const std::string cause = std::strerror(errno);
      // The ones already renamed are whole files; the rest are discarded.
      for (std::size_t j = i; j < temporaries.size(); ++j)
      {
        std::remove(temporaries[j].c_str());
      }
      return "cannot replace '" + targets[i] + "': " + cause;
    }
  }
  return {};
}

} // namespace gve
