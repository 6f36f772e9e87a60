// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <QObject>
#include <QPointer>

#include "vtkSmartPointer.h"

class pqPipelineSource;
class pqRenderView;
class pqView;
class vtkObject;
class vtkSMSourceProxy;

/// Ctrl+click in the active render view picks the region seen at that
/// pixel (the RegionPicker proxy, as graph_volume_explorer.pick_region: the
/// ray goes to the server as proxy properties, the region comes back as an
/// information property, so it works through a pvserver and under MPI).
/// Ctrl+Shift+click adds the region to the selection. The click does not
/// move the camera.
class pqRegionPicking : public QObject
{
  Q_OBJECT

public:
  explicit pqRegionPicking(QObject* parent = nullptr);
  ~pqRegionPicking() override;

  void setHierarchy(pqPipelineSource* hierarchy);

  /// The region at pixel (x, y) (display coordinates, origin bottom left)
  /// of the view, -1 where the ray meets no visible region; share: its
  /// share of the pixel's opacity.
  int pick(pqRenderView* view, int x, int y, double* share = nullptr);

Q_SIGNALS:
  void picked(int region, double share, bool addToSelection);

private Q_SLOTS:
  void watch(pqView* view);

private:
  void onLeftButtonPress(vtkObject* interactor, unsigned long, void*);
  void unwatch();

  QPointer<pqPipelineSource> Hierarchy;
  QPointer<pqRenderView> View;
  vtkObject* Interactor = nullptr;
  unsigned long Observer = 0;
  vtkSmartPointer<vtkSMSourceProxy> Picker;
};
