// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <array>
#include <cstddef>

namespace gve
{

using Color = std::array<double, 3>;

/// Qualitative colours that stay distinct on a white or dark background and
/// in a volume rendering; region n gets colour n modulo the size.
Color paletteColor(std::size_t n);
std::size_t paletteSize();

} // namespace gve
