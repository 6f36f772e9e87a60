// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkRegionPicker
 * @brief   The region a user sees at a pixel of the 3D view.
 *
 * Input: port 0 of vtkHistogramHierarchy (RegionId per voxel, and the
 * field arrays RegionLabelIds / RegionLabelOpacities: the visible regions
 * and the opacities they are drawn with). The ray through the pixel (the
 * camera and the view's size as ParaView's render view has them, display
 * coordinates from the bottom left) is sampled every half of the opacity
 * unit distance; the samples are composited front to back as the volume
 * rendering does, and the region whose sample first brings the ray to half
 * of its final opacity is the one picked (gve::compositePick). Under MPI
 * each rank samples its piece and the ranks exchange their samples.
 *
 * Output: a table of one row on rank 0 (none on the others): Region (-1:
 * the ray gathers no visible opacity), Depth (world units from the
 * camera), Point (where the region shows most), Opacity (the ray's
 * accumulated opacity), Share (the region's share of it).
 */
#ifndef vtkRegionPicker_h
#define vtkRegionPicker_h

#include "vtkRegionOutputsModule.h" // for export macro
#include "vtkTableAlgorithm.h"

class VTKREGIONOUTPUTS_EXPORT vtkRegionPicker : public vtkTableAlgorithm
{
public:
  static vtkRegionPicker* New();
  vtkTypeMacro(vtkRegionPicker, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetVector3Macro(CameraPosition, double);
  vtkGetVector3Macro(CameraPosition, double);
  vtkSetVector3Macro(CameraFocalPoint, double);
  vtkGetVector3Macro(CameraFocalPoint, double);
  vtkSetVector3Macro(CameraViewUp, double);
  vtkGetVector3Macro(CameraViewUp, double);
  vtkSetMacro(CameraViewAngle, double);
  vtkGetMacro(CameraViewAngle, double);
  vtkSetMacro(CameraParallelProjection, bool);
  vtkGetMacro(CameraParallelProjection, bool);
  vtkSetMacro(CameraParallelScale, double);
  vtkGetMacro(CameraParallelScale, double);
  /// The view's size in pixels.
  vtkSetVector2Macro(ViewSize, int);
  vtkGetVector2Macro(ViewSize, int);
  /// The pixel: x from the left, y from the bottom.
  vtkSetVector2Macro(Pixel, double);
  vtkGetVector2Macro(Pixel, double);
  /// The distance over which a region's opacity is what the exploration
  /// gives it (the representation's ScalarOpacityUnitDistance); 0: the
  /// input's smallest spacing, as the region rendering sets it.
  vtkSetMacro(OpacityUnitDistance, double);
  vtkGetMacro(OpacityUnitDistance, double);

  ///@{
  /// The latest pick, on every rank (information properties: what the GUI
  /// and pick_region read; the output table holds the same on rank 0).
  vtkGetMacro(PickedRegion, int);
  vtkGetVector3Macro(PickedPoint, double);
  vtkGetMacro(PickedShare, double);
  ///@}

protected:
  vtkRegionPicker();
  ~vtkRegionPicker() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double CameraPosition[3] = { 0, 0, 1 };
  double CameraFocalPoint[3] = { 0, 0, 0 };
  double CameraViewUp[3] = { 0, 1, 0 };
  double CameraViewAngle = 30.0;
  bool CameraParallelProjection = false;
  double CameraParallelScale = 1.0;
  int ViewSize[2] = { 300, 300 };
  double Pixel[2] = { 150, 150 };
  double OpacityUnitDistance = 0.0;
  int PickedRegion = -1;
  double PickedPoint[3] = { 0, 0, 0 };
  double PickedShare = 0.0;

private:
  vtkRegionPicker(const vtkRegionPicker&) = delete;
  void operator=(const vtkRegionPicker&) = delete;
};

#endif
