// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <QtGlobal>

class pqPipelineSource;
class pqView;
class vtkSMProxy;

/// Shows a Histogram Hierarchy's Volume output the way the Python module's
/// show_regions() does (keep the two in step; the lighting both use comes
/// from the RegionTransferFunction2D proxy's XML hints):
/// - Shaded (default): the original scalars, linear and shaded, through the
///   RegionTransferFunction2D of the filter (y axis: GradientMagnitude);
/// - Flat: the RGBA RegionColor array as it is (Map Scalars off, identity
///   opacity never rescaled), nearest sampling, unshaded.
/// The input is hidden.
namespace pqRegionRendering
{
enum Mode
{
  Shaded,
  Flat
};
void show(pqPipelineSource* hierarchy, pqView* view, Mode mode = Shaded);
/// The filter's first update after its Apply: an empty Scalars (a filter
/// made before its input was updated, whose array domain saw no arrays)
/// takes the array the filter read, then, once the Apply has finished,
/// show() (ParaView's apply behaviour would otherwise put a colour legend
/// for the scalars over it).
void firstUpdate(pqPipelineSource* hierarchy, Mode mode);
/// After an exploration change: the views render (when idle, as
/// ParaView's own). With GVE_CLICK_TIMING_LOG naming a file, the
/// milliseconds from `startedMs` (the click) to the end of the active
/// render view's next frame are appended to it (benchmark_clicks.sh reads
/// them). (A quick frame first, the view's InteractiveRender, was tried: after
/// a change of the data it draws no volume at all, ParaView's LOD data not
/// being delivered yet, and with LOD off it took 1.6 s against 1.9 s.)
void renderAfterChange(qint64 startedMs);
/// show() without the undo exclusion and the render.
void setUp(pqPipelineSource* hierarchy, pqView* view, Mode mode);
/// The filter's region transfer function proxy, created and registered on
/// first use (one per filter, found again by name).
vtkSMProxy* transferFunction(pqPipelineSource* hierarchy);
}
