// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <QtGlobal>

class pqPipelineSource;
class pqView;

/// Shows a Histogram Hierarchy's Volume output in its regions through
/// vtkSMRegionRenderingHelper, the set-up the Python module's show_regions()
/// calls too (Shaded: the scalars through the region transfer function;
/// Flat: the RGBA RegionColor array), outside Edit > Undo; the input is
/// hidden and the camera reset, as on a filter's Apply.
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
/// After an exploration change: when `hierarchy`'s volume is shown shaded
/// in the active view and its last frame took over half a second (a
/// software renderer), a quick unshaded frame of the change, then the
/// full-quality frame; otherwise the views render (when idle, as ParaView's
/// own). With GVE_CLICK_TIMING_LOG naming a file, the milliseconds from
/// `startedMs` (the click) to the end of each frame are appended to it
/// (benchmark_clicks.sh reads them). (The view's InteractiveRender as the
/// quick frame was tried: after a change of the data it draws no volume at
/// all, ParaView's LOD data not being delivered yet.)
void renderAfterChange(pqPipelineSource* hierarchy, qint64 startedMs);
/// show() without the undo exclusion and the render.
void setUp(pqPipelineSource* hierarchy, pqView* view, Mode mode);
}
