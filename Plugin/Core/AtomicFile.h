// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace gve
{

/// Writes files whole or not at all: each target is first written to a
/// temporary file beside it (same folder, so the rename stays on one file
/// system; the same extension in lower case, for writers that choose the
/// format by it),
/// and only when every write succeeded are the temporaries renamed over the
/// targets. On any failure the temporaries are removed and the targets left
/// as they were (an existing file of that name is not truncated).
///
/// write(i, temporary) writes target i to `temporary` and returns an empty
/// string or what went wrong. minimumBytes[i] (optional) is the least size
/// the written file must have: some writers (VTK's MetaImage writer) report
/// success on a full disk. Returns an empty string or a message naming the
/// file and the cause.
std::string writeFilesAtomically(const std::vector<std::string>& targets,
  const std::function<std::string(std::size_t, const std::string&)>& write,
  const std::vector<unsigned long long>& minimumBytes = {});

/// The temporary name writeFilesAtomically uses for a target:
/// ".<stem>.<pid>-<n>.tmp<extension in lower case>".
std::string temporaryNameFor(const std::string& target);

} // namespace gve
