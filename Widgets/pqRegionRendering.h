// SPDX-License-Identifier: BSD-3-Clause
#pragma once

class pqPipelineSource;
class pqView;

/// Shows a Histogram Hierarchy's Volume output the way the Python module's
/// show_regions() does (keep the two in step): a volume coloured straight
/// from the RGBA RegionColor array (Map Scalars off, identity opacity
/// function that is never rescaled), nearest sampling so region colours do
/// not bleed into each other, shading off, and the input hidden.
namespace pqRegionRendering
{
void show(pqPipelineSource* hierarchy, pqView* view);
}
