// SPDX-License-Identifier: BSD-3-Clause
#include "pqExplorationFiles.h"

#include "pqPipelineSource.h"
#include "pqUndoStack.h"

#include "vtkSMExplorationFileHelper.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxyManager.h"
#include "vtkSMSourceProxy.h"
#include "vtkSMWriterFactory.h"
#include "vtkSmartPointer.h"

#include <QObject>

namespace
{
/// Loads or carries over through vtkSMExplorationFileHelper (what the
/// Python module runs too) as one undo step.
bool readExploration(pqPipelineSource* hierarchy, const QString& path, bool carryOver,
  QString* error, QStringList* notes)
{
  BEGIN_UNDO_SET(carryOver ? QObject::tr("Apply Exploration") : QObject::tr("Load Exploration"));
  const auto result = vtkSMExplorationFileHelper::LoadFile(
    vtkSMSourceProxy::SafeDownCast(hierarchy->getProxy()), path.toUtf8().data(), carryOver);
  END_UNDO_SET();
  *error = QString::fromStdString(result.Error);
  for (const std::string& note : result.Notes)
  {
    notes->append(QString::fromStdString(note));
  }
  return result.Error.empty();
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
  return QString::fromStdString(vtkSMExplorationFileHelper::SaveFile(
    vtkSMSourceProxy::SafeDownCast(hierarchy->getProxy()), path.toUtf8().data())
                                  .Error);
}

bool loadExploration(
  pqPipelineSource* hierarchy, const QString& path, QString* error, QStringList* notes)
{
  return readExploration(hierarchy, path, false, error, notes);
}

bool applyExploration(
  pqPipelineSource* hierarchy, const QString& path, QString* error, QStringList* notes)
{
  return readExploration(hierarchy, path, true, error, notes);
}

} // namespace pqExplorationFiles
