// SPDX-License-Identifier: BSD-3-Clause
#include "ExplorationRecord.h"

#include "vtkAbstractArray.h"
#include "vtkAlgorithm.h"
#include "vtkDataObject.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPVArrayInformation.h"
#include "vtkPVDataInformation.h"
#include "vtkPVDataSetAttributesInformation.h"
#include "vtkPVXMLElement.h"
#include "vtkSMBooleanDomain.h"
#include "vtkSMDoubleRangeDomain.h"
#include "vtkSMDoubleVectorProperty.h"
#include "vtkSMEnumerationDomain.h"
#include "vtkSMInputProperty.h"
#include "vtkSMIntRangeDomain.h"
#include "vtkSMIntVectorProperty.h"
#include "vtkSMParaViewPipelineController.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMSessionProxyManager.h"
#include "vtkSMSourceProxy.h"
#include "vtkSMStringVectorProperty.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"

#include "vtk_nlohmannjson.h"
#include VTK_NLOHMANN_JSON(json.hpp)

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace gve
{
namespace regionsession
{
namespace
{
using json = nlohmann::ordered_json;

constexpr unsigned int VolumePort = 0;
constexpr unsigned int RegionsPort = 2;
/// Deeper than any exploration file (4 levels); the parser never sees more.
constexpr int MaxNesting = 32;

bool isArraySelection(vtkSMProperty* p)
{
  auto* s = vtkSMStringVectorProperty::SafeDownCast(p);
  return s && s->GetNumberOfElements() == 5;
}

std::vector<std::string> stringValues(vtkSMProxy* proxy, const char* name)
{
  vtkSMPropertyHelper helper(proxy, name);
  std::vector<std::string> out;
  for (unsigned int i = 0; i < helper.GetNumberOfElements(); ++i)
  {
    out.emplace_back(helper.GetAsString(i) ? helper.GetAsString(i) : "");
  }
  return out;
}

void setStringValues(vtkSMProxy* proxy, const char* name, const std::vector<std::string>& values)
{
  vtkSMPropertyHelper helper(proxy, name);
  helper.SetNumberOfElements(static_cast<unsigned int>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    helper.Set(static_cast<unsigned int>(i), values[i].c_str());
  }
}

/// The time the views show (the time keeper's): a time series is saved
/// and loaded at the step the user looks at.
double viewTime(vtkSMProxy* proxy)
{
  vtkNew<vtkSMParaViewPipelineController> controller;
  vtkSMProxy* keeper = controller->FindTimeKeeper(proxy->GetSession());
  return keeper ? vtkSMPropertyHelper(keeper, "Time").GetAsDouble() : 0.0;
}

/// The largest nesting of [ and { outside strings.
int nesting(const std::string& text)
{
  int depth = 0, deepest = 0;
  bool inString = false, escaped = false;
  for (char c : text)
  {
    if (inString)
    {
      // A quote ends the string unless a backslash escapes it.
      inString = escaped || c != '"';
      escaped = !escaped && c == '\\';
      continue;
    }
    if (c == '"')
    {
      inString = true;
      escaped = false;
    }
    else if (c == '[' || c == '{')
    {
      deepest = std::max(deepest, ++depth);
    }
    else if (c == ']' || c == '}')
    {
      --depth;
    }
  }
  return deepest;
}

/// The first control, format or line/paragraph separator character of a
/// UTF-8 line (Unicode categories Cc, Cf, Zl, Zp), or -1. Such a character
/// kept in Operations would make the next state file unloadable.
long controlCharacter(const std::string& line)
{
  for (std::size_t i = 0; i < line.size();)
  {
    const auto byte = static_cast<unsigned char>(line[i]);
    const int length = byte < 0x80 ? 1 : byte >= 0xF0 ? 4 : byte >= 0xE0 ? 3 : 2;
    long code = length == 1 ? byte : byte & (0x3F >> (length - 1));
    for (int k = 1; k < length && i + k < line.size(); ++k)
    {
      code = (code << 6) | (static_cast<unsigned char>(line[i + k]) & 0x3F);
    }
    i += length;
    const bool control = code < 0x20 || (code >= 0x7F && code <= 0x9F);
    const bool format =
      code == 0xAD || (code >= 0x600 && code <= 0x605) || code == 0x61C || code == 0x6DD ||
      code == 0x70F || code == 0x180E || (code >= 0x200B && code <= 0x200F) ||
      (code >= 0x202A && code <= 0x202E) || (code >= 0x2060 && code <= 0x206F) || code == 0xFEFF ||
      (code >= 0xFFF9 && code <= 0xFFFB) || code == 0xE0001 || (code >= 0xE0020 && code <= 0xE007F);
    if (control || format || code == 0x2028 || code == 0x2029)
    {
      return code;
    }
  }
  return -1;
}

std::string codePoint(long code)
{
  char text[16];
  std::snprintf(text, sizeof(text), "U+%04lX", static_cast<unsigned long>(code));
  return text;
}

/// A list of strings from the record (absent: empty); false if it is no such list.
bool stringList(const json& record, const char* key, std::vector<std::string>& out)
{
  out.clear();
  auto it = record.find(key);
  if (it == record.end())
  {
    return true;
  }
  if (!it->is_array())
  {
    return false;
  }
  for (const json& v : *it)
  {
    if (!v.is_string())
    {
      return false;
    }
    out.push_back(v.get<std::string>());
  }
  return true;
}

bool recordedValue(const std::string& name, const json& value, RecordedValue& out)
{
  out.Name = name;
  out.Json = value.dump();
  out.Null = value.is_null();
  out.IsList = value.is_array();
  const json list = value.is_array() ? value : json::array({ value });
  for (const json& v : list)
  {
    RecordedElement e;
    if (v.is_string())
    {
      e.IsText = true;
      e.Text = v.get<std::string>();
    }
    else if (v.is_boolean())
    {
      e.Number = v.get<bool>() ? 1.0 : 0.0;
      e.Integral = true;
    }
    else if (v.is_number())
    {
      e.Number = v.get<double>();
      e.Integral = v.is_number_integer() || std::floor(e.Number) == e.Number;
    }
    else if (!value.is_null())
    {
      return false;
    }
    out.Elements.push_back(e);
  }
  return true;
}

/// The point arrays of the filter's input, or false if they are unknown.
bool inputPointArrays(vtkSMSourceProxy* hierarchy, std::vector<std::string>& names)
{
  auto* input = vtkSMInputProperty::SafeDownCast(hierarchy->GetProperty("Input"));
  auto* source = input && input->GetNumberOfProxies() > 0
                   ? vtkSMSourceProxy::SafeDownCast(input->GetProxy(0))
                   : nullptr;
  vtkPVDataInformation* info =
    source ? source->GetDataInformation(input->GetOutputPortForConnection(0)) : nullptr;
  vtkPVDataSetAttributesInformation* points = info ? info->GetPointDataInformation() : nullptr;
  if (!points)
  {
    return false;
  }
  for (int i = 0; i < points->GetNumberOfArrays(); ++i)
  {
    names.emplace_back(points->GetArrayInformation(i)->GetName());
  }
  return true;
}

/// Checks a recorded array selection; sets nothing.
bool checkArray(vtkSMSourceProxy* hierarchy, const RecordedValue& value, std::string& why)
{
  if (value.Elements.size() != 2 || !value.Elements[0].IsText || !value.Elements[1].IsText)
  {
    why = "it must be [association, array name] or null";
    return false;
  }
  if (value.Elements[0].Text != "POINTS")
  {
    why = "the filter reads point arrays (\"POINTS\"), not \"" + value.Elements[0].Text + "\"";
    return false;
  }
  std::vector<std::string> arrays;
  if (inputPointArrays(hierarchy, arrays) &&
      std::find(arrays.begin(), arrays.end(), value.Elements[1].Text) == arrays.end())
  {
    std::sort(arrays.begin(), arrays.end());
    std::string list;
    for (const std::string& a : arrays)
    {
      list += (list.empty() ? "" : ", ") + a;
    }
    why = "it names the array '" + value.Elements[1].Text +
          "', which the input does not have (it has " + (list.empty() ? "none" : list) + ")";
    return false;
  }
  return true;
}

/// Whether element i of a number property may be `value` by its range,
/// enumeration and boolean domains. (Checked here rather than with
/// vtkSMProperty::IsInDomains: ParaView 5.11's range domains compare the
/// maximum the wrong way round and refuse every value below it.)
bool withinDomains(vtkSMProperty* p, unsigned int i, double value, std::string& why)
{
  int hasMin = 0, hasMax = 0;
  double least = 0.0, most = 0.0;
  if (auto* range = p->FindDomain<vtkSMIntRangeDomain>())
  {
    least = range->GetMinimum(i, hasMin);
    most = range->GetMaximum(i, hasMax);
  }
  else if (auto* real = p->FindDomain<vtkSMDoubleRangeDomain>())
  {
    least = real->GetMinimum(i, hasMin);
    most = real->GetMaximum(i, hasMax);
  }
  if ((hasMin && value < least) || (hasMax && value > most))
  {
    std::ostringstream text;
    text << value << " is outside " << (hasMin ? "[" : "(") << (hasMin ? least : -INFINITY) << ", "
         << (hasMax ? most : INFINITY) << (hasMax ? "]" : ")");
    why = text.str();
    return false;
  }
  if (auto* enumeration = p->FindDomain<vtkSMEnumerationDomain>())
  {
    bool found = false;
    for (unsigned int e = 0; e < enumeration->GetNumberOfEntries(); ++e)
    {
      found = found || enumeration->GetEntryValue(e) == value;
    }
    if (!found)
    {
      why = std::to_string(static_cast<long long>(value)) + " is not one of its choices";
      return false;
    }
  }
  if (p->FindDomain<vtkSMBooleanDomain>() && value != 0.0 && value != 1.0)
  {
    why = "it is 0 or 1 (false or true)";
    return false;
  }
  return true;
}

/// The numbers a recorded value gives a numeric property (enumeration
/// entries by their text), checked against its domains; sets nothing.
bool numbersFor(
  vtkSMProperty* p, const RecordedValue& value, std::vector<double>& numbers, std::string& why)
{
  auto* ints = vtkSMIntVectorProperty::SafeDownCast(p);
  auto* doubles = vtkSMDoubleVectorProperty::SafeDownCast(p);
  if (!ints && !doubles)
  {
    why = "it is not a number property";
    return false;
  }
  const unsigned int count = ints ? ints->GetNumberOfElements() : doubles->GetNumberOfElements();
  if (value.Null || value.Elements.size() != count)
  {
    why = "it takes " + std::to_string(count) + (count == 1 ? " value" : " values");
    return false;
  }
  auto* enumeration = p->FindDomain<vtkSMEnumerationDomain>();
  numbers.clear();
  for (const RecordedElement& e : value.Elements)
  {
    if (e.IsText)
    {
      int valid = 0;
      const int v = enumeration ? enumeration->GetEntryValue(e.Text.c_str(), valid) : 0;
      if (!valid)
      {
        why = "'" + e.Text + "' is not one of its choices";
        return false;
      }
      numbers.push_back(v);
    }
    else if (ints && (!e.Integral || e.Number < std::numeric_limits<int>::min() ||
                       e.Number > std::numeric_limits<int>::max()))
    {
      why = "it takes whole numbers of an int";
      return false;
    }
    else if (!std::isfinite(e.Number))
    {
      why = "it takes finite numbers";
      return false;
    }
    else
    {
      numbers.push_back(e.Number);
    }
  }
  for (unsigned int i = 0; i < count; ++i)
  {
    if (!withinDomains(p, i, numbers[i], why))
    {
      return false;
    }
  }
  return true;
}

/// Whether the recorded SecondArray is read: only with SecondAxis (as
/// recorded, else as set) on a point array.
bool secondArrayRead(vtkSMSourceProxy* hierarchy, const Exploration& exploration)
{
  for (const RecordedValue& v : exploration.Properties)
  {
    if (v.Name == "SecondAxis" && v.Elements.size() == 1)
    {
      return v.Elements[0].IsText ? v.Elements[0].Text == "Point Array"
                                  : v.Elements[0].Number == 1.0;
    }
  }
  return vtkSMPropertyHelper(hierarchy, "SecondAxis").GetAsInt() == 1;
}

/// A property's value as recorded: array selections as ["POINTS", name]
/// (null when unset), enumerations by their text, integers as integers,
/// several values as a list.
json recorded(vtkSMProxy* proxy, const std::string& name, bool& finite)
{
  vtkSMProperty* p = proxy->GetProperty(name.c_str());
  if (!p)
  {
    return json(); // (the hint names only properties the filter has)
  }
  if (isArraySelection(p))
  {
    const char* array = vtkSMPropertyHelper(p).GetAsString(4);
    return array && *array ? json::array({ "POINTS", array }) : json();
  }
  vtkSMPropertyHelper helper(p);
  auto* enumeration = p->FindDomain<vtkSMEnumerationDomain>();
  const bool integers = vtkSMIntVectorProperty::SafeDownCast(p) != nullptr;
  json values = json::array();
  for (unsigned int i = 0; i < helper.GetNumberOfElements(); ++i)
  {
    const char* text =
      enumeration ? enumeration->GetEntryTextForValue(helper.GetAsInt(i)) : nullptr;
    if (text)
    {
      values.push_back(text);
    }
    else if (integers)
    {
      values.push_back(helper.GetAsInt(i));
    }
    else
    {
      const double v = helper.GetAsDouble(i);
      finite = finite && std::isfinite(v);
      values.push_back(v);
    }
  }
  return values.size() == 1 ? values[0] : values;
}

/// A string array of the filter's Regions table's field data (RegionMap,
/// CarryOverReport), brought to this client from rank 0 as
/// servermanager.Fetch does (a reduction to rank 0, then a move to the
/// client): the region map is too large for an information property,
/// which ParaView would copy into state files.
std::vector<std::string> regionsFieldLines(vtkSMSourceProxy* hierarchy, const char* name)
{
  vtkSMSessionProxyManager* pxm = hierarchy->GetSessionProxyManager();
  vtkSmartPointer<vtkSMSourceProxy> reducer;
  reducer.TakeReference(
    vtkSMSourceProxy::SafeDownCast(pxm->NewProxy("filters", "ReductionFilter")));
  vtkSmartPointer<vtkSMSourceProxy> mover;
  mover.TakeReference(
    vtkSMSourceProxy::SafeDownCast(pxm->NewProxy("filters", "ClientServerMoveData")));
  if (!reducer || !mover)
  {
    return {};
  }
  const double time = viewTime(hierarchy);
  vtkSMPropertyHelper(reducer, "Input").Set(hierarchy, RegionsPort);
  vtkSMPropertyHelper(reducer, "PassThrough").Set(0);
  reducer->UpdateVTKObjects();
  reducer->UpdatePipeline(time);
  vtkSMPropertyHelper(mover, "Input").Set(reducer);
  vtkSMPropertyHelper(mover, "OutputDataType").Set(VTK_TABLE);
  mover->UpdateVTKObjects();
  mover->UpdatePipeline(time);
  auto* algorithm = vtkAlgorithm::SafeDownCast(mover->GetClientSideObject());
  vtkDataObject* table = algorithm ? algorithm->GetOutputDataObject(0) : nullptr;
  vtkAbstractArray* lines = table ? table->GetFieldData()->GetAbstractArray(name) : nullptr;
  std::vector<std::string> out;
  for (vtkIdType i = 0; lines && i < lines->GetNumberOfValues(); ++i)
  {
    out.push_back(lines->GetVariantValue(i).ToString());
  }
  return out;
}

/// (Read from the information the caller updated once: through a pvserver
/// each update is a round trip.)
std::vector<std::string> operationErrors(vtkSMSourceProxy* hierarchy)
{
  return stringValues(hierarchy, "OperationErrors");
}

std::vector<int> extentOf(vtkSMSourceProxy* hierarchy)
{
  vtkPVDataInformation* info = hierarchy->GetDataInformation(VolumePort);
  const int* e = info ? info->GetExtent() : nullptr;
  return e ? std::vector<int>(e, e + 6) : std::vector<int>(6, 0);
}

std::string scalarsUsed(vtkSMSourceProxy* hierarchy)
{
  const char* used = vtkSMPropertyHelper(hierarchy, "ScalarsUsed").GetAsString();
  return used ? used : "";
}

std::string listText(const std::vector<int>& values)
{
  std::string text = "[";
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    text += (i ? ", " : "") + std::to_string(values[i]);
  }
  return text + "]";
}
} // namespace

bool describe(vtkSMSourceProxy* hierarchy, Description& description, std::string& error)
{
  vtkPVXMLElement* hints = hierarchy ? hierarchy->GetHints() : nullptr;
  vtkPVXMLElement* e = hints ? hints->FindNestedElementByName("ExplorationFile") : nullptr;
  if (!e || !e->GetAttribute("format") || !e->GetAttribute("properties") ||
      !e->GetScalarAttribute("version", &description.Version))
  {
    error = "an exploration belongs to a Histogram Hierarchy filter, and this is none";
    return false;
  }
  description.Format = e->GetAttribute("format");
  std::istringstream names(e->GetAttribute("properties"));
  for (std::string name; names >> name;)
  {
    description.Properties.push_back(name);
  }
  return true;
}

bool readExploration(const std::string& text, const std::string& path,
  const Description& description, Exploration& exploration, std::string& error)
{
  if (nesting(text) > MaxNesting)
  {
    error = path + " is not an exploration file: it is nested too deeply";
    return false;
  }
  json record;
  try
  {
    record = json::parse(text);
  }
  catch (const json::exception& e)
  {
    error = path + " is not a readable exploration file: " + e.what();
    return false;
  }
  if (!record.is_object() || record.value("format", json()) != json(description.Format))
  {
    error = path + " is not a Graph Volume Explorer exploration (no \"format\": \"" +
            description.Format + "\")";
    return false;
  }
  const json version = record.value("version", json());
  if (!version.is_number_integer() || version.get<long long>() != description.Version)
  {
    error = path + " has exploration version " + version.dump() + "; this plugin reads version " +
            std::to_string(description.Version);
    return false;
  }
  const json properties = record.value("properties", json::object());
  if (!properties.is_object() || !stringList(record, "operations", exploration.Operations))
  {
    error = path + ": \"properties\" must be an object and \"operations\" a list of strings";
    return false;
  }
  for (const auto& [key, lines] : { std::make_pair("region_map", &exploration.RegionMap),
         std::make_pair("carried_regions", &exploration.CarriedRegions) })
  {
    if (!stringList(record, key, *lines))
    {
      error = path + ": \"" + key + "\" must be a list of strings";
      return false;
    }
  }
  for (const auto& item : properties.items())
  {
    const auto& known = description.Properties;
    if (std::find(known.begin(), known.end(), item.key()) == known.end())
    {
      error = path + ": unknown property " + item.key();
      return false;
    }
    RecordedValue value;
    if (!recordedValue(item.key(), item.value(), value))
    {
      error = path + ": property " + item.key() + " = " + item.value().dump() +
              " is refused: it takes numbers, texts or a list of them";
      return false;
    }
    exploration.Properties.push_back(value);
  }
  for (const auto& [what, lines] : { std::make_pair("operation", &exploration.Operations),
         std::make_pair("region map line", &exploration.RegionMap) })
  {
    for (std::size_t i = 0; i < lines->size(); ++i)
    {
      const long code = controlCharacter((*lines)[i]);
      if (code >= 0)
      {
        error = path + ": " + what + " " + std::to_string(i + 1) + " " + json((*lines)[i]).dump() +
                " holds the control character " + codePoint(code);
        return false;
      }
    }
  }
  const json volume = record.value("volume", json::object());
  if (volume.is_object())
  {
    const json extent = volume.value("extent", json());
    if (extent.is_array() && extent.size() == 6 &&
        std::all_of(
          extent.begin(), extent.end(), [](const json& v) { return v.is_number_integer(); }))
    {
      exploration.Extent = extent.get<std::vector<int>>();
    }
    const json scalars = volume.value("scalars", json());
    exploration.Scalars = scalars.is_string() ? scalars.get<std::string>() : "";
  }
  return true;
}

bool setExploration(vtkSMSourceProxy* hierarchy, const std::string& path,
  const Exploration& exploration, bool carryOver, std::string& error)
{
  // Every value checked before anything is set: all or nothing.
  std::vector<std::pair<vtkSMProperty*, std::vector<double>>> numbers;
  std::vector<std::pair<vtkSMProperty*, std::string>> arrays;
  for (const RecordedValue& value : exploration.Properties)
  {
    vtkSMProperty* p = hierarchy->GetProperty(value.Name.c_str());
    std::string why;
    if (!p)
    {
      why = "the filter has no such property";
    }
    else if (isArraySelection(p))
    {
      // An array left unchosen keeps the filter's choice; a carry-over
      // keeps this filter's arrays; SecondArray is read only on its axis.
      if (value.Null || carryOver ||
          (value.Name == "SecondArray" && !secondArrayRead(hierarchy, exploration)))
      {
        continue;
      }
      if (checkArray(hierarchy, value, why))
      {
        arrays.emplace_back(p, value.Elements[1].Text);
        continue;
      }
    }
    else
    {
      std::vector<double> v;
      if (numbersFor(p, value, v, why))
      {
        numbers.emplace_back(p, v);
        continue;
      }
    }
    error = path + ": property " + value.Name + " = " + value.Json + " is refused: " + why;
    return false;
  }
  for (const auto& [p, v] : numbers)
  {
    vtkSMPropertyHelper helper(p);
    for (std::size_t i = 0; i < v.size(); ++i)
    {
      helper.Set(static_cast<unsigned int>(i), v[i]);
    }
  }
  for (const auto& [p, name] : arrays)
  {
    vtkSMPropertyHelper(p).SetInputArrayToProcess(vtkDataObject::POINT, name.c_str());
  }
  setStringValues(
    hierarchy, "CarriedRegions", carryOver ? exploration.RegionMap : exploration.CarriedRegions);
  setStringValues(
    hierarchy, "Operations", carryOver ? std::vector<std::string>() : exploration.Operations);
  hierarchy->UpdateVTKObjects();
  hierarchy->UpdatePipeline(viewTime(hierarchy));
  hierarchy->UpdatePropertyInformation(); // what loadNotes / carryOverNotes read
  return true;
}

bool recordExploration(vtkSMSourceProxy* hierarchy, const Description& description,
  const std::string& path, std::string& text, std::string& error)
{
  hierarchy->UpdatePipeline(viewTime(hierarchy));
  hierarchy->UpdatePropertyInformation(); // ScalarsUsed
  json properties = json::object();
  std::string notFinite;
  for (const std::string& name : description.Properties)
  {
    bool finite = true;
    properties[name] = recorded(hierarchy, name, finite);
    if (!finite)
    {
      notFinite += (notFinite.empty() ? "" : ", ") + name;
    }
  }
  if (!notFinite.empty())
  {
    error = path + " not written: " + notFinite +
            (notFinite.find(',') == std::string::npos ? " is" : " are") +
            " no finite number (JSON has none for it)";
    return false;
  }
  const std::vector<int> extent = extentOf(hierarchy);
  // Voxels from the whole extent: under MPI the data information adds up
  // the ranks' pieces, which share their border planes.
  long long voxels = 1;
  for (int a = 0; a < 3; ++a)
  {
    voxels *= std::max(0, extent[2 * a + 1] - extent[2 * a] + 1);
  }
  json record = json::object();
  record["format"] = description.Format;
  record["version"] = description.Version;
  record["volume"] = { { "extent", extent }, { "voxels", voxels },
    { "scalars", scalarsUsed(hierarchy) } };
  record["properties"] = properties;
  record["operations"] = stringValues(hierarchy, "Operations");
  // The regions by what they are, for a carry-over to another volume, and
  // the map the operations were made after.
  record["region_map"] = regionsFieldLines(hierarchy, "RegionMap");
  record["carried_regions"] = stringValues(hierarchy, "CarriedRegions");
  text = record.dump(2) + "\n";
  return true;
}

std::vector<std::string> loadNotes(vtkSMSourceProxy* hierarchy, const Exploration& exploration)
{
  std::vector<std::string> notes;
  const std::vector<int> extent = extentOf(hierarchy);
  if (!exploration.Extent.empty() && exploration.Extent != extent)
  {
    notes.push_back("recorded on a volume of extent " + listText(exploration.Extent) +
                    "; this one is " + listText(extent) + ": operations may mean other regions");
  }
  const std::string scalars = scalarsUsed(hierarchy);
  if (!exploration.Scalars.empty() && exploration.Scalars != scalars)
  {
    notes.push_back(
      "recorded with scalars '" + exploration.Scalars + "'; this filter uses '" + scalars + "'");
  }
  for (const std::string& e : operationErrors(hierarchy))
  {
    notes.push_back(e);
  }
  return notes;
}

std::vector<std::string> carryOverNotes(vtkSMSourceProxy* hierarchy)
{
  std::vector<std::string> notes = regionsFieldLines(hierarchy, "CarryOverReport");
  for (const std::string& e : operationErrors(hierarchy))
  {
    notes.push_back(e);
  }
  return notes;
}

} // namespace regionsession
} // namespace gve
