// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace gve
{

/// How a list of operation lines divides into the user's steps: one action
/// on several regions appends several lines, taken back and redone
/// together. Kept in step with a list others change too (ParaView's
/// Edit > Undo, a script, a loaded file) by comparing it with the list it
/// saw last.
class OperationSteps
{
public:
  /// Follows the list to `lines`: lines appended to the known list form one
  /// step; a list cut back drops the steps it removed; a step cut in the
  /// middle, or any other change, leaves one step a line.
  void follow(const std::vector<std::string>& lines);

  /// Starts over from a list made elsewhere (a filter the dock now shows):
  /// one step a line.
  void restart(const std::vector<std::string>& lines)
  {
    Known = lines;
    Sizes.assign(lines.size(), 1);
  }

  /// The lines of the last step (0: none).
  std::size_t lastStepSize() const { return Sizes.empty() ? 0 : Sizes.back(); }
  std::size_t stepCount() const { return Sizes.size(); }

private:
  std::vector<std::string> Known;
  std::vector<std::size_t> Sizes;
};

} // namespace gve
