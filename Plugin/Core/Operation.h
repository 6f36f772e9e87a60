// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "Palette.h"

#include <cstdint>
#include <optional>
#include <string>

namespace gve
{

/// One exploration step, written as a line of text:
///   split R | join R | delete R | restore R | color R r g b | opacity R a
/// R is a region id (the id of its cell with the highest maximum); colour
/// components and opacity are in [0, 1]. Blank lines and '#' comments are
/// allowed and do nothing.
struct Operation
{
  enum class Kind
  {
    None, ///< blank or comment
    Split,
    Join,
    Delete,
    Restore,
    SetColor,
    SetOpacity
  };
  Kind kind = Kind::None;
  std::int32_t region = -1;
  Color color{ { 0.0, 0.0, 0.0 } };
  double opacity = 1.0;

  /// The canonical text of the operation (what parse reads back).
  std::string toString() const;
};

/// Parses one line; on failure returns nothing and sets error to the reason.
std::optional<Operation> parseOperation(const std::string& line, std::string& error);

} // namespace gve
