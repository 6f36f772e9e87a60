// SPDX-License-Identifier: BSD-3-Clause
#include "pqExplorationFiles.h"

#include "pqOutputPort.h"
#include "pqPipelineSource.h"
#include "pqUndoStack.h"

#include "vtkAbstractArray.h"
#include "vtkAlgorithm.h"
#include "vtkDataObject.h"
#include "vtkFieldData.h"
#include "vtkPVDataInformation.h"
#include "vtkPVXMLElement.h"
#include "vtkSMDomain.h"
#include "vtkSMEnumerationDomain.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMPropertyIterator.h"
#include "vtkSMProxyManager.h"
#include "vtkSMSessionProxyManager.h"
#include "vtkSMSourceProxy.h"
#include "vtkSMStringVectorProperty.h"
#include "vtkSMVectorProperty.h"
#include "vtkSMWriterFactory.h"
#include "vtkSMWriterProxy.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <algorithm>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>

namespace
{

/// The filter's XML hint ExplorationFile, the one description of the file
/// the Python module reads too: an attribute of it ("" when missing).
QString explorationHint(vtkSMProxy* proxy, const char* attribute)
{
  vtkPVXMLElement* hints = proxy->GetHints();
  vtkPVXMLElement* e = hints ? hints->FindNestedElementByName("ExplorationFile") : nullptr;
  return e && e->GetAttribute(attribute) ? QString(e->GetAttribute(attribute)) : QString();
}

QStringList recordedProperties(vtkSMProxy* proxy)
{
  return explorationHint(proxy, "properties").split(' ', Qt::SkipEmptyParts);
}

bool isArraySelection(vtkSMProperty* p)
{
  auto* s = vtkSMStringVectorProperty::SafeDownCast(p);
  return s && s->GetNumberOfElements() == 5;
}

/// A property's value as the Python module records it: array selections as
/// ["POINTS", name] (null when unset), enumerations by their text, numbers
/// as numbers (a list when there are several).
QJsonValue recorded(vtkSMProxy* proxy, const char* name)
{
  vtkSMProperty* p = proxy->GetProperty(name);
  if (isArraySelection(p))
  {
    const QString array = vtkSMPropertyHelper(p).GetAsString(4);
    return array.isEmpty() ? QJsonValue() : QJsonArray{ "POINTS", array };
  }
  vtkSMPropertyHelper helper(p);
  auto* enumeration = p ? p->FindDomain<vtkSMEnumerationDomain>() : nullptr;
  QJsonArray values;
  for (unsigned int i = 0; i < helper.GetNumberOfElements(); ++i)
  {
    if (enumeration && enumeration->GetEntryTextForValue(helper.GetAsInt(i)))
    {
      values.append(enumeration->GetEntryTextForValue(helper.GetAsInt(i)));
    }
    else
    {
      values.append(helper.GetAsDouble(i));
    }
  }
  return values.size() == 1 ? values[0] : QJsonValue(values);
}

/// Sets a recorded value back; false (nothing set) when it does not fit.
bool restore(vtkSMProxy* proxy, const char* name, const QJsonValue& value)
{
  vtkSMProperty* p = proxy->GetProperty(name);
  if (!p || value.isNull())
  {
    return p != nullptr; // null: an array left unchosen, keep the filter's
  }
  if (isArraySelection(p))
  {
    const QJsonArray a = value.toArray();
    if (a.size() != 2 || !a[1].isString())
    {
      return false;
    }
    vtkSMPropertyHelper(p).SetInputArrayToProcess(
      vtkDataObject::FIELD_ASSOCIATION_POINTS, a[1].toString().toUtf8().data());
    return true;
  }
  const QJsonArray values = value.isArray() ? value.toArray() : QJsonArray{ value };
  vtkSMPropertyHelper helper(p);
  if (static_cast<unsigned int>(values.size()) != helper.GetNumberOfElements())
  {
    return false;
  }
  auto* enumeration = p->FindDomain<vtkSMEnumerationDomain>();
  for (int i = 0; i < values.size(); ++i)
  {
    if (values[i].isString() && enumeration)
    {
      int valid = 0;
      const int v = enumeration->GetEntryValue(values[i].toString().toUtf8().data(), valid);
      if (!valid)
      {
        return false;
      }
      helper.Set(i, v);
    }
    else if (values[i].isDouble())
    {
      helper.Set(i, values[i].toDouble());
    }
    else
    {
      return false;
    }
  }
  return true;
}

/// A string array of the filter's Regions table's field data (RegionMap,
/// CarryOverReport), brought to this client from rank 0 the way
/// graph_volume_explorer.fetch brings it (servermanager.Fetch: a reduction
/// to rank 0, then a move to the client): the region map is too large for
/// an information property, which ParaView would copy into state files.
QStringList regionsFieldLines(pqPipelineSource* hierarchy, const char* name)
{
  constexpr unsigned int RegionsPort = 2;
  vtkSMProxy* proxy = hierarchy->getProxy();
  vtkSMSessionProxyManager* pxm = proxy->GetSessionProxyManager();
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
  vtkSMPropertyHelper(reducer, "Input").Set(proxy, RegionsPort);
  vtkSMPropertyHelper(reducer, "PassThrough").Set(0);
  reducer->UpdateVTKObjects();
  reducer->UpdatePipeline();
  vtkSMPropertyHelper(mover, "Input").Set(reducer);
  vtkSMPropertyHelper(mover, "OutputDataType").Set(VTK_TABLE);
  mover->UpdateVTKObjects();
  mover->UpdatePipeline();
  auto* algorithm = vtkAlgorithm::SafeDownCast(mover->GetClientSideObject());
  vtkDataObject* table = algorithm ? algorithm->GetOutputDataObject(0) : nullptr;
  vtkAbstractArray* lines = table ? table->GetFieldData()->GetAbstractArray(name) : nullptr;
  QStringList out;
  for (vtkIdType i = 0; lines && i < lines->GetNumberOfValues(); ++i)
  {
    out.append(QString::fromStdString(lines->GetVariantValue(i).ToString()));
  }
  return out;
}

QJsonArray toJson(const QStringList& lines)
{
  QJsonArray a;
  for (const QString& l : lines)
  {
    a.append(l);
  }
  return a;
}

QStringList stringValues(vtkSMProxy* proxy, const char* name)
{
  vtkSMPropertyHelper helper(proxy, name);
  QStringList out;
  for (unsigned int i = 0; i < helper.GetNumberOfElements(); ++i)
  {
    out.append(QString::fromUtf8(helper.GetAsString(i)));
  }
  return out;
}

void setStringValues(vtkSMProxy* proxy, const char* name, const QJsonArray& values)
{
  vtkSMPropertyHelper helper(proxy, name);
  helper.SetNumberOfElements(static_cast<unsigned int>(values.size()));
  for (int i = 0; i < values.size(); ++i)
  {
    helper.Set(static_cast<unsigned int>(i), values[i].toString().toUtf8().data());
  }
}

/// Whether value is a list of strings (or absent).
bool isStringList(const QJsonValue& value)
{
  if (value.isUndefined())
  {
    return true;
  }
  if (!value.isArray())
  {
    return false;
  }
  const QJsonArray a = value.toArray();
  return std::all_of(a.begin(), a.end(), [](const QJsonValue& v) { return v.isString(); });
}

QJsonArray extentOf(pqPipelineSource* source)
{
  vtkPVDataInformation* info = source->getOutputPort(0)->getDataInformation();
  QJsonArray extent;
  for (int i = 0; i < 6; ++i)
  {
    extent.append(info ? info->GetExtent()[i] : 0);
  }
  return extent;
}

} // namespace

namespace pqExplorationFiles
{

QString exportRegions(pqPipelineSource* hierarchy, const QString& path, QString* placement)
{
  auto* source = vtkSMSourceProxy::SafeDownCast(hierarchy->getProxy());
  vtkSMWriterFactory* factory = vtkSMProxyManager::GetProxyManager()->GetWriterFactory();
  vtkSmartPointer<vtkSMProxy> writer;
  writer.TakeReference(factory->CreateWriter(path.toUtf8().data(), source, 0));
  if (!writer || QString(writer->GetXMLName()) != "RegionLabelMapWriter")
  {
    return QObject::tr("ParaView has no Region Label Map writer for '%1' (.seg.nrrd, .nrrd, .mha)")
      .arg(path);
  }
  vtkSMPropertyHelper(writer, "FileName").Set(path.toUtf8().data());
  writer->UpdateVTKObjects();
  vtkSMSourceProxy::SafeDownCast(writer)->UpdatePipeline();
  writer->UpdatePropertyInformation();
  if (placement)
  {
    *placement = QString::fromUtf8(vtkSMPropertyHelper(writer, "Placement").GetAsString());
  }
  return QString::fromUtf8(vtkSMPropertyHelper(writer, "LastError").GetAsString());
}

QString saveExploration(pqPipelineSource* hierarchy, const QString& path)
{
  vtkSMProxy* proxy = hierarchy->getProxy();
  QJsonObject properties;
  for (const QString& name : recordedProperties(proxy))
  {
    properties[name] = recorded(proxy, name.toUtf8().data());
  }
  const QJsonArray operations = toJson(stringValues(proxy, "Operations"));
  // Voxels from the whole extent: under MPI the data information adds up
  // the ranks' pieces, which share their border planes.
  vtkPVDataInformation* info = hierarchy->getOutputPort(0)->getDataInformation();
  double voxels = 0.0;
  if (info)
  {
    const int* e = info->GetExtent();
    voxels = 1.0;
    for (int a = 0; a < 3; ++a)
    {
      voxels *= std::max(0, e[2 * a + 1] - e[2 * a] + 1);
    }
  }
  QJsonObject volume{ { "extent", extentOf(hierarchy) }, { "voxels", voxels },
    { "scalars", QString(vtkSMPropertyHelper(proxy, "ScalarsUsed").GetAsString()) } };
  // As save_exploration: the regions by what they are, for Apply Exploration
  // on another volume, and the map the operations were made after.
  const QJsonObject record{ { "format", explorationHint(proxy, "format") },
    { "version", explorationHint(proxy, "version").toInt() }, { "volume", volume },
    { "properties", properties }, { "operations", operations },
    { "region_map", toJson(regionsFieldLines(hierarchy, "RegionMap")) },
    { "carried_regions", toJson(stringValues(proxy, "CarriedRegions")) } };
  // Whole or not at all: QSaveFile writes a temporary beside the target and
  // renames it over the target on commit, so a full disk leaves the old
  // exploration as it was.
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly))
  {
    return QObject::tr("cannot write '%1': %2").arg(path, file.errorString());
  }
  const QByteArray text = QJsonDocument(record).toJson(QJsonDocument::Indented);
  if (file.write(text) != text.size() || !file.commit())
  {
    return QObject::tr("'%1' not written: %2").arg(path, file.errorString());
  }
  return QString();
}

namespace
{

/// The exploration file's record, every part checked before anything
/// changes; false with *error naming what is wrong.
bool readExploration(
  pqPipelineSource* hierarchy, const QString& path, QJsonObject* record, QString* error)
{
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly))
  {
    *error = QObject::tr("cannot read '%1': %2").arg(path, file.errorString());
    return false;
  }
  QJsonParseError parse;
  const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &parse);
  *record = doc.object();
  const QString format = explorationHint(hierarchy->getProxy(), "format");
  const int version = explorationHint(hierarchy->getProxy(), "version").toInt();
  if (parse.error != QJsonParseError::NoError || record->value("format").toString() != format)
  {
    *error = QObject::tr("'%1' is not a Graph Volume Explorer exploration (no \"format\": \"%2\")")
               .arg(path, format);
    return false;
  }
  if (record->value("version") != QJsonValue(version))
  {
    *error = QObject::tr("'%1' has exploration version %2; this plugin reads version %3")
               .arg(path)
               .arg(record->value("version").toVariant().toString())
               .arg(version);
    return false;
  }
  const QJsonObject properties = record->value("properties").toObject();
  const QStringList known = recordedProperties(hierarchy->getProxy());
  for (auto it = properties.begin(); it != properties.end(); ++it)
  {
    if (!known.contains(it.key()))
    {
      *error = QObject::tr("'%1': unknown property %2").arg(path, it.key());
      return false;
    }
  }
  for (const char* list : { "operations", "region_map", "carried_regions" })
  {
    if (!isStringList(record->value(list)))
    {
      *error = QObject::tr("'%1': \"%2\" must be a list of strings").arg(path, list);
      return false;
    }
  }
  return true;
}

/// Sets the recorded properties (arrays too, or not), CarriedRegions and
/// Operations as one undo step, and updates.
void setExploration(pqPipelineSource* hierarchy, const QJsonObject& properties, bool arrays,
  const QJsonArray& carried, const QJsonArray& operations, const QString& undoName,
  QStringList* notes)
{
  vtkSMProxy* proxy = hierarchy->getProxy();
  BEGIN_UNDO_SET(undoName);
  for (auto it = properties.begin(); it != properties.end(); ++it)
  {
    if (!arrays && isArraySelection(proxy->GetProperty(it.key().toUtf8().data())))
    {
      continue; // this filter keeps its own array
    }
    if (!restore(proxy, it.key().toUtf8().data(), it.value()))
    {
      notes->append(
        QObject::tr("property %1: the recorded value does not fit, kept the current one")
          .arg(it.key()));
    }
  }
  setStringValues(proxy, "CarriedRegions", carried);
  setStringValues(proxy, "Operations", operations);
  proxy->UpdateVTKObjects();
  END_UNDO_SET();
  hierarchy->updatePipeline();
}

QStringList operationErrors(vtkSMProxy* proxy)
{
  proxy->UpdatePropertyInformation();
  return stringValues(proxy, "OperationErrors");
}

} // namespace

bool loadExploration(
  pqPipelineSource* hierarchy, const QString& path, QString* error, QStringList* notes)
{
  QJsonObject record;
  if (!readExploration(hierarchy, path, &record, error))
  {
    return false;
  }
  setExploration(hierarchy, record.value("properties").toObject(), true,
    record.value("carried_regions").toArray(), record.value("operations").toArray(),
    QObject::tr("Load Exploration"), notes);
  const QJsonArray recordedExtent = record.value("volume").toObject().value("extent").toArray();
  if (!recordedExtent.isEmpty() && recordedExtent != extentOf(hierarchy))
  {
    notes->append(
      QObject::tr("recorded on a volume of another extent: operations may mean other regions"));
  }
  *notes += operationErrors(hierarchy->getProxy());
  return true;
}

bool applyExploration(
  pqPipelineSource* hierarchy, const QString& path, QString* error, QStringList* notes)
{
  QJsonObject record;
  if (!readExploration(hierarchy, path, &record, error))
  {
    return false;
  }
  const QJsonArray map = record.value("region_map").toArray();
  if (map.isEmpty())
  {
    *error = QObject::tr("'%1' has no region map (written before carry-over existed): Load "
                         "Exploration replays it on the volume it was made on")
               .arg(path);
    return false;
  }
  setExploration(hierarchy, record.value("properties").toObject(), false, map, QJsonArray(),
    QObject::tr("Apply Exploration"), notes);
  *notes += regionsFieldLines(hierarchy, "CarryOverReport");
  *notes += operationErrors(hierarchy->getProxy());
  return true;
}

} // namespace pqExplorationFiles
