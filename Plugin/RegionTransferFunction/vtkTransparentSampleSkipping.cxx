// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTransparentSampleSkipping.h"

#include "vtkCompositeRepresentation.h"
#include "vtkImageVolumeRepresentation.h"
#include "vtkLODProp3D.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPVLODVolume.h"
#include "vtkPropCollection.h"
#include "vtkShaderProperty.h"
#include "vtkVolume.h"
#include "vtkVolumeMapper.h"

#include <string>

vtkStandardNewMacro(vtkTransparentSampleSkipping);

namespace
{
// The members ParaView 5.11 keeps protected: the LOD prop whose internal
// volume is rendered, and the representation's mapper. A pointer to a
// protected member, formed in a derived class, reads it through the base
// (standard C++, no cast of the object); no instance of these is made.
struct LODVolumeAccess : vtkPVLODVolume
{
  static vtkLODProp3D* lodProp(vtkPVLODVolume* actor)
  {
    return actor->*(&LODVolumeAccess::LODProp);
  }
};
struct ImageVolumeAccess : vtkImageVolumeRepresentation
{
  static vtkVolumeMapper* mapper(vtkImageVolumeRepresentation* representation)
  {
    return (representation->*(&ImageVolumeAccess::VolumeMapper)).GetPointer();
  }
};

// Where VTK 9.2's fragment shader (ShadingSingleInput, composite blend)
// has read a sample's scalar, from an image, of one component, and taken its
// opacity; each mark defines a macro after it, so the skip below is compiled
// only where the code it repeats is the code VTK wrote.
const char* const ImageFetch = "scalar = texture3D(in_volume[0], g_dataPos);";
const char* const OneComponent = "scalar = vec4(scalar.r);";
const char* const Opacity = "g_srcColor.a = computeOpacity(scalar);";
// Where the sample's lighting takes its gradient (computeLighting, Shade
// on): unshaded, the block the skip saves costs one texture read, and the
// skip's waiting for the group's last pixel costs more (0.44 -> 0.53 s).
const char* const Shaded =
  "vec4 shading_gradient = computeGradient(g_dataPos, component, in_volume[0], 0);";
// Where a 2D transfer function reads the gradient VTK computes at the top of
// the loop (UseGradientForTransfer2D on, a user's choice): the skip then
// computes it at each sample it reads, as the loop would.
const char* const GradientAxis = "g_gradients_0[0].w)).a;";
// What else decides per sample whether it is drawn (blanking, cropping,
// masks): with any of them, nothing is skipped.
const char* const PerSampleTests[][2] = { { "uniform sampler3D in_blanking;", "GVE_BLANKING" },
  { "uniform float in_croppingPlanes[6];", "GVE_CROPPING" },
  { "uniform sampler3D in_mask;", "GVE_MASK" } };

// Transparent samples, one after the other, advance the ray with only the
// scalar and opacity reads: the same steps and ray end as the loop's own
// (Terminate::Impl; what has been composited cannot change on the way).
// When the ray ends in empty space, the ray loop ends, as VTK's break does.
const char* const Skip = R"(g_srcColor.a = computeOpacity(scalar);
#if defined(GVE_SHADED) && defined(GVE_IMAGE_FETCH) && defined(GVE_ONE_COMPONENT) && !defined(GVE_BLANKING) && !defined(GVE_CROPPING) && !defined(GVE_MASK)
      while (g_srcColor.a <= 0.0)
        {
        g_dataPos += g_dirStep;
        if (any(greaterThan(max(g_dirStep, vec3(0.0))*(g_dataPos - in_texMax[0]),vec3(0.0))) ||
          any(greaterThan(min(g_dirStep, vec3(0.0))*(g_dataPos - in_texMin[0]),vec3(0.0))) ||
          g_currentT >= g_terminatePointMax)
          {
          break;
          }
        ++g_currentT;
#ifdef GVE_GRADIENT_AXIS
        g_gradients_0[0] = computeGradient(g_dataPos, 0, in_volume[0], 0);
#endif
        scalar = texture3D(in_volume[0], g_dataPos);
        scalar.r = scalar.r * in_volume_scale[0].r + in_volume_bias[0].r;
        scalar = vec4(scalar.r);
        g_srcColor.a = computeOpacity(scalar);
        }
      if (g_srcColor.a <= 0.0)
        {
        break;
        }
#endif
)";

bool hasReplacement(vtkShaderProperty* property)
{
  for (int i = 0; i < property->GetNumberOfShaderReplacements(); ++i)
  {
    std::string name, replacement;
    bool first = false, all = false;
    property->GetNthShaderReplacement(i, name, first, replacement, all);
    if (name == Opacity && property->GetNthShaderReplacementTypeAsString(i) == "Fragment")
    {
      return true;
    }
  }
  return false;
}

void install(vtkShaderProperty* property)
{
  // After VTK's own replacements (ReplaceFirst false): the marks are in the
  // code they write. Only the first of each: the loop's.
  auto mark = [property](const char* text, const char* macro)
  {
    property->AddFragmentShaderReplacement(
      text, false, std::string(text) + "\n#define " + macro + "\n", false);
  };
  mark(ImageFetch, "GVE_IMAGE_FETCH");
  mark(OneComponent, "GVE_ONE_COMPONENT");
  mark(Shaded, "GVE_SHADED");
  mark(GradientAxis, "GVE_GRADIENT_AXIS");
  for (const auto& test : PerSampleTests)
  {
    mark(test[0], test[1]);
  }
  property->AddFragmentShaderReplacement(Opacity, false, Skip, false);
}
} // namespace

void vtkTransparentSampleSkipping::SetRepresentation(vtkObject* object)
{
  this->RewrittenVolumes = 0;
  if (auto* composite = vtkCompositeRepresentation::SafeDownCast(object))
  {
    object = composite->GetActiveRepresentation();
  }
  auto* representation = vtkImageVolumeRepresentation::SafeDownCast(object);
  vtkPVLODVolume* actor = representation ? representation->GetActor() : nullptr;
  if (!actor)
  {
    return;
  }
  // The representation gives its actor the mapper, which makes the LOD's
  // volume, at its first render; giving it now is the same call.
  vtkVolumeMapper* mapper = ImageVolumeAccess::mapper(representation);
  if (this->Install && !actor->GetMapper() && mapper)
  {
    actor->SetMapper(mapper);
  }
  vtkNew<vtkPropCollection> volumes;
  LODVolumeAccess::lodProp(actor)->GetVolumes(volumes);
  volumes->InitTraversal();
  while (vtkProp* prop = volumes->GetNextProp())
  {
    auto* volume = vtkVolume::SafeDownCast(prop);
    vtkShaderProperty* property = volume ? volume->GetShaderProperty() : nullptr;
    if (!property)
    {
      continue;
    }
    if (this->Install && !hasReplacement(property))
    {
      install(property);
    }
    this->RewrittenVolumes += hasReplacement(property) ? 1 : 0;
  }
}

void vtkTransparentSampleSkipping::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Install: " << this->Install << "\n";
  os << indent << "RewrittenVolumes: " << this->RewrittenVolumes << "\n";
}
