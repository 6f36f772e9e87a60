// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkRegionLabelMapWriter
 * @brief   Writes Histogram Hierarchy's visible regions as a label map.
 *
 * Input: port 0 of vtkHistogramHierarchy (RegionId per voxel, and the
 * field arrays RegionLabelIds / RegionLabelColors listing the visible
 * regions). Each visible region gets a label 1..n in that order; deleted
 * regions and excluded voxels get 0. By the file name:
 *  - `.seg.nrrd`: a 3D Slicer segmentation (one label layer, Segment<N>_*
 *    fields), opened with File > Add Data;
 *  - `.nrrd`: a plain NRRD label map, with `<name>.regions.json` beside it
 *    (labels, names, colours);
 *  - `.mha`: MetaImage (NDims 3, its direction as TransformMatrix), with the
 *    same JSON sidecar.
 * The label map is placed where ITK and 3D Slicer place the NRRD or
 * MetaImage file the volume was read from (ParaView 5.11's readers drop its
 * orientation; see Placement). Under MPI every rank sends its piece to
 * rank 0, which writes the file.
 */
#ifndef vtkRegionLabelMapWriter_h
#define vtkRegionLabelMapWriter_h

#include "vtkRegionOutputsModule.h" // for export macro
#include "vtkWriter.h"

#include <string> // for std::string

namespace gve
{
struct LabelMap;
}

class VTKREGIONOUTPUTS_EXPORT vtkRegionLabelMapWriter : public vtkWriter
{
public:
  static vtkRegionLabelMapWriter* New();
  vtkTypeMacro(vtkRegionLabelMapWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);

  /// How a .nrrd / .seg.nrrd stores its labels: 1 (default) a gzip
  /// stream, as 3D Slicer writes segmentations; 0 raw bytes. .mha is
  /// always raw. Values outside 0..1 are refused at write time.
  vtkSetMacro(Compression, int);
  vtkGetMacro(Compression, int);

  /// What the last write reported ("" when it succeeded).
  vtkGetCharFromStdStringMacro(LastError);

  /// How the last label map was placed in space when that differs from
  /// what ParaView shows ("" otherwise): in the orientation of the NRRD or
  /// MetaImage file the volume came from (ParaView 5.11's readers drop it),
  /// or why it could not be (also a warning and the file's header comment).
  vtkGetCharFromStdStringMacro(Placement);

protected:
  vtkRegionLabelMapWriter();
  ~vtkRegionLabelMapWriter() override;

  vtkTypeBool ProcessRequest(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;
  void WriteLabelMap();
  void PlaceLikeSource(gve::LabelMap& map);

private:
  vtkRegionLabelMapWriter(const vtkRegionLabelMapWriter&) = delete;
  void operator=(const vtkRegionLabelMapWriter&) = delete;

  std::string FileName;
  std::string LastError;
  std::string Placement;
  int Compression = 1;
};

#endif
