// SPDX-License-Identifier: BSD-3-Clause
#pragma once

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
/// show() without the undo exclusion and the render.
void setUp(pqPipelineSource* hierarchy, pqView* view, Mode mode);
/// The filter's region transfer function proxy, created and registered on
/// first use (one per filter, found again by name).
vtkSMProxy* transferFunction(pqPipelineSource* hierarchy);
}
