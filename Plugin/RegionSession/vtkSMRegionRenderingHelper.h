// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkSMRegionRenderingHelper
 * @brief Shows a Histogram Hierarchy's Volume output in its regions: the one
 * set-up the dock and the Python module's show_regions() share.
 *
 * Shaded (the default): the original scalars, sampled linearly and shaded,
 * coloured through the filter's RegionTransferFunction2D (x: the scalars the
 * filter read, y: its GradientMagnitude array or its second array). Flat:
 * the RGBA RegionColor array as it is (Map Scalars off, an identity opacity
 * never rescaled, nearest sampling, unshaded unless asked). The lighting of
 * each comes from the RegionTransferFunction2D proxy's XML hint
 * RegionRendering; the opacity unit distance from the voxel size.
 *
 * The dock calls SetUp(); Python sets the client-only proxy
 * graph_volume_explorer / RegionRendering (the filter's and the view's
 * global ids, the mode, ...) and invokes Show: the proxy's object finds the
 * proxies in the client's session and calls the same SetUp().
 */
#pragma once

#include "vtkObject.h"
#include "vtkRegionSessionModule.h" // for the export macro

#include <string>

class vtkSMProxy;
class vtkSMSourceProxy;
class vtkSMViewProxy;

class VTKREGIONSESSION_EXPORT vtkSMRegionRenderingHelper : public vtkObject
{
public:
  static vtkSMRegionRenderingHelper* New();
  vtkTypeMacro(vtkSMRegionRenderingHelper, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Modes
  {
    SHADED = 0,
    FLAT = 1
  };

  /// The filter's RegionTransferFunction2D proxy, created and registered
  /// ("RegionTransferFunction2D.<filter's global id>" in
  /// transfer_2d_functions, so a state file keeps it) on first use.
  static vtkSMProxy* FindOrCreateTransferFunction(vtkSMSourceProxy* hierarchy);

  /// Shows the filter's Volume output in `view` in region colours and
  /// returns its representation (nullptr, with `error` set, when it cannot).
  /// shade: -1 the mode's own (shaded on, flat off), 0 off, 1 on.
  /// borderSmoothing: the transfer function's smoothing across region
  /// borders in bins (< 0: left as it is). hideInputs: hide the filter's
  /// inputs in the view (the GUI's behaviour on Apply).
  static vtkSMProxy* SetUp(vtkSMSourceProxy* hierarchy, vtkSMViewProxy* view, int mode, int shade,
    double borderSmoothing, bool hideInputs, std::string& error);

  ///@{
  /// The proxy's way in (Python): the global ids of the filter and the
  /// view, then Show (or CreateTransferFunction).
  vtkSetMacro(HierarchyID, int);
  vtkSetMacro(ViewID, int);
  vtkSetMacro(Mode, int);
  vtkSetMacro(Shade, int);
  vtkSetMacro(BorderSmoothing, double);
  vtkSetMacro(HideInputs, int);
  void Show();
  void CreateTransferFunction();
  /// Why the last Show / CreateTransferFunction did nothing ("" if it did).
  const char* GetError() { return this->Error.c_str(); }
  ///@}

protected:
  vtkSMRegionRenderingHelper() = default;
  ~vtkSMRegionRenderingHelper() override = default;

private:
  vtkSMRegionRenderingHelper(const vtkSMRegionRenderingHelper&) = delete;
  void operator=(const vtkSMRegionRenderingHelper&) = delete;

  int HierarchyID = 0;
  int ViewID = 0;
  int Mode = SHADED;
  int Shade = -1;
  double BorderSmoothing = -1.0;
  int HideInputs = 0;
  std::string Error;
};
