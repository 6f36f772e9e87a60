// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTransparentSampleSkipping
 * @brief Lets a volume's rays cross transparent samples with only their
 * scalar and opacity reads on a software renderer, as a GPU does.
 *
 * VTK's GPU ray caster colours and shades a sample only when its opacity is
 * above 0 (`if (g_srcColor.a > 0.0) { ... }`). A GPU skips that block for
 * transparent samples. Mesa's llvmpipe, the renderer of headless nodes
 * (OSMesa) and of Xvfb, runs the shader on several pixels at once and
 * executes every `if` block under a mask, even when no pixel needs it (a
 * block written as a loop is entered once all the same), so every sample of
 * every ray pays for the shading: six more texture reads for the gradient
 * and the five lights of ParaView's light kit. Measured on the container
 * phantom (112^3, 800 x 800): with every region deleted, 1.58 s a frame
 * shaded against 0.44 s unshaded.
 *
 * A loop, though, is left when no pixel is still in it. This rewrites the
 * sample's test as one: after a transparent sample, the ray advances with
 * only the scalar and opacity reads until a sample is visible or the ray
 * ends (the same steps and the same ray end as VTK's loop, which it
 * repeats), and only then are the shading and compositing run. The picture
 * is the same pixel for pixel. It is compiled only where the code it
 * repeats is the code VTK wrote (one component from an image, composite
 * blending, the opacity test of VTK 9.2's single-input shader), and not
 * where something else decides per sample whether it is drawn (blanking,
 * cropping, masks); anywhere else the shader is VTK's. Nor unshaded: there
 * the block costs one texture read, and a group of pixels waiting for its
 * last one costs more (0.44 -> 0.53 s a frame).
 *
 * Given a volume representation, this adds the rewrite, as fragment shader
 * replacements, to the volume it renders; it stays there, and this object
 * need not outlive SetRepresentation. ParaView renders through a
 * vtkLODProp3D whose internal vtkVolume, not the representation's actor, is
 * what the mapper gets (replacements on the actor's own shader property are
 * never used), so this reaches that volume.
 */
#pragma once

#include "vtkObject.h"
#include "vtkRegionTransferFunctionModule.h" // for export macro

class VTKREGIONTRANSFERFUNCTION_EXPORT vtkTransparentSampleSkipping : public vtkObject
{
public:
  static vtkTransparentSampleSkipping* New();
  vtkTypeMacro(vtkTransparentSampleSkipping, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Whether SetRepresentation adds the rewrite (1, the default) or only
  /// counts the volumes that have it (0).
  vtkSetClampMacro(Install, int, 0, 1);
  vtkGetMacro(Install, int);

  /// Adds the rewrite to the volume this representation renders: a
  /// vtkImageVolumeRepresentation, or a composite representation whose
  /// active part is one (a representation proxy shown as Volume); anything
  /// else: nothing. Adding it twice changes nothing.
  void SetRepresentation(vtkObject* representation);

  /// How many volumes rendered by the last SetRepresentation's
  /// representation have the rewrite (0: none).
  vtkGetMacro(RewrittenVolumes, int);

protected:
  vtkTransparentSampleSkipping() = default;
  ~vtkTransparentSampleSkipping() override = default;

  int Install = 1;
  int RewrittenVolumes = 0;

private:
  vtkTransparentSampleSkipping(const vtkTransparentSampleSkipping&) = delete;
  void operator=(const vtkTransparentSampleSkipping&) = delete;
};
