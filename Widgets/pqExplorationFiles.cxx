// SPDX-License-Identifier: BSD-3-Clause
#include "pqExplorationFiles.h"

#include "pqOutputPort.h"
#include "pqPipelineSource.h"
#include "pqUndoStack.h"

#include "vtkDataObject.h"
#include "vtkPVDataInformation.h"
#include "vtkPVXMLElement.h"
#include "vtkSMDomain.h"
#include "vtkSMEnumerationDomain.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMPropertyIterator.h"
#include "vtkSMProxyManager.h"
#include "vtkSMSourceProxy.h"
#include "vtkSMStringVectorProperty.h"
#include "vtkSMVectorProperty.h"
#include "vtkSMWriterFactory.h"
#include "vtkSMWriterProxy.h"
#include "vtkSmartPointer.h"

#include <algorithm>

#include <QFile>
#include <QSaveFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace
{

const char* const Format = "graph-volume-explorer-exploration";

QStringList recordedProperties(vtkSMProxy* proxy)
{
  vtkPVXMLElement* hints = proxy->GetHints();
  vtkPVXMLElement* e = hints ? hints->FindNestedElementByName("ExplorationFile") : nullptr;
  return e && e->GetAttribute("properties")
    ? QString(e->GetAttribute("properties")).split(' ', Qt::SkipEmptyParts)
    : QStringList();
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

QString exportRegions(pqPipelineSource* hierarchy, const QString& path)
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
  QJsonArray operations;
  vtkSMPropertyHelper ops(proxy, "Operations");
  for (unsigned int i = 0; i < ops.GetNumberOfElements(); ++i)
  {
    operations.append(QString::fromUtf8(ops.GetAsString(i)));
  }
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
  const QJsonObject record{ { "format", Format }, { "version", 1 }, { "volume", volume },
    { "properties", properties }, { "operations", operations } };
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

bool loadExploration(
  pqPipelineSource* hierarchy, const QString& path, QString* error, QStringList* notes)
{
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly))
  {
    *error = QObject::tr("cannot read '%1': %2").arg(path, file.errorString());
    return false;
  }
  QJsonParseError parse;
  const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &parse);
  const QJsonObject record = doc.object();
  if (parse.error != QJsonParseError::NoError || record.value("format").toString() != Format)
  {
    *error = QObject::tr("'%1' is not a Graph Volume Explorer exploration (no \"format\": \"%2\")")
               .arg(path, Format);
    return false;
  }
  if (record.value("version").toInt() != 1)
  {
    *error = QObject::tr("'%1' has exploration version %2; this plugin reads version 1")
               .arg(path)
               .arg(record.value("version").toVariant().toString());
    return false;
  }
  const QJsonObject properties = record.value("properties").toObject();
  const QJsonArray operations = record.value("operations").toArray();
  const QStringList known = recordedProperties(hierarchy->getProxy());
  for (auto it = properties.begin(); it != properties.end(); ++it)
  {
    if (!known.contains(it.key()))
    {
      *error = QObject::tr("'%1': unknown property %2").arg(path, it.key());
      return false;
    }
  }
  for (const QJsonValue& line : operations)
  {
    if (!line.isString())
    {
      *error = QObject::tr("'%1': \"operations\" must be a list of strings").arg(path);
      return false;
    }
  }
  vtkSMProxy* proxy = hierarchy->getProxy();
  BEGIN_UNDO_SET(QObject::tr("Load Exploration"));
  for (auto it = properties.begin(); it != properties.end(); ++it)
  {
    if (!restore(proxy, it.key().toUtf8().data(), it.value()))
    {
      notes->append(QObject::tr("property %1: the recorded value does not fit, kept the current one")
                      .arg(it.key()));
    }
  }
  vtkSMPropertyHelper ops(proxy, "Operations");
  ops.SetNumberOfElements(static_cast<unsigned int>(operations.size()));
  for (int i = 0; i < operations.size(); ++i)
  {
    ops.Set(static_cast<unsigned int>(i), operations[i].toString().toUtf8().data());
  }
  proxy->UpdateVTKObjects();
  END_UNDO_SET();
  hierarchy->updatePipeline();
  const QJsonArray recordedExtent = record.value("volume").toObject().value("extent").toArray();
  if (!recordedExtent.isEmpty() && recordedExtent != extentOf(hierarchy))
  {
    notes->append(QObject::tr("recorded on a volume of another extent: operations may mean other regions"));
  }
  proxy->UpdatePropertyInformation();
  vtkSMPropertyHelper errors(proxy, "OperationErrors");
  for (unsigned int i = 0; i < errors.GetNumberOfElements(); ++i)
  {
    notes->append(QString::fromUtf8(errors.GetAsString(i)));
  }
  return true;
}

} // namespace pqExplorationFiles
