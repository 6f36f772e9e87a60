// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkRegionTransferFunction2D
 * @brief The regions of a Histogram Hierarchy as a 2D transfer function.
 *
 * A vtkPVTransferFunction2D whose image is not drawn from boxes but from
 * the regions of a vtkHistogramHierarchy: every (value, gradient magnitude)
 * pair gets the colour and opacity of the region its histogram bin belongs
 * to, deleted regions are transparent. Rendered by ParaView's volume
 * representation (UseTransfer2D, the filter's GradientMagnitude array as
 * the y axis), the original scalars are sampled linearly and shaded, so the
 * picture has smooth lit surfaces instead of voxel blocks, and every
 * exploration step only rebuilds this image, never the voxels.
 *
 * The image follows the filter: it is rebuilt whenever the filter has
 * executed (an operation, a colour, k, a highlight) and when a property of
 * its own changes. Boxes of the superclass are ignored.
 */
#pragma once

#include "vtkPVTransferFunction2D.h"
#include "vtkRegionTransferFunctionModule.h" // for export macro

class vtkHistogramHierarchy;

class VTKREGIONTRANSFERFUNCTION_EXPORT vtkRegionTransferFunction2D : public vtkPVTransferFunction2D
{
public:
  static vtkRegionTransferFunction2D* New();
  vtkTypeMacro(vtkRegionTransferFunction2D, vtkPVTransferFunction2D);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The filter whose regions this function shows (in this process; null
  /// on a client that only draws the user interface).
  void SetHierarchy(vtkHistogramHierarchy* hierarchy);
  vtkGetObjectMacro(Hierarchy, vtkHistogramHierarchy);

  /// The depth, in voxels (of the smallest spacing), over which a region
  /// absorbs its opacity. The mapper steps one smallest spacing per sample
  /// in still renders, so each sample's alpha is 1 - (1 - opacity)^(1 / N):
  /// the correction VTK applies to 1D transfer functions but not to 2D ones.
  vtkSetClampMacro(OpacityUnitVoxels, double, 0.01, 1000.0);
  vtkGetMacro(OpacityUnitVoxels, double);

  /// Smoothing of the image across region borders, in histogram bins
  /// (0: exact regions). It turns the speckle of voxels that noise moves
  /// across a border into a blend.
  vtkSetClampMacro(BorderSmoothing, double, 0.0, 8.0);
  vtkGetMacro(BorderSmoothing, double);

  void Build() override;
  vtkMTimeType GetMTime() override;

protected:
  vtkRegionTransferFunction2D();
  ~vtkRegionTransferFunction2D() override;

  vtkHistogramHierarchy* Hierarchy = nullptr;
  double OpacityUnitVoxels = 2.0;
  double BorderSmoothing = 1.0;

private:
  vtkRegionTransferFunction2D(const vtkRegionTransferFunction2D&) = delete;
  void operator=(const vtkRegionTransferFunction2D&) = delete;

  void HierarchyExecuted();
  unsigned long ObserverTag = 0;
  vtkTimeStamp RegionBuildTime;
};
