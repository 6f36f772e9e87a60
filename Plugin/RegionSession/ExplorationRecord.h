// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The stages of vtkSMExplorationFileHelper: the description of the file
// (the filter's XML hint), reading and checking a file, setting it on the
// filter, writing one, and what is said after a load.

#include <string>
#include <utility>
#include <vector>

class vtkSMSourceProxy;

namespace gve
{
namespace regionsession
{

/// The filter's XML hint ExplorationFile: the one description of the file.
struct Description
{
  std::string Format;
  int Version = 0;
  std::vector<std::string> Properties;
};
bool describe(vtkSMSourceProxy* hierarchy, Description& description, std::string& error);

/// One element of a recorded property value: a number or a text (an
/// enumeration's entry, or an array selection's part).
struct RecordedElement
{
  bool IsText = false;
  std::string Text;
  double Number = 0.0;
  bool Integral = false;
};

/// A recorded property: null (an array left unchosen), one element or a list.
struct RecordedValue
{
  std::string Name;
  bool Null = false;
  bool IsList = false;
  std::vector<RecordedElement> Elements;
  std::string Json; ///< as written in the file, for messages
};

/// A file's content, every part checked against the description.
struct Exploration
{
  std::vector<RecordedValue> Properties;
  std::vector<std::string> Operations;
  std::vector<std::string> RegionMap;
  std::vector<std::string> CarriedRegions;
  std::vector<int> Extent; ///< the recorded volume's (empty if none)
  std::string Scalars;     ///< the recorded volume's ("" if none)
};
bool readExploration(const std::string& text, const std::string& path,
  const Description& description, Exploration& exploration, std::string& error);

/// Sets the file's properties (arrays too unless carryOver, each value
/// checked against its property's domains first), CarriedRegions (the
/// region map when carrying over) and Operations (none when carrying over),
/// then updates at the time keeper's time. Nothing is set when a value is
/// refused.
bool setExploration(vtkSMSourceProxy* hierarchy, const std::string& path,
  const Exploration& exploration, bool carryOver, std::string& error);

/// The exploration of the filter as the file's text.
bool recordExploration(vtkSMSourceProxy* hierarchy, const Description& description,
  const std::string& path, std::string& text, std::string& error);

/// After setExploration (whose update they read): another volume (extent,
/// scalars), refused operation lines.
std::vector<std::string> loadNotes(vtkSMSourceProxy* hierarchy, const Exploration& exploration);
/// After setExploration with carryOver: the saved regions not found,
/// refused lines.
std::vector<std::string> carryOverNotes(vtkSMSourceProxy* hierarchy);

} // namespace regionsession
} // namespace gve
