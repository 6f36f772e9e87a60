// SPDX-License-Identifier: BSD-3-Clause
#include "pqRegionRendering.h"

#include "pqActiveObjects.h"
#include "pqApplicationCore.h"
#include "pqDataRepresentation.h"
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
#include "vtkRenderer.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMRegionRenderingHelper.h"
#include "vtkSMRenderViewProxy.h"
#include "vtkSMSourceProxy.h"
#include "vtkSMViewProxy.h"
#include "vtkSmartPointer.h"

#include <string>

namespace
{
/// Appends, once the view has drawn the frames of a change, the
/// milliseconds from a click to each: `first` names the first (the quick
/// one when there is one), "full" the full-quality frame after a quick one.
class ClickTiming
{
public:
  ClickTiming(
    vtkRenderWindow* window, qint64 startedMs, const QString& log, int frames, const char* first)
    : Window(window)
    , Started(startedMs)
    , Log(log)
    , Frames(frames)
    , First(first)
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
      out << (this->Drawn == 0 ? this->First : "full") << " "
          << QDateTime::currentMSecsSinceEpoch() - this->Started << " view " << size[0] << "x"
          << size[1] << "\n";
    }
    if (++this->Drawn == this->Frames)
    {
      this->Window->RemoveObserver(this->Observer);
      delete this;
    }
  }

  vtkRenderWindow* Window;
  qint64 Started;
  QString Log;
  int Frames;
  const char* First;
  int Drawn = 0;
  unsigned long Observer = 0;
};

/// The file GVE_CLICK_TIMING_LOG names ("" when unset).
QString timingLog()
{
  return qEnvironmentVariable("GVE_CLICK_TIMING_LOG");
}
} // namespace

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
  auto* renderView = qobject_cast<pqRenderView*>(view);
  if (renderView && !timingLog().isEmpty())
  {
    // The region picture's first frame, as milliseconds since the epoch
    // (benchmark_clicks.sh times the first Apply from its own mark).
    new ClickTiming(
      renderView->getRenderViewProxy()->GetRenderWindow(), 0, timingLog(), 1, "shown");
  }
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
/// The hierarchy's representation in `view` when it is a visible, shaded
/// volume: the one rendering a quick frame makes faster.
vtkSMProxy* shadedVolume(pqPipelineSource* hierarchy, pqView* view)
{
  pqDataRepresentation* representation =
    hierarchy ? hierarchy->getRepresentation(0, view) : nullptr;
  if (!representation || !representation->isVisible())
  {
    return nullptr;
  }
  vtkSMProxy* proxy = representation->getProxy();
  if (!proxy->GetProperty("Shade") || !proxy->GetProperty("Representation"))
  {
    return nullptr;
  }
  const char* drawn = vtkSMPropertyHelper(proxy, "Representation").GetAsString();
  const bool volume = drawn && std::string(drawn) == "Volume";
  return volume && vtkSMPropertyHelper(proxy, "Shade").GetAsInt() == 1 ? proxy : nullptr;
}

void setShade(vtkSMProxy* representation, int shade)
{
  // A rendering detail of one frame, not a step of the exploration.
  BEGIN_UNDO_EXCLUDE();
  vtkSMPropertyHelper(representation, "Shade").Set(shade);
  representation->UpdateVTKObjects();
  END_UNDO_EXCLUDE();
}

/// A quick frame is drawn only when the view's last frame took longer than
/// this: on a GPU (or a small view) the full frame is itself the quick one,
/// and a second frame would only delay it.
constexpr double QuickFrameAboveSeconds = 0.5;
} // namespace

void pqRegionRendering::renderAfterChange(pqPipelineSource* hierarchy, qint64 startedMs)
{
  auto* view = qobject_cast<pqRenderView*>(pqActiveObjects::instance().activeView());
  vtkRenderer* renderer = view ? view->getRenderViewProxy()->GetRenderer() : nullptr;
  const bool slow = renderer && renderer->GetLastRenderTimeInSeconds() > QuickFrameAboveSeconds;
  vtkSMProxy* shaded = slow ? shadedVolume(hierarchy, view) : nullptr;
  if (view && !timingLog().isEmpty())
  {
    new ClickTiming(view->getRenderViewProxy()->GetRenderWindow(), startedMs, timingLog(),
      shaded ? 2 : 1, "image");
  }
  if (!shaded)
  {
    pqApplicationCore::instance()->render();
    return;
  }
  // The change first in an unshaded frame (a software renderer draws it in
  // a quarter of the shaded frame's time: no gradient per sample), then the
  // full one, as ParaView drops quality while the camera moves. Queued, so
  // the dock's own update is drawn before either.
  QPointer<pqRenderView> target(view);
  vtkSmartPointer<vtkSMProxy> representation(shaded);
  QTimer::singleShot(0, view,
    [target, representation]()
    {
      if (!target)
      {
        return;
      }
      setShade(representation, 0);
      target->forceRender();
      setShade(representation, 1);
      pqApplicationCore::instance()->render();
    });
}
