// SPDX-License-Identifier: BSD-3-Clause
#include "OperationSteps.h"

#include <algorithm>

namespace gve
{

void OperationSteps::follow(const std::vector<std::string>& lines)
{
  if (lines == Known)
  {
    return;
  }
  const auto startsWith =
    [](const std::vector<std::string>& all, const std::vector<std::string>& part)
  { return part.size() <= all.size() && std::equal(part.begin(), part.end(), all.begin()); };
  if (startsWith(lines, Known))
  {
    Sizes.push_back(lines.size() - Known.size());
  }
  else if (startsWith(Known, lines))
  {
    std::size_t n = Known.size();
    while (!Sizes.empty() && n - Sizes.back() >= lines.size())
    {
      n -= Sizes.back();
      Sizes.pop_back();
    }
    if (n != lines.size())
    {
      Sizes.assign(lines.size(), 1);
    }
  }
  else
  {
    Sizes.assign(lines.size(), 1);
  }
  Known = lines;
}

} // namespace gve
