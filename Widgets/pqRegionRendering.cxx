// SPDX-License-Identifier: BSD-3-Clause
#include "pqRegionRendering.h"

#include "pqActiveObjects.h"
#include "pqApplicationCore.h"
#include "pqPipelineSource.h"
#include "pqRenderView.h"
#include "pqUndoStack.h"
#include "pqView.h"

#include <QDateTime>
#include <QFile>
#include <QPointer>
#include <QTextStream>
#include <QTimer>

#include "vtkCommand.h"
#include "vtkDataObject.h"
#include "vtkRenderWindow.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMRegionRenderingHelper.h"
#include "vtkSMRenderViewProxy.h"
#include "vtkSMSourceProxy.h"
#include "vtkSMViewProxy.h"

#include <string>

void pqRegionRendering::show(pqPipelineSource* hierarchy, pqView* view, Mode mode)
{
  if (!hierarchy || !view)
  {
    return;
  }
  // Setting up the display is part of showing the filter, not a step of
  // the exploration: it stays off Edit > Undo.
  BEGIN_UNDO_EXCLUDE();
  pqRegionRendering::setUp(hierarchy, view, mode);
  END_UNDO_EXCLUDE();
  view->resetDisplay();
  view->render();
}

void pqRegionRendering::setUp(pqPipelineSource* hierarchy, pqView* view, Mode mode)
{
  std::string error;
  // The GUI hides the filter's input, as ParaView does on a filter's Apply.
  if (!vtkSMRegionRenderingHelper::SetUp(vtkSMSourceProxy::SafeDownCast(hierarchy->getProxy()),
        view->getViewProxy(),
        mode == Flat ? vtkSMRegionRenderingHelper::FLAT : vtkSMRegionRenderingHelper::SHADED, -1,
        -1.0, true, error))
  {
    qWarning("Histogram Explorer: the regions are not shown: %s", error.c_str());
  }
}

void pqRegionRendering::firstUpdate(pqPipelineSource* source, Mode mode)
{
  vtkSMProxy* proxy = source->getProxy();
  vtkSMPropertyHelper scalars(proxy, "Scalars");
  const char* chosen = scalars.GetNumberOfElements() >= 5 ? scalars.GetAsString(4) : nullptr;
  if (!chosen || !*chosen)
  {
    proxy->UpdatePropertyInformation();
    const char* used = vtkSMPropertyHelper(proxy, "ScalarsUsed").GetAsString();
    if (used && *used)
    {
      BEGIN_UNDO_EXCLUDE();
      scalars.SetInputArrayToProcess(vtkDataObject::POINT, used);
      proxy->UpdateVTKObjects();
      END_UNDO_EXCLUDE();
      source->setModifiedState(pqProxy::UNMODIFIED);
    }
  }
  QPointer<pqPipelineSource> later(source);
  QTimer::singleShot(0, source,
    [later, mode]()
    {
      if (later)
      {
        pqRegionRendering::show(later, pqActiveObjects::instance().activeView(), mode);
      }
    });
}

namespace
{
/// Appends, once the view has drawn its next frame, the milliseconds from
/// a click to it.
class ClickTiming
{
public:
  ClickTiming(vtkRenderWindow* window, qint64 startedMs, const QString& log)
    : Window(window)
    , Started(startedMs)
    , Log(log)
  {
    this->Observer = window->AddObserver(vtkCommand::EndEvent, this, &ClickTiming::frameDrawn);
  }

private:
  void frameDrawn(vtkObject*, unsigned long, void*)
  {
    QFile file(this->Log);
    if (file.open(QIODevice::Append | QIODevice::Text))
    {
      QTextStream out(&file);
      const int* size = this->Window->GetSize();
      out << "image " << QDateTime::currentMSecsSinceEpoch() - this->Started << " view " << size[0]
          << "x" << size[1] << "\n";
    }
    this->Window->RemoveObserver(this->Observer);
    delete this;
  }

  vtkRenderWindow* Window;
  qint64 Started;
  QString Log;
  unsigned long Observer = 0;
};
} // namespace

void pqRegionRendering::renderAfterChange(qint64 startedMs)
{
  auto* view = qobject_cast<pqRenderView*>(pqActiveObjects::instance().activeView());
  const QString log = qEnvironmentVariable("GVE_CLICK_TIMING_LOG");
  if (view && !log.isEmpty())
  {
    new ClickTiming(view->getRenderViewProxy()->GetRenderWindow(), startedMs, log);
  }
  pqApplicationCore::instance()->render();
}
